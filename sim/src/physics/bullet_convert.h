#pragma once

// Conversions between Eigen (the model's types) and Bullet (double precision build).

#include <LinearMath/btTransform.h>

#include <Eigen/Geometry>

namespace gw::sim {

inline btVector3 toBullet(const Eigen::Vector3d &v)
{
    return btVector3(v.x(), v.y(), v.z());
}

inline Eigen::Vector3d fromBullet(const btVector3 &v)
{
    return Eigen::Vector3d(v.x(), v.y(), v.z());
}

inline btMatrix3x3 toBullet(const Eigen::Matrix3d &r)
{
    return btMatrix3x3(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0), r(2, 1), r(2, 2));
}

inline btTransform toBullet(const Eigen::Isometry3d &pose)
{
    return btTransform(toBullet(Eigen::Matrix3d(pose.linear())), toBullet(Eigen::Vector3d(pose.translation())));
}

inline Eigen::Isometry3d fromBullet(const btTransform &t)
{
    Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
    const btMatrix3x3 &b = t.getBasis();
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            out.linear()(i, j) = b[i][j];
    out.translation() = fromBullet(t.getOrigin());
    return out;
}

} // namespace gw::sim
