#pragma once

#include "model/kinematics/inverse_kinematics.h"

#include <memory>
#include <span>

namespace gw::app {

/// The Orocos KDL baseline for fingertip IK, on the same chains as Graspwright's solver: one KDL chain
/// from the model's root to each target's point, solved one after another with KDL's
/// Levenberg-Marquardt position solver weighted for position only (ChainIkSolverPos_LMA). KDL has no
/// joint limits in that solver and no mimic joints: its answer is clamped into the limits and mimic
/// joints follow their leaders, as the model says, before the residuals are measured.
class KdlFingertipSolver {
public:
    KdlFingertipSolver(const model::KinematicModel &model, std::span<const model::IkTarget> targets);
    ~KdlFingertipSolver();

    /// Solves from `start`, then, while the clamped answer misses, from up to `restarts` random
    /// configurations within the limits (as TRAC-IK's KDL baseline does). The targets' positions may
    /// differ from construction, their links may not.
    model::IkResult solve(const Eigen::VectorXd &start, std::span<const model::IkTarget> targets,
        double tolerance = 1e-5, int restarts = 0, unsigned seed = 1);

    /// KDL's forward kinematics of every target's chain at q: the target points, root frame.
    void forward(const Eigen::VectorXd &q, std::vector<Eigen::Vector3d> &points);
    /// KDL's Jacobian of every target's chain at q (6 x chain joints each); returns the sum of their
    /// entries, so that a benchmark cannot optimise the work away.
    double jacobians(const Eigen::VectorXd &q);

private:
    struct Chain;
    const model::KinematicModel &m_model;
    std::vector<std::unique_ptr<Chain>> m_chains;
};

} // namespace gw::app
