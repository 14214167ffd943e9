#include "sim/quality/force_optimization.h"

#include "quality/friction_cone.h"

#include <ClpSimplex.hpp>
#include <CoinPackedMatrix.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <memory>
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
    std::vector<double> alpha; ///< edge coefficients, wrench-major, then contact-major
    double objective = 0.0;
};

using Wrench = Eigen::Matrix<double, 6, 1>;

/// The wrenches the contacts must balance: externalWrenches, or externalWrench alone.
std::vector<Wrench> wrenchesOf(const ForceProblem &p)
{
    if (p.externalWrenches.empty())
        return { p.externalWrench };
    std::vector<Wrench> out;
    for (const ForceProblem::NamedWrench &w : p.externalWrenches)
        out.push_back(w.wrench);
    return out;
}

/// Variables alpha_bij >= 0 (for wrench b, edge j of contact i, unit normal component). Rows per
/// wrench: 6 equilibrium rows (sum alpha w = -F_b), then one per contact: sum_j alpha_bij <= f_imax.
Lp solve(const ForceProblem &p, const std::vector<Wrench> &wrenches, double friction, bool boundForces)
{
    const int k = primitivesPerContact(p);
    const int m = static_cast<int>(p.contacts.size());
    const int b = static_cast<int>(wrenches.size());
    const int perWrenchRows = 6 + m, perWrenchColumns = m * k;
    const int nRows = b * perWrenchRows, nColumns = b * perWrenchColumns;
    const double mu = std::min(friction, std::tan(std::min(p.maxAngle, std::numbers::pi / 2 - 1e-9)));
    std::vector<int> rows, cols;
    std::vector<double> values, objective(nColumns, 0.0);
    for (int w = 0; w < b; ++w)
        for (int i = 0; i < m; ++i) {
            const ForceContact &c = p.contacts[i];
            for (int j = 0; j < k; ++j) {
                const Eigen::Vector3d f = primitiveForce(p, c.normal, mu, j);
                const Eigen::Vector3d t = c.point.cross(f) + primitiveMoment(p, j) * c.normal;
                const int col = w * perWrenchColumns + i * k + j, row = w * perWrenchRows;
                for (int r = 0; r < 3; ++r) {
                    rows.push_back(row + r), cols.push_back(col), values.push_back(f[r]);
                    rows.push_back(row + 3 + r), cols.push_back(col), values.push_back(t[r]);
                }
                rows.push_back(row + 6 + i), cols.push_back(col), values.push_back(1.0);
                objective[col] = -c.weight / c.maxForce; // mu = -sum w_i f_iz / f_imax, f_iz = sum_j alpha_ij
            }
        }
    std::vector<double> colLower(nColumns, 0.0), colUpper(nColumns, COIN_DBL_MAX);
    std::vector<double> rowLower(nRows), rowUpper(nRows);
    for (int w = 0; w < b; ++w) {
        for (int r = 0; r < 6; ++r)
            rowLower[w * perWrenchRows + r] = rowUpper[w * perWrenchRows + r] = -wrenches[w][r];
        for (int i = 0; i < m; ++i) {
            rowLower[w * perWrenchRows + 6 + i] = 0.0;
            rowUpper[w * perWrenchRows + 6 + i] = boundForces ? p.contacts[i].maxForce : COIN_DBL_MAX;
        }
    }
    // One solver per thread, loaded once per shape of problem and changed in place after that:
    // loading afresh makes Clp free and allocate its factorisation's work areas on every call,
    // and with glibc that is page faults that cost several times the solve itself. The shape
    // includes which coefficients are zero (Clp leaves zeros out of the matrix it loads; changing
    // one it left out would insert it). Any other programme gets a new solver: one that ended
    // without an optimum keeps work areas of its size, into which the next allSlackBasis wrote
    // past their end once the search ranked a hundred candidates by the weight they hold.
    thread_local std::unique_ptr<ClpSimplex> solver;
    thread_local std::vector<bool> loadedPattern;
    thread_local bool reusable = false;
    std::vector<bool> pattern(values.size());
    for (std::size_t e = 0; e < values.size(); ++e)
        pattern[e] = values[e] != 0.0;
    if (solver && reusable && solver->numberRows() == nRows && solver->numberColumns() == nColumns
        && pattern == loadedPattern) {
        for (std::size_t e = 0; e < values.size(); ++e)
            if (pattern[e])
                solver->modifyCoefficient(rows[e], cols[e], values[e]);
        for (int r = 0; r < nRows; ++r)
            solver->setRowBounds(r, rowLower[r], rowUpper[r]);
        for (int c = 0; c < nColumns; ++c)
            solver->setObjectiveCoefficient(c, objective[c]);
    } else {
        solver = std::make_unique<ClpSimplex>();
        solver->setLogLevel(0);
        solver->scaling(0); // a dozen rows of forces and torques in newtons and metres need no scaling
        const CoinPackedMatrix matrix(
            true, rows.data(), cols.data(), values.data(), static_cast<CoinBigIndex>(values.size()));
        solver->loadProblem(
            matrix, colLower.data(), colUpper.data(), objective.data(), rowLower.data(), rowUpper.data());
        loadedPattern = std::move(pattern);
    }
    ClpSimplex &lp = *solver;
    // From the slack basis every time: a programme with several optimal answers then gives the
    // same one whatever this thread solved before (a worker's history must not change a grasp).
    lp.allSlackBasis(true);
    lp.primal();
    Lp out;
    out.optimal = lp.isProvenOptimal();
    reusable = out.optimal;
    if (out.optimal) {
        out.alpha.assign(lp.primalColumnSolution(), lp.primalColumnSolution() + nColumns);
        out.objective = lp.objectiveValue();
    }
    return out;
}

/// Why the wrenches cannot be balanced: the first that cannot be on its own, and which constraint
/// binds for it (relaxed one at a time).
std::string infeasibility(const ForceProblem &p, const std::vector<Wrench> &wrenches)
{
    for (std::size_t w = 0; w < wrenches.size(); ++w) {
        const std::vector<Wrench> one{ wrenches[w] };
        if (solve(p, one, p.friction, true).optimal)
            continue;
        std::string reason;
        if (solve(p, one, p.friction, false).optimal)
            reason = "the maximum forces are too small for this external wrench";
        else if (solve(p, one, 1e3, true).optimal)
            reason = "friction too low for this external wrench";
        else
            reason = "the contacts cannot balance this external wrench in any direction they can push";
        return p.externalWrenches.empty() ? reason : p.externalWrenches[w].name + ": " + reason;
    }
    return "the contacts cannot balance these external wrenches together";
}

/// Throws std::invalid_argument for a problem optimizeForces cannot take (see its declaration).
void checkProblem(const ForceProblem &p)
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

    for (const ForceProblem::NamedWrench &w : p.externalWrenches)
        if (!w.wrench.allFinite())
            throw std::invalid_argument("force refinement: the external wrench '" + w.name + "' is not finite");
}

/// The forces of an optimal programme for `wrenches` (p's, or a share of them).
ForceSolution answer(const ForceProblem &p, const std::vector<Wrench> &wrenches, const Lp &lp)
{
    ForceSolution s;
    s.feasible = true;
    s.objective = lp.objective;
    const int k = primitivesPerContact(p);
    const int m = static_cast<int>(p.contacts.size());
    const double mu = std::min(p.friction, std::tan(std::min(p.maxAngle, std::numbers::pi / 2 - 1e-9)));
    s.forces.assign(p.contacts.size(), Eigen::Vector3d::Zero());
    s.moments.assign(p.contacts.size(), 0.0);
    const double share = 1.0 / static_cast<double>(wrenches.size());
    for (std::size_t w = 0; w < wrenches.size(); ++w) {
        Wrench sum = wrenches[w];
        std::vector<Eigen::Vector3d> forces;
        for (int i = 0; i < m; ++i) {
            const ForceContact &c = p.contacts[static_cast<std::size_t>(i)];
            Eigen::Vector3d f = Eigen::Vector3d::Zero();
            double moment = 0.0;
            for (int j = 0; j < k; ++j) {
                const double a = lp.alpha[static_cast<std::size_t>((static_cast<int>(w) * m + i) * k + j)];
                f += a * primitiveForce(p, c.normal, mu, j);
                moment += a * primitiveMoment(p, j);
            }
            forces.push_back(f);
            s.forces[static_cast<std::size_t>(i)] += share * f;
            s.moments[static_cast<std::size_t>(i)] += share * moment;
            sum.head<3>() += f;
            sum.tail<3>() += c.point.cross(f) + moment * c.normal;
        }
        s.residual = std::max(s.residual, sum.norm());
        if (!p.externalWrenches.empty())
            s.wrenchForces.push_back(std::move(forces));
    }
    return s;
}

std::vector<Wrench> scaled(std::vector<Wrench> wrenches, double share)
{
    for (Wrench &w : wrenches)
        w *= share;
    return wrenches;
}

} // namespace

Eigen::Matrix<double, 6, 1> gravityWrench(double mass, const Eigen::Vector3d &centre, double g)
{
    return gravityWrench(mass, centre, Eigen::Vector3d(0, 0, -g));
}

Eigen::Matrix<double, 6, 1> gravityWrench(double mass, const Eigen::Vector3d &centre, const Eigen::Vector3d &gravity)
{
    const Eigen::Vector3d f = mass * gravity;
    Eigen::Matrix<double, 6, 1> w;
    w << f, centre.cross(f);
    return w;
}

namespace {

/// optimizeForces, and with `largestShare` optimizeLargestShare: a bisection on the share, each
/// step one programme; why the whole cannot be held is asked once.
ForceSolution optimize(const ForceProblem &p, bool largestShare)
{
    checkProblem(p);
    const std::vector<Wrench> wrenches = wrenchesOf(p);
    const Lp whole = solve(p, wrenches, p.friction, true);
    if (whole.optimal)
        return answer(p, wrenches, whole);
    ForceSolution s;
    s.reason = infeasibility(p, wrenches);
    s.share = 0.0;
    if (!largestShare)
        return s;
    Lp best = solve(p, scaled(wrenches, 0.0), p.friction, true);
    if (!best.optimal)
        return s; // not even a squeeze that cancels (Clp gave no optimum)
    double low = 0.0, high = 1.0;
    for (int i = 0; i < 7; ++i) {
        const double mid = 0.5 * (low + high);
        Lp lp = solve(p, scaled(wrenches, mid), p.friction, true);
        if (lp.optimal) {
            low = mid;
            best = std::move(lp);
        } else {
            high = mid;
        }
    }
    ForceSolution partial = answer(p, scaled(wrenches, low), best);
    partial.feasible = false;
    partial.reason = std::move(s.reason);
    partial.share = low;
    return partial;
}

} // namespace

ForceSolution optimizeForces(const ForceProblem &p)
{
    return optimize(p, false);
}

ForceSolution optimizeLargestShare(const ForceProblem &p)
{
    return optimize(p, true);
}

} // namespace gw::sim
