// Hands: palm and fingers detected from the tree, hand descriptions, and hands mounted on an arm.
#include "model/bodies/hand.h"
#include "model/bodies/mount.h"
#include "model/bodies/world.h"
#include "model/core/errors.h"
#include "model/kinematics/jacobian.h"
#include "model/kinematics/kinematics.h"

#include "scratch.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include <unistd.h>

using namespace gw::model;
namespace fs = std::filesystem;

namespace {

const fs::path kResources = GW_RESOURCES;
const fs::path kShared = fs::path(GW_SHARED_DATA) / "hands";

std::vector<std::string> tipNames(const Hand &h)
{
    std::vector<std::string> names;
    for (const Finger &f : h.fingers)
        names.push_back(h.model->links()[f.tipLink].name);
    return names;
}

TEST(Hand, DetectedFromTheTridentUrdf)
{
    const Hand h = loadHand(kResources / "hands/trident/trident.urdf");
    EXPECT_EQ(h.model->links()[h.palmLink].name, "palm");
    EXPECT_EQ(tipNames(h), (std::vector<std::string>{ "finger_1_tip", "finger_2_tip", "thumb_tip" }));
    EXPECT_FALSE(h.fingers[0].thumb);
    EXPECT_TRUE(h.fingers[2].thumb);
    // the thumb's chain: base (fixed), proximal, distal, tip (fixed)
    ASSERT_EQ(h.fingers[2].chain.size(), 4u);
    EXPECT_EQ(h.model->joints()[h.fingers[2].chain[1]].name, "thumb_proximal_joint");
    // tip links without geometry: the contact is at the tip frame's origin
    EXPECT_TRUE(h.fingers[0].contactPoint.isZero());
    ASSERT_EQ(h.preshapes.size(), 2u);
    // The knuckle turns the thumb about the palm's normal, across its bending joints: a spread
    // joint, which "closed" leaves where "open" has it; the bending joints go to their upper limits.
    const int knuckle = h.model->joints()[h.model->jointIndex("knuckle")].qIndex;
    EXPECT_EQ(h.preshape("closed")[knuckle], h.preshape("open")[knuckle]);
    const int proximal = h.model->joints()[h.model->jointIndex("thumb_proximal_joint")].qIndex;
    EXPECT_EQ(h.preshape("closed")[proximal], h.model->upperLimits()[proximal]);
}

TEST(Hand, DescriptionRefinesDetection)
{
    const Hand h = loadHand(kResources / "hands/trident/trident.gwhand.xml");
    ASSERT_EQ(h.fingers.size(), 3u);
    const Finger *thumb = h.finger("thumb");
    ASSERT_TRUE(thumb);
    EXPECT_TRUE(thumb->thumb);
    EXPECT_EQ(thumb->weight, 1.5);
    EXPECT_EQ(thumb->maxForce, 15.0);
    EXPECT_TRUE(thumb->contactPoint.isApprox(Eigen::Vector3d(0.0115, 0, -0.0115)));
    EXPECT_TRUE(thumb->contactNormal.isApprox(Eigen::Vector3d::UnitX()));
    const Eigen::VectorXd pinch = h.preshape("pen-pinch");
    EXPECT_EQ(pinch[h.model->joints()[h.model->jointIndex("thumb_distal_joint")].qIndex], 1.1089);
    EXPECT_EQ(pinch[h.model->joints()[h.model->jointIndex("knuckle")].qIndex], 0.0);
    try {
        h.preshape("fist");
        FAIL();
    } catch (const std::invalid_argument &e) {
        EXPECT_STREQ(e.what(), "the hand has no preshape 'fist'");
    }
}

TEST(Hand, DescriptionRoundTrip)
{
    const Hand h = loadHand(kResources / "hands/trident/trident.gwhand.xml");
    const fs::path file = gw::test::scratchRoot() / "hand.gwhand.xml";
    {
        std::ofstream(file) << writeHandDescription(h, file);
    }
    const Hand back = loadHand(file);
    ASSERT_EQ(back.fingers.size(), h.fingers.size());
    for (std::size_t i = 0; i < h.fingers.size(); ++i) {
        EXPECT_EQ(back.fingers[i].name, h.fingers[i].name);
        EXPECT_EQ(back.fingers[i].tipLink, h.fingers[i].tipLink);
        EXPECT_EQ(back.fingers[i].weight, h.fingers[i].weight);
        EXPECT_TRUE(back.fingers[i].contactPoint.isApprox(h.fingers[i].contactPoint, 1e-15));
    }
    EXPECT_EQ(back.preshapes.size(), h.preshapes.size());
}

TEST(Hand, BadDescriptionNamesLineAndLink)
{
    const fs::path file = gw::test::scratchRoot() / "bad.gwhand.xml";
    std::ofstream(file)
        << "<?xml version=\"1.0\"?>\n<handDescription xmlns=\"http://graspwright.org/xml/1\" version=\"1\" urdf=\""
        << (kResources / "hands/trident/trident.urdf").string() << "\">\n"
        << "  <finger name=\"index\" tip=\"index_tip\"/>\n</handDescription>\n";
    try {
        loadHand(file);
        FAIL();
    } catch (const LoadError &e) {
        EXPECT_EQ(std::string(e.what()), file.string() + ":3:41: the URDF has no link 'index_tip'.");
    }
}

// Limits that say nothing of how far a finger bends: continuous, or wider than half a turn. The
// default "closed" turns such a joint a quarter turn in its positive sense; closed to the URDF's 4 rad
// it folded the finger 229 degrees through the palm. A joint with real limits still closes to them.
TEST(Hand, AJointWithPlaceholderLimitsClosesAQuarterTurn)
{
    const fs::path file = gw::test::scratchRoot() / "placeholder.urdf";
    auto link = [](const char *name, const char *xyz) {
        return std::string("  <link name=\"") + name + "\"><visual><origin xyz=\"" + xyz
            + "\"/><geometry><box size=\"0.02 0.02 0.04\"/></geometry></visual></link>\n";
    };
    auto joint = [](const char *name, const char *type, const char *parent, const char *child, const char *xyz,
                     const char *limits) {
        return std::string("  <joint name=\"") + name + "\" type=\"" + type + "\"><parent link=\"" + parent
            + "\"/><child link=\"" + child + "\"/><origin xyz=\"" + xyz + "\"/><axis xyz=\"0 1 0\"/>" + limits
            + "</joint>\n";
    };
    std::ofstream(file) << "<robot name=\"placeholders\">\n"
                        << link("palm", "0 0 0") << link("a1", "0 0 0.02") << link("a2", "0 0 0.02")
                        << link("b1", "0 0 0.02") << link("b2", "0 0 0.02")
                        << joint("a_base", "continuous", "palm", "a1", "0.03 0 0.02", "")
                        << joint("a_tip", "revolute", "a1", "a2", "0 0 0.04",
                               "<limit lower=\"-4\" upper=\"4\" effort=\"1\" velocity=\"1\"/>")
                        << joint("b_base", "revolute", "palm", "b1", "-0.03 0 0.02",
                               "<limit lower=\"-3.2\" upper=\"0.1\" effort=\"1\" velocity=\"1\"/>")
                        << joint("b_tip", "revolute", "b1", "b2", "0 0 0.04",
                               "<limit lower=\"0\" upper=\"1.2\" effort=\"1\" velocity=\"1\"/>")
                        << "</robot>\n";
    const Hand h = loadHand(file);
    ASSERT_EQ(h.fingers.size(), 2u);
    const KinematicModel &m = *h.model;
    EXPECT_TRUE(placeholderLimits(m.joints()[m.jointIndex("a_base")]));
    EXPECT_TRUE(placeholderLimits(m.joints()[m.jointIndex("a_tip")]));
    EXPECT_TRUE(placeholderLimits(m.joints()[m.jointIndex("b_base")]));
    EXPECT_FALSE(placeholderLimits(m.joints()[m.jointIndex("b_tip")]));
    const Eigen::VectorXd open = h.preshape("open"), closed = h.preshape("closed");
    auto at = [&](const Eigen::VectorXd &q, const char *name) { return q[m.joints()[m.jointIndex(name)].qIndex]; };
    EXPECT_DOUBLE_EQ(at(open, "a_base"), 0.0);
    EXPECT_DOUBLE_EQ(at(closed, "a_base"), M_PI / 2); // continuous: a quarter turn
    EXPECT_DOUBLE_EQ(at(closed, "a_tip"), M_PI / 2);  // -4 to 4 rad: a quarter turn, not 4 rad
    EXPECT_DOUBLE_EQ(at(closed, "b_base"), 0.1);      // a quarter turn, within its upper limit
    EXPECT_DOUBLE_EQ(at(closed, "b_tip"), 1.2);       // real limits: the upper one
    fs::remove(file);
}

TEST(Hand, HumanoidHasFiveFingersAndTwelveJoints)
{
    const Hand h = loadHand(kResources / "hands/dexter/dexter.urdf");
    EXPECT_EQ(h.model->nq(), 12);
    EXPECT_EQ(h.fingers.size(), 5u);
    int thumbs = 0;
    for (const Finger &f : h.fingers)
        thumbs += f.thumb;
    EXPECT_EQ(thumbs, 1);
}

struct RealHand {
    const char *urdf;
    const char *palm;
    std::vector<std::string> tips;
    std::string thumb;               ///< the tip link of the finger found to be the thumb; empty for none
    std::vector<std::string> spread; ///< the joints that spread a finger (spreadJoints), sorted
};

class RealHands : public ::testing::TestWithParam<RealHand> { };

TEST_P(RealHands, PalmAndFingersAreFound)
{
    const fs::path file = kShared / GetParam().urdf;
    if (!fs::exists(file))
        GTEST_SKIP() << "shared data not found: " << file;
    const Hand h = loadHand(file);
    EXPECT_EQ(h.model->links()[h.palmLink].name, GetParam().palm);
    std::vector<std::string> tips = tipNames(h), expected = GetParam().tips;
    std::sort(tips.begin(), tips.end());
    std::sort(expected.begin(), expected.end());
    EXPECT_EQ(tips, expected);
    std::string thumb;
    for (const Finger &f : h.fingers)
        if (f.thumb)
            thumb += h.model->links()[f.tipLink].name;
    EXPECT_EQ(thumb, GetParam().thumb);
    // Spread joints stay where "open" has them in "closed"; the fingers' bending joints close.
    std::vector<std::string> spread;
    const std::vector<bool> spreads = spreadJoints(h);
    const Preshape &open = h.preshapes[0], &closed = h.preshapes[1];
    for (std::size_t j = 0; j < spreads.size(); ++j)
        if (spreads[j]) {
            const std::string &name = h.model->joints()[j].name;
            spread.push_back(name);
            EXPECT_EQ(closed.joints.at(name), open.joints.at(name)) << name;
        }
    std::sort(spread.begin(), spread.end());
    EXPECT_EQ(spread, GetParam().spread);
}

std::string realHandName(const ::testing::TestParamInfo<RealHand> &info)
{
    static const char *const names[]
        = { "SchunkSdh", "Allegro", "Robotiq2f85", "PandaGripper", "Robonaut2Forearm", "Robotiq3f" };
    return names[info.index];
}

INSTANTIATE_TEST_SUITE_P(SharedData, RealHands,
    ::testing::Values(RealHand{ "schunk_sdh/schunk_description/urdf/sdh/sdh_expanded.urdf", "sdh_palm_link",
                          { "sdh_finger_13_link", "sdh_finger_23_link", "sdh_thumb_3_link" }, "sdh_thumb_3_link",
                          { "sdh_knuckle_joint" } },
        RealHand{ "allegro_hand/allegro_hand_description/allegro_hand_description_right.urdf", "base_link",
            { "link_3.0_tip", "link_7.0_tip", "link_11.0_tip", "link_15.0_tip" },
            "link_15.0_tip", // numbered fingers: the thumb is the tip standing apart
            { "joint_0.0", "joint_12.0", "joint_13.0", "joint_4.0", "joint_8.0" } },
        RealHand{ "robotiq_2f_85/robotiq_2f_85_gripper_visualization/urdf/robotiq_arg2f_85_model_expanded.urdf",
            "robotiq_arg2f_base_link", { "left_inner_finger_pad", "right_inner_finger_pad" }, "", {} },
        RealHand{ "panda_gripper_dexurdf/panda_gripper_glb.urdf", "panda_hand",
            { "panda_leftfinger", "panda_rightfinger" }, "", {} },
        // The palm below two wrist joints; the thumb, of four joints, is the tip standing apart.
        RealHand{ "r2_hand/r2_description/robots/r2_left_forearm.urdf", "r2/left_wrist_yaw",
            { "r2/left_index_medial", "r2/left_middle_medial", "r2/left_little_proximal", "r2/left_ring_proximal",
                "r2/left_thumb_tip" },
            "r2/left_thumb_tip",
            { "r2/left_arm/hand/index/yaw", "r2/left_arm/hand/middle/yaw", "r2/left_arm/hand/thumb/roll" } },
        // No finger named a thumb: the middle finger, across from the two that scissor, is.
        RealHand{ "robotiq_3f/robotiq_3f_gripper_visualization/cfg/robotiq-3f-gripper_articulated_expanded.urdf",
            "palm", { "finger_1_link_3", "finger_2_link_3", "finger_middle_link_3" }, "finger_middle_link_3",
            { "palm_finger_1_joint", "palm_finger_2_joint" } }),
    realHandName);

TEST(Mount, TridentOnTheSevenDofArmMovesAsOneTree)
{
    const Hand hand = loadHand(kResources / "hands/trident/trident.gwhand.xml");
    const UrdfImport arm = importUrdf(kResources / "arms/sevenarm/sevenarm.urdf");
    const Eigen::Isometry3d offset = Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.01));
    const Hand mounted = mountOnArm(*arm.model, "flange", hand, offset);
    const KinematicModel &m = *mounted.model;
    EXPECT_EQ(m.nq(), 14);
    EXPECT_EQ(m.links()[mounted.palmLink].name, "palm");
    EXPECT_EQ(m.links()[m.rootLink()].name, "base");
    KinematicState s(m);
    Eigen::VectorXd q = Eigen::VectorXd::Zero(14);
    q[m.joints()[m.jointIndex("elbow")].qIndex] = 0.5;
    forwardKinematics(m, s, q);
    EXPECT_TRUE(s.linkPoses[mounted.palmLink].isApprox(s.linkPoses[m.linkIndex("flange")] * offset, 1e-12));
    // the arm's joints move the fingertip: their Jacobian columns are not zero
    const auto jac = linkJacobian(m, s, mounted.finger("thumb")->tipLink);
    EXPECT_GT(jac.col(m.joints()[m.jointIndex("shoulder_pitch")].qIndex).norm(), 0.1);
    EXPECT_EQ(mounted.finger("thumb")->chain.front(), m.jointIndex("thumb_base_joint"));
    try {
        mountOnArm(*arm.model, "wrist", hand);
        FAIL();
    } catch (const std::invalid_argument &e) {
        EXPECT_STREQ(e.what(), "the arm 'sevenarm' has no link 'wrist' to mount the hand on");
    }
}

TEST(Mount, WorldFileMountsTheHand)
{
    const fs::path file = gw::test::scratchRoot() / "mount.gwworld.xml";
    std::ofstream(file) << "<?xml version=\"1.0\"?>\n<world xmlns=\"http://graspwright.org/xml/1\" version=\"1\">\n"
                        << "  <hand href=\"" << (kResources / "hands/trident/trident.gwhand.xml").string() << "\">\n"
                        << "    <mount arm=\"" << (kResources / "arms/sevenarm/sevenarm.urdf").string()
                        << "\" flange=\"flange\" xyz=\"0 0 0.01\"/>\n"
                        << "    <joint name=\"elbow\" value=\"0.7\"/>\n  </hand>\n</world>\n";
    const World w = instantiateWorld(readWorld(file), file.string());
    ASSERT_TRUE(w.hand && w.hand->hand);
    EXPECT_EQ(w.hand->model->nq(), 14);
    EXPECT_EQ(w.hand->state.q[w.hand->model->joints()[w.hand->model->jointIndex("elbow")].qIndex], 0.7);
    // saved again, the mount survives
    const fs::path again = file.string() + ".again.gwworld.xml";
    saveWorld(describeWorld(w), again);
    const WorldDescription back = readWorld(again);
    ASSERT_TRUE(back.hand && back.hand->mount);
    EXPECT_EQ(back.hand->mount->flange, "flange");
    EXPECT_TRUE(back.hand->mount->offset.isApprox(Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.01))));
}

} // namespace
