#include "devices/six_dof.h"

#include <cmath>

namespace gw::devices {

static Eigen::Vector3d deadZoned(const Eigen::Vector3d &v, double deadZone)
{
    Eigen::Vector3d out;
    for (int i = 0; i < 3; ++i)
        out[i] = std::abs(v[i]) < deadZone ? 0.0 : v[i];
    return out;
}

Eigen::Isometry3d applySixDof(const Eigen::Isometry3d &pose, const SixDofSample &sample, const SixDofMapping &mapping)
{
    if (!sample.translation.allFinite() || !sample.rotation.allFinite() || !std::isfinite(sample.period)
        || sample.period <= 0.0)
        return pose;
    const Eigen::Vector3d move = mapping.deviceToFrame * deadZoned(sample.translation, mapping.deadZone)
        * (mapping.metresPerSecondPerUnit * sample.period);
    const Eigen::Vector3d turn = mapping.deviceToFrame * deadZoned(sample.rotation, mapping.deadZone)
        * (mapping.radiansPerSecondPerUnit * sample.period);
    Eigen::Isometry3d out = pose;
    out.translation() += move;
    const double angle = turn.norm();
    if (angle > 0.0)
        out.linear() = Eigen::AngleAxisd(angle, turn / angle).toRotationMatrix() * pose.linear();
    return out;
}

} // namespace gw::devices
