#include "sim/force_optimization.h"

#include "friction_cone.h"

#include <ClpSimplex.hpp>
#include <CoinPackedMatrix.hpp>

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace gw::sim {

namespace {

/// The cone's k edges, then with soft fingers the two twists: a unit normal force with a moment
/// of +-torsion about the normal.
int primitivesPerContact(const ForceProblem &p)
{
    return p.coneEdges + (p.torsion > 0.0 ? 2 : 0);
}

Eigen::Vector3d primitiveForce(const ForceProblem &p, const Eigen::Vector3d &n, double mu, int j)
{
    return j < p.coneEdges ? coneEdge(n, mu, j, p.coneEdges) : n;
}

double primitiveMoment(const ForceProblem &p, int j)
{
    return j < p.coneEdges ? 0.0 : j == p.coneEdges ? p.torsion : -p.torsion;
}

struct Lp {
    bool optimal = false;
    std::vector<double> alpha; ///< edge coefficients, contact-major
    double objective = 0.0;
};

/// Variables alpha_ij >= 0 (edge j of contact i, unit normal component). Rows: 6 equilibrium rows
/// (sum alpha w = -F_e), then one per contact: sum_j alpha_ij <= f_imax.
Lp solve(const ForceProblem &p, double friction, bool boundForces)
{
    const int k = primitivesPerContact(p);
    const int m = static_cast<int>(p.contacts.size());
    const double mu = std::min(friction, std::tan(std::min(p.maxAngle, std::numbers::pi / 2 - 1e-9)));
    std::vector<int> rows, cols;
    std::vector<double> values, objective(m * k, 0.0);
    for (int i = 0; i < m; ++i) {
        const ForceContact &c = p.contacts[i];
        for (int j = 0; j < k; ++j) {
            const Eigen::Vector3d f = primitiveForce(p, c.normal, mu, j);
            const Eigen::Vector3d t = c.point.cross(f) + primitiveMoment(p, j) * c.normal;
            const int col = i * k + j;
            for (int r = 0; r < 3; ++r) {
                rows.push_back(r), cols.push_back(col), values.push_back(f[r]);
                rows.push_back(3 + r), cols.push_back(col), values.push_back(t[r]);
            }
            rows.push_back(6 + i), cols.push_back(col), values.push_back(1.0);
            objective[col] = -c.weight / c.maxForce; // mu = -sum w_i f_iz / f_imax, f_iz = sum_j alpha_ij
        }
    }
    std::vector<double> colLower(m * k, 0.0), colUpper(m * k, COIN_DBL_MAX);
    std::vector<double> rowLower(6 + m), rowUpper(6 + m);
    for (int r = 0; r < 6; ++r)
        rowLower[r] = rowUpper[r] = -p.externalWrench[r];
    for (int i = 0; i < m; ++i) {
        rowLower[6 + i] = 0.0;
        rowUpper[6 + i] = boundForces ? p.contacts[i].maxForce : COIN_DBL_MAX;
    }
    // One solver per thread, loaded once per shape of problem and changed in place after that:
    // loading afresh makes Clp free and allocate its factorisation's work areas on every call,
    // and with glibc that is page faults that cost several times the solve itself.
    thread_local ClpSimplex lp;
    thread_local int loadedRows = -1, loadedColumns = -1;
    lp.setLogLevel(0);
    lp.scaling(0); // a dozen rows of forces and torques in newtons and metres need no scaling
    if (loadedRows == 6 + m && loadedColumns == m * k) {
        for (std::size_t e = 0; e < values.size(); ++e)
            lp.modifyCoefficient(rows[e], cols[e], values[e], true);
        for (int r = 0; r < 6 + m; ++r)
            lp.setRowBounds(r, rowLower[r], rowUpper[r]);
        for (int c = 0; c < m * k; ++c)
            lp.setObjectiveCoefficient(c, objective[c]);
    } else {
        const CoinPackedMatrix matrix(
            true, rows.data(), cols.data(), values.data(), static_cast<CoinBigIndex>(values.size()));
        lp.loadProblem(matrix, colLower.data(), colUpper.data(), objective.data(), rowLower.data(), rowUpper.data());
        loadedRows = 6 + m;
        loadedColumns = m * k;
    }
    // From the slack basis every time: a programme with several optimal answers then gives the
    // same one whatever this thread solved before (a worker's history must not change a grasp).
    lp.allSlackBasis(true);
    lp.primal();
    Lp out;
    out.optimal = lp.isProvenOptimal();
    if (out.optimal) {
        out.alpha.assign(lp.primalColumnSolution(), lp.primalColumnSolution() + m * k);
        out.objective = lp.objectiveValue();
    }
    return out;
}

} // namespace

Eigen::Matrix<double, 6, 1> gravityWrench(double mass, const Eigen::Vector3d &centre, double g)
{
    const Eigen::Vector3d f(0, 0, -mass * g);
    Eigen::Matrix<double, 6, 1> w;
    w << f, centre.cross(f);
    return w;
}

ForceSolution optimizeForces(const ForceProblem &p)
{
    if (p.contacts.empty())
        throw std::invalid_argument("force refinement: no contacts");
    if (p.coneEdges < 3)
        throw std::invalid_argument("force refinement: a friction cone needs 3 edges or more");
    for (std::size_t i = 0; i < p.contacts.size(); ++i) {
        const ForceContact &c = p.contacts[i];
        if (!c.point.allFinite() || !c.normal.allFinite() || std::abs(c.normal.norm() - 1.0) > 1e-6)
            throw std::invalid_argument(
                "force refinement: contact " + std::to_string(i) + " needs a finite point and a unit normal");
        if (!(c.maxForce > 0.0) || !std::isfinite(c.maxForce) || !std::isfinite(c.weight))
            throw std::invalid_argument(
                "force refinement: contact " + std::to_string(i) + " needs a positive maximum force");
    }
    if (!(p.torsion >= 0.0) || !std::isfinite(p.torsion))
        throw std::invalid_argument("force refinement: the torsion coefficient must be 0 or more");
    if (!p.externalWrench.allFinite())
        throw std::invalid_argument("force refinement: the external wrench is not finite");

    ForceSolution s;
    const Lp lp = solve(p, p.friction, true);
    if (!lp.optimal) {
        // Name the constraint that binds: relax one at a time.
        if (solve(p, p.friction, false).optimal)
            s.reason = "the maximum forces are too small for this external wrench";
        else if (solve(p, 1e3, true).optimal)
            s.reason = "friction too low for this external wrench";
        else
            s.reason = "the contacts cannot balance this external wrench in any direction they can push";
        return s;
    }
    s.feasible = true;
    s.objective = lp.objective;
    const int k = primitivesPerContact(p);
    const double mu = std::min(p.friction, std::tan(std::min(p.maxAngle, std::numbers::pi / 2 - 1e-9)));
    Eigen::Matrix<double, 6, 1> sum = p.externalWrench;
    for (std::size_t i = 0; i < p.contacts.size(); ++i) {
        const ForceContact &c = p.contacts[i];
        Eigen::Vector3d f = Eigen::Vector3d::Zero();
        double moment = 0.0;
        for (int j = 0; j < k; ++j) {
            f += lp.alpha[i * k + j] * primitiveForce(p, c.normal, mu, j);
            moment += lp.alpha[i * k + j] * primitiveMoment(p, j);
        }
        s.forces.push_back(f);
        s.moments.push_back(moment);
        sum.head<3>() += f;
        sum.tail<3>() += c.point.cross(f) + moment * c.normal;
    }
    s.residual = sum.norm();
    return s;
}

} // namespace gw::sim
