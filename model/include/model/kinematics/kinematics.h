#pragma once

#include "model/kinematics/kinematic_model.h"
#include "model/kinematics/kinematic_state.h"

namespace gw::model {

/// Computes every link pose of `state` for configuration `q` (radians, metres). Mimic joints follow
/// their leaders. Throws std::invalid_argument "expected N, got M" when q has the wrong size, or
/// when the state was built for another model.
void forwardKinematics(const KinematicModel &model, KinematicState &state, const Eigen::VectorXd &q);

/// The pose of a link in the world frame (state.base * linkPoses[link]).
Eigen::Isometry3d linkWorldPose(const KinematicState &state, int link);

/// q with every actuated coordinate clamped into its joint's limits.
Eigen::VectorXd clampToLimits(const KinematicModel &model, const Eigen::VectorXd &q);

} // namespace gw::model
