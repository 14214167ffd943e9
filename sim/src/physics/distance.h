#pragma once

// Signed distances between Bullet shapes (GJK, with EPA for penetration), for closing fingers onto
// an object and for touch sensors.

#include <btBulletCollisionCommon.h>

#include <Eigen/Core>

namespace gw::sim {

/// The closest points of two shapes: positive distance when apart, negative when they penetrate.
struct ClosestPoints {
    double distance = 1e30;
    Eigen::Vector3d onA = Eigen::Vector3d::Zero(); ///< world frame
    Eigen::Vector3d onB = Eigen::Vector3d::Zero();
    Eigen::Vector3d normalOnB = Eigen::Vector3d::UnitZ(); ///< unit, out of B toward A
};

/// Between two convex shapes or compounds of convex shapes (every child pair; the nearest wins).
ClosestPoints closestPoints(
    const btCollisionShape &a, const btTransform &poseA, const btCollisionShape &b, const btTransform &poseB);

} // namespace gw::sim
