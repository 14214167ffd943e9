#include "model/bodies/hand.h"

#include "model/kinematics/kinematics.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace gw::model {

namespace {

bool isBendingCandidate(const Joint &joint)
{
    return joint.isActuated() && joint.type != JointType::Prismatic && joint.qSize == 1;
}

} // namespace

std::vector<bool> spreadJoints(const Hand &hand)
{
    const KinematicModel &m = *hand.model;
    std::vector<bool> out(m.joints().size(), false);
    KinematicState state(m);
    forwardKinematics(m, state, m.neutralConfiguration());
    auto axisOf = [&](int j) {
        const Joint &joint = m.joints()[j];
        return Eigen::Vector3d(
            (linkWorldPose(state, joint.parentLink).linear() * joint.origin.linear() * joint.axis).normalized());
    };
    for (const Finger &f : hand.fingers) {
        int last = -1; // the revolute joint nearest the tip that moves
        for (int j : f.chain)
            if (isBendingCandidate(m.joints()[j]))
                last = j;
        if (last < 0)
            continue;
        const Eigen::Vector3d bend = axisOf(last);
        for (int j : f.chain) {
            const Joint &joint = m.joints()[j];
            if (j != last && isBendingCandidate(joint)
                && std::abs(axisOf(j).dot(bend)) < std::cos(std::numbers::pi / 4))
                out[static_cast<std::size_t>(j)] = true;
        }
    }
    return out;
}

bool placeholderLimits(const Joint &joint)
{
    return joint.type == JointType::Continuous || !std::isfinite(joint.lower) || !std::isfinite(joint.upper)
        || joint.upper - joint.lower > std::numbers::pi + 1e-3;
}

std::optional<double> placeholderClosing(const Hand &hand, int joint, const Eigen::VectorXd &open)
{
    const Joint &jt = hand.model->joints()[joint];
    if (!isBendingCandidate(jt) || !placeholderLimits(jt))
        return std::nullopt;
    // The positive sense, as every other joint closes toward its upper limit; a quarter turn, about
    // as far as any finger's joint bends.
    const double target = open[jt.qIndex] + std::numbers::pi / 2;
    return jt.type == JointType::Continuous || !std::isfinite(jt.upper) ? target : std::min(target, jt.upper);
}

} // namespace gw::model
