#pragma once

#include "model/inverse_kinematics.h"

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

    /// Solves from `start`; the targets' positions may differ from construction, their links may not.
    model::IkResult solve(const Eigen::VectorXd &start, std::span<const model::IkTarget> targets,
                          double tolerance = 1e-5);

private:
    struct Chain;
    const model::KinematicModel &m_model;
    std::vector<std::unique_ptr<Chain>> m_chains;
};

} // namespace gw::app
