#pragma once

#include <Eigen/Geometry>

namespace gw::model {

/// Rotation from roll, pitch, yaw in radians, URDF convention: R = Rz(yaw) * Ry(pitch) * Rx(roll).
Eigen::Matrix3d rotationFromRpy(const Eigen::Vector3d &rpy);

/// Roll, pitch, yaw in radians of a rotation, the inverse of rotationFromRpy (pitch in [-pi/2,
/// pi/2]).
Eigen::Vector3d rpyFromRotation(const Eigen::Matrix3d &rotation);

/// A rigid transform from a translation in metres and roll, pitch, yaw in radians.
Eigen::Isometry3d poseFromXyzRpy(const Eigen::Vector3d &xyz, const Eigen::Vector3d &rpy);

/// True when every coefficient of the transform is finite.
bool isFinite(const Eigen::Isometry3d &pose);

} // namespace gw::model
