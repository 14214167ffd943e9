#pragma once

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>

namespace gw::sim {

/// t1 = n x e normalised, e the coordinate axis with the smallest |n_i| (the first on a tie).
inline Eigen::Vector3d firstTangent(const Eigen::Vector3d &n)
{
    int axis = 0;
    for (int i = 1; i < 3; ++i)
        if (std::abs(n[i]) < std::abs(n[axis]))
            axis = i;
    return n.cross(Eigen::Vector3d::Unit(axis)).normalized();
}

/// Edge j of k of a friction cone linearised about unit normal n: unit normal component plus mu times
/// the unit tangent at angle 2 pi j / k from t1 (t2 = n x t1).
inline Eigen::Vector3d coneEdge(const Eigen::Vector3d &n, double mu, int j, int k)
{
    const Eigen::Vector3d t1 = firstTangent(n), t2 = n.cross(t1);
    const double a = 2.0 * std::numbers::pi * j / k;
    return n + mu * (std::cos(a) * t1 + std::sin(a) * t2);
}

} // namespace gw::sim
