#include "model/kinematics/kinematic_model.h"

#include <algorithm>
#include <limits>
#include <set>
#include <stdexcept>

namespace gw::model {

std::string_view jointTypeName(JointType type)
{
    switch (type) {
    case JointType::Revolute:
        return "revolute";
    case JointType::Continuous:
        return "continuous";
    case JointType::Prismatic:
        return "prismatic";
    case JointType::Fixed:
        return "fixed";
    case JointType::Floating:
        return "floating";
    case JointType::Planar:
        return "planar";
    }
    return "unknown";
}

static int coordinatesOf(JointType type)
{
    switch (type) {
    case JointType::Revolute:
    case JointType::Continuous:
    case JointType::Prismatic:
        return 1;
    case JointType::Floating:
        return 6;
    case JointType::Planar:
        return 3;
    case JointType::Fixed:
        return 0;
    }
    return 0;
}

int KinematicModel::addLink(Link link)
{
    m_finalized = false;
    m_links.push_back(std::move(link));
    return static_cast<int>(m_links.size()) - 1;
}

int KinematicModel::addJoint(Joint joint)
{
    const int n = static_cast<int>(m_links.size());
    if (joint.parentLink < 0 || joint.parentLink >= n || joint.childLink < 0 || joint.childLink >= n)
        throw std::invalid_argument("joint '" + joint.name + "' connects a link that does not exist");
    if (joint.parentLink == joint.childLink)
        throw std::invalid_argument(
            "joint '" + joint.name + "' connects link '" + m_links[joint.parentLink].name + "' to itself");
    m_finalized = false;
    m_joints.push_back(std::move(joint));
    return static_cast<int>(m_joints.size()) - 1;
}

void KinematicModel::finalize()
{
    std::set<std::string_view> names;
    for (const Link &l : m_links)
        if (!names.insert(l.name).second)
            throw std::invalid_argument("two links are named '" + l.name + "'");
    names.clear();
    for (const Joint &j : m_joints)
        if (!names.insert(j.name).second)
            throw std::invalid_argument("two joints are named '" + j.name + "'");

    for (Link &l : m_links) {
        l.parentJoint = -1;
        l.childJoints.clear();
    }
    for (int j = 0; j < static_cast<int>(m_joints.size()); ++j) {
        Link &child = m_links[m_joints[j].childLink];
        if (child.parentJoint >= 0)
            throw std::invalid_argument("link '" + child.name + "' has two parent joints, '"
                + m_joints[child.parentJoint].name + "' and '" + m_joints[j].name + "'");
        child.parentJoint = j;
        m_links[m_joints[j].parentLink].childJoints.push_back(j);
    }

    m_root = -1;
    for (int l = 0; l < static_cast<int>(m_links.size()); ++l) {
        if (m_links[l].parentJoint >= 0)
            continue;
        if (m_root >= 0)
            throw std::invalid_argument(
                "the model has two root links, '" + m_links[m_root].name + "' and '" + m_links[l].name + "'");
        m_root = l;
    }
    if (m_root < 0)
        throw std::invalid_argument(m_links.empty() ? "the model has no links" : "the joints form a cycle");

    // Depth-first from the root, children in the order their joints were added: parents come before
    // children and each finger's joints stay together (as Pinocchio orders them).
    m_order.clear();
    std::vector<int> stack{ m_root };
    std::size_t reached = 0;
    while (!stack.empty()) {
        const int l = stack.back();
        stack.pop_back();
        ++reached;
        if (l != m_root)
            m_order.push_back(m_links[l].parentJoint);
        const auto &children = m_links[l].childJoints;
        for (auto it = children.rbegin(); it != children.rend(); ++it)
            stack.push_back(m_joints[*it].childLink);
    }
    if (reached != m_links.size())
        throw std::invalid_argument("the joints form a cycle");

    m_actuated.clear();
    m_nq = 0;
    for (int j : m_order) {
        Joint &joint = m_joints[j];
        joint.qIndex = -1;
        joint.qSize = 0;
        if (joint.mimic) {
            const int leader = joint.mimic->joint;
            if (leader < 0 || leader >= static_cast<int>(m_joints.size()) || leader == j)
                throw std::invalid_argument("mimic joint '" + joint.name + "' follows a joint that does not exist");
            if (m_joints[leader].mimic)
                throw std::invalid_argument(
                    "mimic joint '" + joint.name + "' follows mimic joint '" + m_joints[leader].name + "'");
            if (coordinatesOf(joint.type) != 1 || coordinatesOf(m_joints[leader].type) != 1)
                throw std::invalid_argument("mimic joint '" + joint.name + "' must be a one-DOF joint following one");
            continue;
        }
        const int n = coordinatesOf(joint.type);
        if (n == 0)
            continue;
        joint.qIndex = m_nq;
        joint.qSize = n;
        m_nq += n;
        m_actuated.push_back(j);
    }
    m_finalized = true;
}

int KinematicModel::linkIndex(std::string_view name) const
{
    for (int i = 0; i < static_cast<int>(m_links.size()); ++i)
        if (m_links[i].name == name)
            return i;
    return -1;
}

int KinematicModel::jointIndex(std::string_view name) const
{
    for (int i = 0; i < static_cast<int>(m_joints.size()); ++i)
        if (m_joints[i].name == name)
            return i;
    return -1;
}

int KinematicModel::bodyOf(int link) const
{
    while (m_links.at(static_cast<std::size_t>(link)).parentJoint >= 0) {
        const Joint &joint = m_joints[static_cast<std::size_t>(m_links[static_cast<std::size_t>(link)].parentJoint)];
        if (joint.type != JointType::Fixed)
            break;
        link = joint.parentLink;
    }
    return link;
}

std::vector<int> KinematicModel::leafLinks() const
{
    std::vector<int> leaves;
    for (int i = 0; i < static_cast<int>(m_links.size()); ++i)
        if (m_links[i].childJoints.empty())
            leaves.push_back(i);
    return leaves;
}

Eigen::VectorXd KinematicModel::lowerLimits() const
{
    Eigen::VectorXd lo = Eigen::VectorXd::Constant(m_nq, -std::numeric_limits<double>::infinity());
    for (int j : m_actuated)
        if (m_joints[j].hasLimits && m_joints[j].qSize == 1)
            lo[m_joints[j].qIndex] = m_joints[j].lower;
    return lo;
}

Eigen::VectorXd KinematicModel::upperLimits() const
{
    Eigen::VectorXd hi = Eigen::VectorXd::Constant(m_nq, std::numeric_limits<double>::infinity());
    for (int j : m_actuated)
        if (m_joints[j].hasLimits && m_joints[j].qSize == 1)
            hi[m_joints[j].qIndex] = m_joints[j].upper;
    return hi;
}

Eigen::VectorXd KinematicModel::neutralConfiguration() const
{
    return Eigen::VectorXd::Zero(m_nq).cwiseMax(lowerLimits()).cwiseMin(upperLimits());
}

} // namespace gw::model
