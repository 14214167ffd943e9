#pragma once

#include "model/geometry/geometry.h"

#include <Eigen/Geometry>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace gw::model {

enum class JointType { Revolute, Continuous, Prismatic, Fixed, Floating, Planar };

/// The URDF spelling of a joint type ("revolute", "floating", ...).
std::string_view jointTypeName(JointType type);

/// A joint that follows another: value = multiplier * value(joint) + offset.
struct Mimic {
    int joint = -1; ///< index of the followed joint in KinematicModel::joints()
    double multiplier = 1.0;
    double offset = 0.0;
};

/// A joint between two links. Its frame is `origin` in the parent link's frame; the child link's
/// frame is the joint frame moved by the joint's value along or about `axis` (a unit vector in the
/// joint frame).
struct Joint {
    std::string name;
    JointType type = JointType::Fixed;
    int parentLink = -1;
    int childLink = -1;
    Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
    Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
    bool hasLimits = false;
    double lower = 0.0; ///< radians or metres
    double upper = 0.0; ///< radians or metres
    double maxEffort = 0.0;
    double maxVelocity = 0.0;
    std::optional<Mimic> mimic;

    // Filled by KinematicModel::finalize().
    int qIndex = -1; ///< first coordinate in the configuration vector q, -1 when not actuated
    int qSize = 0;   ///< 1 for revolute/continuous/prismatic, 6 floating (xyz rpy), 3 planar (x y theta)

    bool isActuated() const { return qIndex >= 0; }
};

struct Inertial {
    double mass = 0.0; ///< kilograms
    Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
    Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero(); ///< kg m^2 about the centre of mass
};

struct Link {
    std::string name;
    int parentJoint = -1;         ///< -1 for the root
    std::vector<int> childJoints; ///< filled by finalize()
    std::vector<Geometry> visuals;
    std::vector<Geometry> collisions;
    Inertial inertial;
};

/// The constant tree of links and joints of a hand, arm or object (the "Model" of a Model/State
/// split). Built through addLink()/addJoint() and then finalize(); constant afterwards.
class KinematicModel {
public:
    std::string name;

    int addLink(Link link);
    /// Adds a joint between two links added before. Throws std::invalid_argument on a bad index.
    int addJoint(Joint joint);
    /// Checks the tree (one root, no cycles, names unique, mimics valid), orders the joints from
    /// the root outwards and assigns configuration coordinates. Throws std::invalid_argument with
    /// the reason.
    void finalize();

    const std::vector<Link> &links() const { return m_links; }
    const std::vector<Joint> &joints() const { return m_joints; }
    /// Joint indices depth-first from the root: parents before children, each branch contiguous.
    const std::vector<int> &jointOrder() const { return m_order; }
    /// Joints with configuration coordinates, in q order.
    const std::vector<int> &actuatedJoints() const { return m_actuated; }
    /// The number of configuration coordinates (length of q).
    int nq() const { return m_nq; }
    int rootLink() const { return m_root; }
    bool isFinalized() const { return m_finalized; }

    /// Index of the link or joint of that name, -1 if there is none.
    int linkIndex(std::string_view name) const;
    int jointIndex(std::string_view name) const;

    /// Links with no child joints (fingertips of a hand, for example).
    std::vector<int> leafLinks() const;
    /// The link that carries `link` as one rigid body: itself, or its first ancestor whose joint
    /// moves (a fingertip fixed to its distal link moves with it).
    int bodyOf(int link) const;
    /// Bounds of q: joint limits where the joint has them, +-infinity elsewhere.
    Eigen::VectorXd lowerLimits() const;
    Eigen::VectorXd upperLimits() const;
    /// q inside the limits nearest to zero: the neutral configuration.
    Eigen::VectorXd neutralConfiguration() const;

private:
    std::vector<Link> m_links;
    std::vector<Joint> m_joints;
    std::vector<int> m_order;
    std::vector<int> m_actuated;
    int m_nq = 0;
    int m_root = -1;
    bool m_finalized = false;
};

} // namespace gw::model
