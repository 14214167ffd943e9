// Forward kinematics cross-checked against an independent composition of transforms: each link's pose
// built here straight from urdfdom's joint data, recursively from the root, for random configurations.
#include "model/io/urdf_import.h"
#include "model/kinematics/kinematics.h"

#include <urdf_parser/urdf_parser.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

using namespace gw::model;
namespace fs = std::filesystem;

namespace {

Eigen::Isometry3d pose(const urdf::Pose &p)
{
    Eigen::Quaterniond q(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z);
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.linear() = q.normalized().toRotationMatrix();
    t.translation() << p.position.x, p.position.y, p.position.z;
    return t;
}

/// Link poses by name, from urdfdom's tree and joint values by name (mimic joints resolved here too).
void compose(const urdf::LinkConstSharedPtr &link, const Eigen::Isometry3d &parent,
    const std::map<std::string, double> &values, std::map<std::string, Eigen::Isometry3d> &out)
{
    out[link->name] = parent;
    for (const auto &joint : link->child_joints) {
        double v = 0.0;
        if (joint->mimic)
            v = joint->mimic->multiplier * values.at(joint->mimic->joint_name) + joint->mimic->offset;
        else if (values.count(joint->name))
            v = values.at(joint->name);
        const Eigen::Vector3d axis(joint->axis.x, joint->axis.y, joint->axis.z);
        Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
        if (joint->type == urdf::Joint::REVOLUTE || joint->type == urdf::Joint::CONTINUOUS)
            motion.linear() = Eigen::AngleAxisd(v, axis.normalized()).toRotationMatrix();
        else if (joint->type == urdf::Joint::PRISMATIC)
            motion.translation() = v * axis.normalized();
        for (const auto &child : link->child_links)
            if (child->name == joint->child_link_name)
                compose(child, parent * pose(joint->parent_to_joint_origin_transform) * motion, values, out);
    }
}

std::string stemName(const ::testing::TestParamInfo<std::string> &info)
{
    std::string n = fs::path(info.param).stem().string();
    for (char &c : n)
        if (!std::isalnum(static_cast<unsigned char>(c)))
            c = '_';
    return n;
}

class FkCrossCheck : public ::testing::TestWithParam<std::string> { };

TEST_P(FkCrossCheck, MatchesIndependentComposition)
{
    const fs::path file = GetParam();
    if (!fs::exists(file))
        GTEST_SKIP() << "not found: " << file;
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    const urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDF(text.str());
    ASSERT_TRUE(urdf);
    const UrdfImport imported = importUrdf(file);
    const KinematicModel &m = *imported.model;
    std::mt19937 rng(11);
    KinematicState s(m);
    for (int trial = 0; trial < 50; ++trial) {
        Eigen::VectorXd q(m.nq());
        std::map<std::string, double> values;
        for (int j : m.actuatedJoints()) {
            const Joint &joint = m.joints()[j];
            const double lo = joint.hasLimits ? joint.lower : -3.0, hi = joint.hasLimits ? joint.upper : 3.0;
            q[joint.qIndex] = std::uniform_real_distribution<double>(lo, hi)(rng);
            values[joint.name] = q[joint.qIndex];
        }
        forwardKinematics(m, s, q);
        std::map<std::string, Eigen::Isometry3d> expected;
        compose(urdf->getRoot(), Eigen::Isometry3d::Identity(), values, expected);
        ASSERT_EQ(expected.size(), m.links().size());
        for (std::size_t l = 0; l < m.links().size(); ++l)
            EXPECT_TRUE(s.linkPoses[l].isApprox(expected.at(m.links()[l].name), 1e-12)) << m.links()[l].name;
    }
}

INSTANTIATE_TEST_SUITE_P(Hands, FkCrossCheck,
    ::testing::Values(std::string(GW_RESOURCES) + "/hands/trident/trident.urdf",
        std::string(GW_RESOURCES) + "/hands/dexter/dexter.urdf",
        std::string(GW_RESOURCES) + "/arms/sevenarm/sevenarm.urdf",
        std::string(GW_SHARED_DATA) + "/hands/schunk_sdh/schunk_description/urdf/sdh/sdh_expanded.urdf",
        std::string(GW_SHARED_DATA)
            + "/hands/allegro_hand/allegro_hand_description/allegro_hand_description_right.urdf",
        std::string(GW_SHARED_DATA)
            + "/hands/robotiq_2f_85/robotiq_2f_85_gripper_visualization/urdf/robotiq_arg2f_85_model_expanded.urdf",
        std::string(GW_SHARED_DATA) + "/hands/panda_gripper_dexurdf/panda_gripper_glb.urdf"),
    stemName);

} // namespace
