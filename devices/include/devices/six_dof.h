#pragma once

#include <Eigen/Geometry>

namespace gw::devices {

/// One reading of a 6-DOF device (SpaceNavigator, tracker deltas): translation and rotation axes in
/// the device's frame, in raw device units, over `period` seconds.
struct SixDofSample {
    Eigen::Vector3d translation = Eigen::Vector3d::Zero();
    Eigen::Vector3d rotation = Eigen::Vector3d::Zero();
    double period = 0.0;
};

/// How raw device units become motion: metres per second and radians per second per unit, a dead
/// zone in raw units below which an axis reads as zero, and the rotation from the device's axes to
/// the frame being moved in (the camera or the world).
struct SixDofMapping {
    double metresPerSecondPerUnit = 0.1 / 350.0;  // full deflection (about 350) moves 10 cm/s
    double radiansPerSecondPerUnit = 0.8 / 350.0; // full twist turns 0.8 rad/s
    double deadZone = 8.0;
    Eigen::Matrix3d deviceToFrame = Eigen::Matrix3d::Identity();
};

/// The pose after applying one sample: translation along, and rotation about the pose's own origin,
/// both expressed in the mapping's frame. Poses are in metres; non-finite samples leave the pose as
/// it is.
Eigen::Isometry3d applySixDof(const Eigen::Isometry3d &pose, const SixDofSample &sample, const SixDofMapping &mapping);

} // namespace gw::devices
