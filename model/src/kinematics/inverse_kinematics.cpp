#include "model/kinematics/inverse_kinematics.h"

#include "model/kinematics/jacobian.h"
#include "model/kinematics/kinematics.h"

#include <Eigen/Cholesky>

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

namespace gw::model {

namespace {

/// Everything one solve needs, allocated once.
class Solver {
public:
    Solver(const KinematicModel &model, std::span<const IkTarget> targets, const IkOptions &options)
        : m_model(model)
        , m_targets(targets)
        , m_options(options)
        , m_state(model)
        , m_lower(model.lowerLimits())
        , m_upper(model.upperLimits())
    {
        for (const IkTarget &t : targets)
            m_rows += t.normal ? 6 : 3;
        m_error.resize(m_rows);
        m_jac.resize(m_rows, model.nq());
    }

    /// Weighted residual vector for the state's current link poses.
    double evaluate(const Eigen::VectorXd &q)
    {
        forwardKinematics(m_model, m_state, q);
        int row = 0;
        double cost = 0.0;
        for (const IkTarget &t : m_targets) {
            const Eigen::Isometry3d &pose = m_state.linkPoses[t.link];
            m_error.segment<3>(row) = t.position - pose * t.pointInLink;
            row += 3;
            if (t.normal) {
                const Eigen::Vector3d current = pose.linear() * t.normalInLink;
                m_error.segment<3>(row) = m_options.normalWeight * current.cross(*t.normal);
                row += 3;
            }
        }
        cost = m_error.squaredNorm();
        return cost;
    }

    void jacobian()
    {
        int row = 0;
        for (const IkTarget &t : m_targets) {
            const auto j = linkJacobian(m_model, m_state, t.link, t.pointInLink);
            m_jac.middleRows<3>(row) = j.topRows<3>();
            row += 3;
            if (t.normal) {
                // d(current x target)/dt = (w x current) x target = -[target]x [current]x ... as a
                // rotation rate: the error shrinks along w = current x target.
                const Eigen::Vector3d current = m_state.linkPoses[t.link].linear() * t.normalInLink;
                Eigen::Matrix3d skewTarget, skewCurrent;
                skewTarget << 0, -t.normal->z(), t.normal->y(), t.normal->z(), 0, -t.normal->x(), -t.normal->y(),
                    t.normal->x(), 0;
                skewCurrent << 0, -current.z(), current.y(), current.z(), 0, -current.x(), -current.y(), current.x(), 0;
                m_jac.middleRows<3>(row) = m_options.normalWeight * (skewTarget * skewCurrent) * j.bottomRows<3>();
                row += 3;
            }
        }
    }

    bool converged(IkResult *report)
    {
        bool ok = true;
        int row = 0;
        for (std::size_t i = 0; i < m_targets.size(); ++i) {
            const double r = m_error.segment<3>(row).norm();
            row += 3;
            double angle = 0.0;
            if (m_targets[i].normal) {
                const Eigen::Vector3d current
                    = m_state.linkPoses[m_targets[i].link].linear() * m_targets[i].normalInLink;
                angle = std::acos(std::clamp(current.dot(*m_targets[i].normal), -1.0, 1.0));
                row += 3;
                ok = ok && angle <= m_options.normalTolerance;
            }
            ok = ok && r <= m_options.tolerance;
            if (report) {
                report->residuals[i] = r;
                report->normalErrors[i] = angle;
            }
        }
        return ok;
    }

    /// One Levenberg-Marquardt descent from q; returns its final cost.
    double descend(Eigen::VectorXd &q, int *iterations)
    {
        double cost = evaluate(q);
        double lambda = m_options.damping;
        Eigen::VectorXd trial(q.size());
        Eigen::MatrixXd normal(m_rows, m_rows);
        for (int it = 0; it < m_options.maxIterations; ++it) {
            if (converged(nullptr))
                break;
            ++*iterations;
            jacobian();
            // Joints at a limit that the step would push further out take no part in it.
            const Eigen::VectorXd gradient = m_jac.transpose() * m_error;
            for (int c = 0; c < q.size(); ++c)
                if ((q[c] <= m_lower[c] && gradient[c] < 0) || (q[c] >= m_upper[c] && gradient[c] > 0))
                    m_jac.col(c).setZero();
            normal.noalias() = m_jac * m_jac.transpose();
            bool improved = false;
            for (int tries = 0; tries < 6 && !improved; ++tries) {
                Eigen::MatrixXd damped = normal;
                damped.diagonal().array() += lambda;
                trial = q + m_jac.transpose() * damped.ldlt().solve(m_error);
                trial = trial.cwiseMax(m_lower).cwiseMin(m_upper);
                const Eigen::VectorXd savedError = m_error;
                const double c = evaluate(trial);
                if (c < cost) {
                    q = trial;
                    cost = c;
                    lambda = std::max(lambda * 0.3, 1e-12);
                    improved = true;
                } else {
                    m_error = savedError;
                    lambda *= 10.0;
                }
            }
            if (!improved) {
                evaluate(q);
                break;
            }
        }
        return cost;
    }

    Eigen::VectorXd randomConfiguration(std::mt19937 &rng)
    {
        Eigen::VectorXd q(m_model.nq());
        for (int c = 0; c < q.size(); ++c) {
            const double lo = std::isfinite(m_lower[c]) ? m_lower[c] : -M_PI;
            const double hi = std::isfinite(m_upper[c]) ? m_upper[c] : M_PI;
            q[c] = std::uniform_real_distribution<double>(lo, hi)(rng);
        }
        return q;
    }

private:
    const KinematicModel &m_model;
    std::span<const IkTarget> m_targets;
    const IkOptions &m_options;
    KinematicState m_state;
    Eigen::VectorXd m_lower, m_upper;
    int m_rows = 0;
    Eigen::VectorXd m_error;
    Eigen::MatrixXd m_jac;
};

} // namespace

IkResult solveIk(const KinematicModel &model, const Eigen::VectorXd &start, std::span<const IkTarget> targets,
    const IkOptions &options)
{
    if (start.size() != model.nq())
        throw std::invalid_argument("solveIk: start configuration size: expected " + std::to_string(model.nq())
            + ", got " + std::to_string(start.size()));
    for (const IkTarget &t : targets) {
        if (t.link < 0 || t.link >= static_cast<int>(model.links().size()))
            throw std::invalid_argument("solveIk: target link " + std::to_string(t.link) + " does not exist");
        if (!t.position.allFinite() || !t.pointInLink.allFinite() || (t.normal && !t.normal->allFinite()))
            throw std::invalid_argument(
                "solveIk: the target for link '" + model.links()[t.link].name + "' is not finite");
    }

    IkResult result;
    result.residuals.assign(targets.size(), 0.0);
    result.normalErrors.assign(targets.size(), 0.0);
    Solver solver(model, targets, options);
    std::mt19937 rng(options.seed);

    Eigen::VectorXd q = clampToLimits(model, start);
    double bestCost = std::numeric_limits<double>::infinity();
    for (int attempt = 0; attempt <= options.restarts; ++attempt) {
        if (attempt > 0)
            q = solver.randomConfiguration(rng);
        ++result.attempts;
        const double cost = solver.descend(q, &result.iterations);
        if (cost < bestCost) {
            bestCost = cost;
            result.q = q;
            result.success = solver.converged(&result);
        }
        if (result.success)
            break;
    }
    solver.evaluate(result.q);
    result.success = solver.converged(&result);
    return result;
}

} // namespace gw::model
