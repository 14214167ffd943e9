#include "model/kinematics/kinematics.h"

#include "model/kinematics/pose.h"

#include <stdexcept>
#include <string>

namespace gw::model {

KinematicState::KinematicState(const KinematicModel &model)
    : q(model.neutralConfiguration())
    , jointValues(model.joints().size(), 0.0)
    , linkPoses(model.links().size(), Eigen::Isometry3d::Identity())
{
}

static void checkSize(const char *what, std::size_t expected, std::size_t got)
{
    if (expected != got)
        throw std::invalid_argument(
            std::string(what) + ": expected " + std::to_string(expected) + ", got " + std::to_string(got));
}

/// The motion of a joint's child frame relative to the joint frame.
static Eigen::Isometry3d jointMotion(const Joint &joint, const double *q, double value)
{
    Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
    switch (joint.type) {
    case JointType::Revolute:
    case JointType::Continuous:
        m.linear() = Eigen::AngleAxisd(value, joint.axis).toRotationMatrix();
        break;
    case JointType::Prismatic:
        m.translation() = value * joint.axis;
        break;
    case JointType::Floating:
        m = poseFromXyzRpy({ q[0], q[1], q[2] }, { q[3], q[4], q[5] });
        break;
    case JointType::Planar: {
        // x, y along two axes orthogonal to the plane normal, theta about it
        const Eigen::Vector3d n = joint.axis.normalized();
        const Eigen::Vector3d u = n.unitOrthogonal();
        const Eigen::Vector3d v = n.cross(u);
        m.translation() = q[0] * u + q[1] * v;
        m.linear() = Eigen::AngleAxisd(q[2], n).toRotationMatrix();
        break;
    }
    case JointType::Fixed:
        break;
    }
    return m;
}

void forwardKinematics(const KinematicModel &model, KinematicState &state, const Eigen::VectorXd &q)
{
    if (!model.isFinalized())
        throw std::invalid_argument("forwardKinematics: the model is not finalized");
    checkSize("forwardKinematics: configuration size", static_cast<std::size_t>(model.nq()),
        static_cast<std::size_t>(q.size()));
    checkSize("forwardKinematics: state link count", model.links().size(), state.linkPoses.size());
    checkSize("forwardKinematics: state joint count", model.joints().size(), state.jointValues.size());

    state.q = q;
    const auto &joints = model.joints();
    for (int j : model.actuatedJoints())
        state.jointValues[j] = q[joints[j].qIndex];
    for (int j = 0; j < static_cast<int>(joints.size()); ++j)
        if (joints[j].mimic)
            state.jointValues[j]
                = joints[j].mimic->multiplier * state.jointValues[joints[j].mimic->joint] + joints[j].mimic->offset;

    state.linkPoses[model.rootLink()] = Eigen::Isometry3d::Identity();
    for (int j : model.jointOrder()) {
        const Joint &joint = joints[j];
        const double *coords = joint.qIndex >= 0 ? q.data() + joint.qIndex : nullptr;
        state.linkPoses[joint.childLink]
            = state.linkPoses[joint.parentLink] * joint.origin * jointMotion(joint, coords, state.jointValues[j]);
    }
}

Eigen::Isometry3d linkWorldPose(const KinematicState &state, int link)
{
    return state.base * state.linkPoses.at(static_cast<std::size_t>(link));
}

Eigen::VectorXd clampToLimits(const KinematicModel &model, const Eigen::VectorXd &q)
{
    checkSize(
        "clampToLimits: configuration size", static_cast<std::size_t>(model.nq()), static_cast<std::size_t>(q.size()));
    return q.cwiseMax(model.lowerLimits()).cwiseMin(model.upperLimits());
}

} // namespace gw::model
