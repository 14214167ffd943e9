#include "model/kinematics/jacobian.h"

#include "model/kinematics/pose.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace gw::model {

namespace {

/// Angular velocity in the parent frame per unit rate of roll, pitch and yaw (R = Rz Ry Rx).
Eigen::Matrix3d rpyRateMatrix(const Eigen::Vector3d &rpy)
{
    const double cp = std::cos(rpy.y()), sp = std::sin(rpy.y());
    const double cy = std::cos(rpy.z()), sy = std::sin(rpy.z());
    Eigen::Matrix3d e;
    e << cy * cp, -sy, 0, sy * cp, cy, 0, -sp, 0, 1;
    return e;
}

} // namespace

Eigen::Matrix<double, 6, Eigen::Dynamic> linkJacobian(
    const KinematicModel &model, const KinematicState &state, int link, const Eigen::Vector3d &pointInLink)
{
    if (link < 0 || link >= static_cast<int>(model.links().size()))
        throw std::invalid_argument("linkJacobian: no link " + std::to_string(link));
    if (state.linkPoses.size() != model.links().size())
        throw std::invalid_argument("linkJacobian: state link count: expected " + std::to_string(model.links().size())
            + ", got " + std::to_string(state.linkPoses.size()));
    Eigen::Matrix<double, 6, Eigen::Dynamic> jac = Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, model.nq());
    const Eigen::Vector3d point = state.linkPoses[link] * pointInLink;
    const auto &joints = model.joints();
    for (int j = model.links()[link].parentJoint; j >= 0; j = model.links()[joints[j].parentLink].parentJoint) {
        const Joint &joint = joints[j];
        int column = joint.qIndex;
        double scale = 1.0;
        if (joint.mimic) {
            column = joints[joint.mimic->joint].qIndex;
            scale = joint.mimic->multiplier;
        }
        if (column < 0)
            continue; // fixed joint, or a mimic of a joint with no coordinate
        // The joint frame before its own motion: parent link pose * origin.
        const Eigen::Isometry3d frame = state.linkPoses[joint.parentLink] * joint.origin;
        const Eigen::Vector3d axis = frame.linear() * joint.axis;
        switch (joint.type) {
        case JointType::Revolute:
        case JointType::Continuous:
            jac.block<3, 1>(0, column) += scale * axis.cross(point - frame.translation());
            jac.block<3, 1>(3, column) += scale * axis;
            break;
        case JointType::Prismatic:
            jac.block<3, 1>(0, column) += scale * axis;
            break;
        case JointType::Floating: {
            const double *q = state.q.data() + joint.qIndex;
            const Eigen::Vector3d origin = state.linkPoses[joint.childLink].translation();
            for (int k = 0; k < 3; ++k)
                jac.block<3, 1>(0, column + k) = frame.linear().col(k);
            const Eigen::Matrix3d rates = frame.linear() * rpyRateMatrix({ q[3], q[4], q[5] });
            for (int k = 0; k < 3; ++k) {
                jac.block<3, 1>(0, column + 3 + k) = rates.col(k).cross(point - origin);
                jac.block<3, 1>(3, column + 3 + k) = rates.col(k);
            }
            break;
        }
        case JointType::Planar: {
            const Eigen::Vector3d n = joint.axis.normalized();
            const Eigen::Vector3d u = n.unitOrthogonal(), v = n.cross(u);
            const Eigen::Vector3d origin = state.linkPoses[joint.childLink].translation();
            jac.block<3, 1>(0, column) = frame.linear() * u;
            jac.block<3, 1>(0, column + 1) = frame.linear() * v;
            jac.block<3, 1>(0, column + 2) = axis.cross(point - origin);
            jac.block<3, 1>(3, column + 2) = axis;
            break;
        }
        case JointType::Fixed:
            break;
        }
    }
    return jac;
}

} // namespace gw::model
