#pragma once

#include "model/bodies/hand.h"

#include <Eigen/Geometry>

namespace gw::model {

/// A hand mounted on an arm's flange, as one tree: the arm's links and joints first, then a fixed joint
/// "<flange>_to_<palm root>" placing the hand's root `offset` from the flange, then the hand's. Link or
/// joint names of the hand that the arm uses already get the prefix "hand/". The hand's palm, finger
/// chains and preshapes refer to the combined model. Throws std::invalid_argument naming a flange the
/// arm does not have.
Hand mountOnArm(const KinematicModel &arm, const std::string &flange, const Hand &hand,
    const Eigen::Isometry3d &offset = Eigen::Isometry3d::Identity());

} // namespace gw::model
