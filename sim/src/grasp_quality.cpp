#include "sim/grasp_quality.h"

#include "convex_hull.h"
#include "friction_cone.h"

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

/// The L-infinity wrench space: the Minkowski sum of each contact's edge hull, kept to hull vertices
/// after every contact so that it stays small.
std::optional<double> epsilonLinf(const Eigen::Matrix<double, 6, Eigen::Dynamic> &w, int contacts, int k)
{
    Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(6, 1);
    for (int i = 0; i < contacts; ++i) {
        Eigen::MatrixXd next(6, sum.cols() * k);
        for (int s = 0; s < sum.cols(); ++s)
            for (int j = 0; j < k; ++j)
                next.col(s * k + j) = sum.col(s) + w.col(i * k + j);
        if (next.cols() > 64) {
            const Hull h = convexHull(next, true);
            if (h.valid) {
                Eigen::MatrixXd kept(6, static_cast<Eigen::Index>(h.vertices.size()));
                for (std::size_t v = 0; v < h.vertices.size(); ++v)
                    kept.col(static_cast<Eigen::Index>(v)) = next.col(h.vertices[v]);
                next = std::move(kept);
            }
        }
        sum = std::move(next);
    }
    const Hull h = convexHull(sum);
    if (!h.valid)
        return 0.0;
    return std::max(0.0, h.minOffset);
}

} // namespace

Eigen::Matrix<double, 6, Eigen::Dynamic> primitiveWrenches(std::span<const Contact> contacts, double friction,
                                                           int k, const Eigen::Vector3d &center, double r)
{
    Eigen::Matrix<double, 6, Eigen::Dynamic> w(6, static_cast<Eigen::Index>(contacts.size()) * k);
    for (std::size_t i = 0; i < contacts.size(); ++i) {
        for (int j = 0; j < k; ++j) {
            const Eigen::Vector3d f = coneEdge(contacts[i].normal, friction, j, k);
            const Eigen::Index c = static_cast<Eigen::Index>(i) * k + j;
            w.block<3, 1>(0, c) = f;
            w.block<3, 1>(3, c) = (contacts[i].point - center).cross(f) / r;
        }
    }
    return w;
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
    // Columns: lambda_0 .. lambda_{n-1}, t. Rows: 6 wrench sums = 0, sum lambda = 1, lambda_j - t >= 0.
    const int n = static_cast<int>(w.cols());
    std::vector<int> rows, cols;
    std::vector<double> values;
    auto put = [&](int r, int c, double v) {
        rows.push_back(r);
        cols.push_back(c);
        values.push_back(v);
    };
    for (int j = 0; j < n; ++j) {
        for (int r = 0; r < 6; ++r)
            if (w(r, j) != 0.0)
                put(r, j, w(r, j));
        put(6, j, 1.0);
        put(7 + j, j, 1.0);
        put(7 + j, n, -1.0);
    }
    const CoinPackedMatrix matrix(true, rows.data(), cols.data(), values.data(), static_cast<CoinBigIndex>(values.size()));

    std::vector<double> colLower(n + 1, 0.0), colUpper(n + 1, COIN_DBL_MAX), objective(n + 1, 0.0);
    colLower[n] = -COIN_DBL_MAX;
    colUpper[n] = 1.0;
    objective[n] = -1.0; // maximise t
    std::vector<double> rowLower(7 + n, 0.0), rowUpper(7 + n, 0.0);
    rowLower[6] = rowUpper[6] = 1.0;
    for (int j = 0; j < n; ++j)
        rowUpper[7 + j] = COIN_DBL_MAX;

    ClpSimplex lp;
    lp.setLogLevel(0);
    lp.loadProblem(matrix, colLower.data(), colUpper.data(), objective.data(), rowLower.data(), rowUpper.data());
    lp.primal();
    const double t = lp.isProvenOptimal() ? lp.primalColumnSolution()[n] : -1.0;
    if (margin)
        *margin = t;
    return t > 1e-9;
}

GraspQuality evaluateGrasp(std::span<const Contact> contacts, const QualityOptions &options)
{
    if (contacts.empty())
        throw std::invalid_argument("grasp quality: no contacts");
    if (options.coneEdges < 3)
        throw std::invalid_argument("grasp quality: a friction cone needs 3 edges or more, not "
                                    + std::to_string(options.coneEdges));
    if (!(options.friction >= 0.0) || !std::isfinite(options.friction))
        throw std::invalid_argument("grasp quality: the friction coefficient must be a finite number, 0 or more");
    for (std::size_t i = 0; i < contacts.size(); ++i) {
        if (!contacts[i].point.allFinite() || !contacts[i].normal.allFinite())
            throw std::invalid_argument("grasp quality: contact " + std::to_string(i) + " is not finite");
        if (std::abs(contacts[i].normal.norm() - 1.0) > 1e-6)
            throw std::invalid_argument("grasp quality: the normal of contact " + std::to_string(i) + " is not unit length");
    }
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

    const auto w = primitiveWrenches(contacts, options.friction, options.coneEdges, q.center, q.torqueScale);
    q.graspMatrixRank = rank(graspMatrix(contacts, q.center, q.torqueScale));
    const bool spans = rank(w) == 6;
    // The LP rejects sets whose hull does not hold the origin before any hull is built.
    q.forceClosure = spans && originStrictlyInside(w);
    if (spans) {
        const Hull h = convexHull(w);
        q.volumeL1 = h.valid ? h.volume : 0.0;
        q.epsilonL1 = q.forceClosure && h.valid ? std::max(0.0, h.minOffset) : 0.0;
    }
    if (options.linf && static_cast<int>(contacts.size()) <= options.linfMaxContacts)
        q.epsilonLinf = q.forceClosure ? epsilonLinf(w, static_cast<int>(contacts.size()), options.coneEdges) : 0.0;
    return q;
}

} // namespace gw::sim
