#pragma once

#include "model/kinematics/kinematic_model.h"
#include "model/kinematics/kinematic_state.h"

#include <Eigen/Core>

namespace gw::model {

/// The 6 x nq Jacobian of a point fixed in a link, in the model's root frame: rows 0-2 map joint
/// velocities to the point's linear velocity (m/s), rows 3-5 to the link's angular velocity (rad/s).
/// Mimic joints contribute through their leaders (multiplier times their column). `state` must hold
/// the link poses of a forwardKinematics() call; `pointInLink` is in the link's frame (metres).
Eigen::Matrix<double, 6, Eigen::Dynamic> linkJacobian(const KinematicModel &model, const KinematicState &state,
    int link, const Eigen::Vector3d &pointInLink = Eigen::Vector3d::Zero());

} // namespace gw::model
