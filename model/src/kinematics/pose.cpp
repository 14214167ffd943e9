#include "model/kinematics/pose.h"

#include <cmath>

namespace gw::model {

Eigen::Matrix3d rotationFromRpy(const Eigen::Vector3d &rpy)
{
    return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY())
        * Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
        .toRotationMatrix();
}

Eigen::Vector3d rpyFromRotation(const Eigen::Matrix3d &r)
{
    const double pitch = std::atan2(-r(2, 0), std::hypot(r(0, 0), r(1, 0)));
    if (std::abs(std::cos(pitch)) < 1e-12) // gimbal lock: put all of the z rotation in yaw
        return { 0.0, pitch, std::atan2(-r(0, 1), r(1, 1)) };
    return { std::atan2(r(2, 1), r(2, 2)), pitch, std::atan2(r(1, 0), r(0, 0)) };
}

Eigen::Isometry3d poseFromXyzRpy(const Eigen::Vector3d &xyz, const Eigen::Vector3d &rpy)
{
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = rotationFromRpy(rpy);
    pose.translation() = xyz;
    return pose;
}

bool isFinite(const Eigen::Isometry3d &pose)
{
    return pose.matrix().allFinite();
}

} // namespace gw::model
