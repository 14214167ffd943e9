// References for the grasp quality tests, computed apart from the library: qhull's reentrant C
// interface called directly with other options, explicit Minkowski sums, sampled support values.
#pragma once

#include "sim/quality/grasp_quality.h"

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include <Eigen/Geometry>

#include <cstdio>
#include <limits>
#include <random>
#include <vector>

namespace gw::test {

using Wrenches = Eigen::Matrix<double, 6, Eigen::Dynamic>;

/// A contact on a sphere of radius r about the origin, its normal pointing to the centre.
inline sim::Contact onSphere(const Eigen::Vector3d &direction, double r = 0.02)
{
    const Eigen::Vector3d u = direction.normalized();
    return { r * u, -u };
}

/// m contacts at random on a 30 mm sphere.
inline std::vector<sim::Contact> randomGrasp(int m, std::mt19937 &rng)
{
    std::normal_distribution<double> g;
    std::vector<sim::Contact> c;
    for (int i = 0; i < m; ++i)
        c.push_back(onSphere({ g(rng), g(rng), g(rng) }, 0.03));
    return c;
}

/// The smallest signed distance from the origin to a facet plane of the hull of the columns
/// (negative when the origin is outside), by qhull with exact-arithmetic checks and no
/// triangulation ("Qx"), each distance recomputed from the facet's normal and one of its vertices;
/// NaN when qhull fails.
inline double independentEpsilon(const Eigen::MatrixXd &w)
{
    std::vector<coordT> coordinates(w.data(), w.data() + w.size());
    qhT context;
    qhT *qh = &context;
    FILE *quiet = std::fopen("/dev/null", "w");
    qh_zero(qh, quiet);
    char options[] = "qhull Qx";
    double epsilon = std::numeric_limits<double>::quiet_NaN();
    if (qh_new_qhull(qh, 6, static_cast<int>(w.cols()), coordinates.data(), False, options, nullptr, quiet) == 0) {
        epsilon = std::numeric_limits<double>::infinity();
        facetT *facet;
        FORALLfacets
        {
            const vertexT *v = static_cast<vertexT *>(facet->vertices->e[0].p);
            double d = 0.0;
            for (int i = 0; i < 6; ++i)
                d += facet->normal[i] * v->point[i];
            epsilon = std::min(epsilon, d);
        }
    }
    qh_freeqhull(qh, !qh_ALL);
    int curlong = 0, totlong = 0;
    qh_memfreeshort(qh, &curlong, &totlong);
    std::fclose(quiet);
    return epsilon;
}

/// All (k+1)^m points of the Minkowski sum of the contacts' sets {0, edges} (k consecutive columns
/// each): every contact pushes with a normal force of at most 1.
inline Eigen::MatrixXd minkowskiSum(const Wrenches &w, int k)
{
    Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(6, 1);
    for (Eigen::Index i = 0; i < w.cols() / k; ++i) {
        Eigen::MatrixXd next(6, sum.cols() * (k + 1));
        for (Eigen::Index s = 0; s < sum.cols(); ++s) {
            next.col(s * (k + 1)) = sum.col(s);
            for (int j = 0; j < k; ++j)
                next.col(s * (k + 1) + j + 1) = sum.col(s) + w.col(i * k + j);
        }
        sum = std::move(next);
    }
    return sum;
}

/// A unit direction at random in 6-D.
inline Eigen::Matrix<double, 6, 1> randomDirection(std::mt19937 &rng)
{
    std::normal_distribution<double> g;
    Eigen::Matrix<double, 6, 1> u;
    for (int i = 0; i < 6; ++i)
        u[i] = g(rng);
    return u.normalized();
}

/// The point of the Minkowski sum furthest along u: each contact's furthest edge (or 0 when every
/// edge points away from u), added up.
inline Eigen::Matrix<double, 6, 1> sumSupportPoint(const Wrenches &w, int k, const Eigen::Matrix<double, 6, 1> &u)
{
    Eigen::Matrix<double, 6, 1> p = Eigen::Matrix<double, 6, 1>::Zero();
    for (Eigen::Index i = 0; i < w.cols() / k; ++i) {
        Eigen::Index best = 0;
        if ((u.transpose() * w.middleCols(i * k, k)).maxCoeff(&best) > 0.0)
            p += w.col(i * k + best);
    }
    return p;
}

/// From outside: epsilon is at most the support value max_j u . w_j in every direction u.
inline double smallestSupport(const Eigen::MatrixXd &w, int samples)
{
    std::mt19937 rng(3);
    double best = std::numeric_limits<double>::infinity();
    for (int s = 0; s < samples; ++s)
        best = std::min(best, (randomDirection(rng).transpose() * w).maxCoeff());
    return best;
}

/// The torque centre and scale evaluateGrasp picks by default: the centroid and the largest lever.
inline std::pair<Eigen::Vector3d, double> defaultFrame(const std::vector<sim::Contact> &c)
{
    Eigen::Vector3d center = Eigen::Vector3d::Zero();
    for (const sim::Contact &x : c)
        center += x.point;
    center /= double(c.size());
    double r = 0.0;
    for (const sim::Contact &x : c)
        r = std::max(r, (x.point - center).norm());
    return { center, r };
}

} // namespace gw::test
