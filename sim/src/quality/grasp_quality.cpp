#include "sim/quality/grasp_quality.h"

#include "quality/convex_hull.h"
#include "quality/epsilon.h"
#include "quality/friction_cone.h"

#include <ClpSimplex.hpp>
#include <CoinPackedMatrix.hpp>

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace gw::sim {

namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d &v)
{
    Eigen::Matrix3d s;
    s << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
    return s;
}

int rank(const Eigen::MatrixXd &m)
{
    return static_cast<int>(Eigen::JacobiSVD<Eigen::MatrixXd>(m).setThreshold(1e-9).rank());
}

void check(std::span<const Contact> contacts, const QualityOptions &options)
{
    if (contacts.empty())
        throw std::invalid_argument("grasp quality: no contacts");
    if (!(options.torsion >= 0.0) || !std::isfinite(options.torsion))
        throw std::invalid_argument("grasp quality: the torsion coefficient must be 0 or more");
    if (options.coneEdges < 3)
        throw std::invalid_argument(
            "grasp quality: a friction cone needs 3 edges or more, not " + std::to_string(options.coneEdges));
    if (!(options.friction >= 0.0) || !std::isfinite(options.friction))
        throw std::invalid_argument("grasp quality: the friction coefficient must be a finite number, 0 or more");
    for (std::size_t i = 0; i < contacts.size(); ++i) {
        const std::string name = "grasp quality: contact " + std::to_string(i);
        if (!contacts[i].point.allFinite() || !contacts[i].normal.allFinite())
            throw std::invalid_argument(name + " is not finite");
        if (std::abs(contacts[i].normal.norm() - 1.0) > 1e-6)
            throw std::invalid_argument(
                "grasp quality: the normal of contact " + std::to_string(i) + " is not unit length");
    }
}

} // namespace

Eigen::Matrix<double, 6, Eigen::Dynamic> primitiveWrenches(
    std::span<const Contact> contacts, double friction, int k, const Eigen::Vector3d &center, double r, double torsion)
{
    const int per = k + (torsion > 0.0 ? 2 : 0);
    Eigen::Matrix<double, 6, Eigen::Dynamic> w(6, static_cast<Eigen::Index>(contacts.size()) * per);
    for (std::size_t i = 0; i < contacts.size(); ++i) {
        const Eigen::Vector3d &n = contacts[i].normal;
        const Eigen::Vector3d arm = contacts[i].point - center;
        for (int j = 0; j < per; ++j) {
            const Eigen::Vector3d f = j < k ? coneEdge(n, friction, j, k) : n;
            const Eigen::Index c = static_cast<Eigen::Index>(i) * per + j;
            w.block<3, 1>(0, c) = f;
            w.block<3, 1>(3, c) = arm.cross(f) / r;
            if (j >= k)
                w.block<3, 1>(3, c) += (j == k ? torsion : -torsion) * n / r;
        }
    }
    return w;
}

double torsionalFriction(double friction, double radius)
{
    return 3.0 * std::numbers::pi / 16.0 * friction * radius;
}

Eigen::MatrixXd graspMatrix(std::span<const Contact> contacts, const Eigen::Vector3d &center, double r)
{
    Eigen::MatrixXd g(6, 3 * contacts.size());
    for (std::size_t i = 0; i < contacts.size(); ++i) {
        g.block<3, 3>(0, 3 * i) = Eigen::Matrix3d::Identity();
        g.block<3, 3>(3, 3 * i) = skew(contacts[i].point - center) / r;
    }
    return g;
}

bool originStrictlyInside(const Eigen::Matrix<double, 6, Eigen::Dynamic> &w, double *margin)
{
    // With lambda_j = t + mu_j the programme has 7 rows: t sum_j w_j + sum_j mu_j w_j = 0,
    // n t + sum_j mu_j = 1, mu_j >= 0; maximise t. Columns: mu_0 .. mu_{n-1}, t.
    const int n = static_cast<int>(w.cols());
    const Eigen::Matrix<double, 6, 1> sum = w.rowwise().sum();
    std::vector<int> rows, cols;
    std::vector<double> values;
    auto put = [&](int r, int c, double v) {
        if (v == 0.0)
            return;
        rows.push_back(r);
        cols.push_back(c);
        values.push_back(v);
    };
    for (int j = 0; j <= n; ++j) {
        for (int r = 0; r < 6; ++r)
            put(r, j, j < n ? w(r, j) : sum[r]);
        put(6, j, j < n ? 1.0 : double(n));
    }
    const CoinPackedMatrix matrix(
        true, rows.data(), cols.data(), values.data(), static_cast<CoinBigIndex>(values.size()));
    std::vector<double> colLower(n + 1, 0.0), colUpper(n + 1, COIN_DBL_MAX);
    std::vector<double> objective(n + 1, 0.0);
    colLower[n] = -COIN_DBL_MAX;
    objective[n] = -1.0; // maximise t
    std::vector<double> rowBound(7, 0.0);
    rowBound[6] = 1.0;

    // One solver per thread: a fresh ClpSimplex allocates and frees its factorisation's large
    // arrays every time, and that costs more than the solve of this 7-row programme.
    thread_local ClpSimplex lp;
    lp.setLogLevel(0);
    lp.loadProblem(matrix, colLower.data(), colUpper.data(), objective.data(), rowBound.data(), rowBound.data());
    lp.primal();
    const double t = lp.isProvenOptimal() ? lp.primalColumnSolution()[n] : -1.0;
    if (margin)
        *margin = t;
    return t > 1e-9;
}

GraspQuality evaluateGrasp(std::span<const Contact> contacts, const QualityOptions &options)
{
    QualityWarmStart cold;
    return evaluateGrasp(contacts, options, cold);
}

GraspQuality evaluateGrasp(std::span<const Contact> contacts, const QualityOptions &options, QualityWarmStart &warm)
{
    check(contacts, options);
    GraspQuality q;
    q.center = Eigen::Vector3d::Zero();
    for (const Contact &c : contacts)
        q.center += c.point;
    q.center /= double(contacts.size());
    if (options.center)
        q.center = *options.center;
    q.torqueScale = 0.0;
    for (const Contact &c : contacts)
        q.torqueScale = std::max(q.torqueScale, (c.point - q.center).norm());
    if (options.torqueScale)
        q.torqueScale = *options.torqueScale;
    if (!(q.torqueScale > 0.0) || !std::isfinite(q.torqueScale))
        q.torqueScale = 1.0; // one contact at the centre: no lever arm to scale by

    const int k = options.coneEdges;
    const auto w = primitiveWrenches(contacts, options.friction, k, q.center, q.torqueScale, options.torsion);
    const int per = k + (options.torsion > 0.0 ? 2 : 0); // primitives a contact
    q.graspMatrixRank = rank(graspMatrix(contacts, q.center, q.torqueScale));
    const bool spans = rank(w) == 6;
    // The LP rejects sets whose hull does not hold the origin before any hull is built.
    q.forceClosure = spans && originStrictlyInside(w);
    if (spans && options.volume) {
        const Hull h = convexHull(w);
        q.volumeL1 = h.valid ? h.volume : 0.0;
        q.epsilonL1 = q.forceClosure && h.valid ? std::max(0.0, h.minOffset) : 0.0;
    } else if (q.forceClosure) {
        const FacetSearch s = searchNearestFacet(supportL1(w), warm.l1, warm.l1Facets);
        if (s.exact) {
            q.epsilonL1 = s.epsilon;
            warm.l1 = s.directions;
            warm.l1Facets = s.facets;
        } else { // qhull failed on the small hulls: the full one decides
            const Hull h = convexHull(w);
            q.epsilonL1 = h.valid ? std::max(0.0, h.minOffset) : 0.0;
        }
    }
    const int m = static_cast<int>(contacts.size());
    if (options.linf && m <= options.linfMaxContacts) {
        q.epsilonLinf = 0.0;
        if (q.forceClosure) {
            const FacetSearch s = searchNearestFacet(supportLinf(w, per), warm.linf, warm.linfFacets);
            if (s.exact) {
                warm.linf = s.directions;
                warm.linfFacets = s.facets;
            }
            q.epsilonLinf = s.exact ? s.epsilon : epsilonLinfExplicit(w, per);
        }
    }
    return q;
}

} // namespace gw::sim
