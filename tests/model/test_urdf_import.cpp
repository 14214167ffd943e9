// URDF import: the bundled hand, the real hands in ../shared/data, and URDFs that are broken on
// purpose.
#include "model/core/errors.h"
#include "model/io/urdf_import.h"
#include "model/kinematics/kinematics.h"

#include "scratch.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

using namespace gw::model;
namespace fs = std::filesystem;

namespace {

int mimicCount(const KinematicModel &m)
{
    int n = 0;
    for (const Joint &j : m.joints())
        n += j.mimic.has_value();
    return n;
}

TEST(UrdfImport, BundledTridentHand)
{
    const UrdfImport hand = importUrdf(std::string(GW_RESOURCES) + "/hands/trident/trident.urdf");
    const KinematicModel &m = *hand.model;
    EXPECT_EQ(m.name, "trident");
    EXPECT_EQ(m.links().size(), 13u);
    EXPECT_EQ(m.joints().size(), 12u);
    EXPECT_EQ(m.nq(), 7);
    EXPECT_EQ(mimicCount(m), 1);
    EXPECT_EQ(m.links()[m.rootLink()].name, "palm");
    EXPECT_EQ(m.leafLinks().size(), 3u);

    // With every joint at zero the thumb points straight up the palm's z axis: its tip is at the
    // knuckle height + base + proximal + distal + the fingertip sphere's radius.
    KinematicState s(m);
    forwardKinematics(m, s, Eigen::VectorXd::Zero(m.nq()));
    const Eigen::Vector3d thumbTip = s.linkPoses[m.linkIndex("thumb_tip")].translation();
    EXPECT_NEAR(thumbTip.x(), -0.03811, 1e-9);
    EXPECT_NEAR(thumbTip.y(), 0.0, 1e-9);
    EXPECT_NEAR(thumbTip.z(), 0.0745 + 0.0165 + 0.0865 + 0.06 + 0.0115, 1e-9);
}

TEST(UrdfImport, ALinkOnAFixedJointMovesWithTheBodyItIsFixedTo)
{
    const UrdfImport hand = importUrdf(std::string(GW_RESOURCES) + "/hands/trident/trident.urdf");
    const KinematicModel &m = *hand.model;
    // thumb_tip is fixed to thumb_distal (revolute); thumb_base is fixed to the palm, the root.
    EXPECT_EQ(m.bodyOf(m.linkIndex("thumb_tip")), m.linkIndex("thumb_distal"));
    EXPECT_EQ(m.bodyOf(m.linkIndex("thumb_distal")), m.linkIndex("thumb_distal"));
    EXPECT_EQ(m.bodyOf(m.linkIndex("thumb_base")), m.linkIndex("palm"));
    EXPECT_EQ(m.bodyOf(m.rootLink()), m.rootLink());
    EXPECT_THROW(static_cast<void>(m.bodyOf(static_cast<int>(m.links().size()))), std::out_of_range);
}

TEST(UrdfImport, MimicKnuckleMovesBothFingers)
{
    const UrdfImport hand = importUrdf(std::string(GW_RESOURCES) + "/hands/trident/trident.urdf");
    const KinematicModel &m = *hand.model;
    KinematicState s(m);
    Eigen::VectorXd q = Eigen::VectorXd::Zero(m.nq());
    q[m.joints()[m.jointIndex("knuckle")].qIndex] = 0.5;
    forwardKinematics(m, s, q);
    EXPECT_DOUBLE_EQ(s.jointValues[m.jointIndex("knuckle_mimic")], 0.5);
}

struct SharedHand {
    const char *urdf;
    std::size_t links, joints;
    int nq, mimics;
    std::size_t meshes;
};

class SharedHands : public ::testing::TestWithParam<SharedHand> { };

TEST_P(SharedHands, LoadWithEveryMeshResolved)
{
    const fs::path file = fs::path(GW_SHARED_DATA) / "hands" / GetParam().urdf;
    if (!fs::exists(file))
        GTEST_SKIP() << "shared data not found: " << file;
    const UrdfImport hand = importUrdf(file);
    const KinematicModel &m = *hand.model;
    EXPECT_EQ(m.links().size(), GetParam().links);
    EXPECT_EQ(m.joints().size(), GetParam().joints);
    EXPECT_EQ(m.nq(), GetParam().nq);
    EXPECT_EQ(mimicCount(m), GetParam().mimics);
    EXPECT_EQ(hand.meshes.size(), GetParam().meshes);
    for (const MeshReference &ref : hand.meshes)
        EXPECT_TRUE(fs::is_regular_file(ref.file)) << ref.uri << " -> " << ref.file;
    for (const Link &link : m.links()) {
        for (const Geometry &g : link.visuals) {
            if (g.kind == Geometry::Kind::Mesh) {
                EXPECT_GT(g.mesh->triangleCount(), 0u) << link.name;
            }
        }
    }
}

INSTANTIATE_TEST_SUITE_P(RealHands, SharedHands,
    ::testing::Values(SharedHand{ "schunk_sdh/schunk_description/urdf/sdh/sdh_expanded.urdf", 13, 12, 7, 1, 20 },
        SharedHand{ "allegro_hand/allegro_hand_description/allegro_hand_description_right.urdf", 21, 20, 16, 0, 21 },
        SharedHand{ "allegro_hand/allegro_hand_description/allegro_hand_description_left.urdf", 21, 20, 16, 0, 21 },
        SharedHand{ "robotiq_2f_85/robotiq_2f_85_gripper_visualization/urdf/"
                    "robotiq_arg2f_85_model_expanded.urdf",
            11, 10, 1, 5, 18 },
        SharedHand{ "panda_gripper_dexurdf/panda_gripper_glb.urdf", 4, 3, 1, 1, 3 }),
    [](const ::testing::TestParamInfo<SharedHand> &info) {
        std::string n = fs::path(info.param.urdf).stem().string();
        std::replace_if(
            n.begin(), n.end(), [](char c) { return !std::isalnum(static_cast<unsigned char>(c)); }, '_');
        return n;
    });

TEST(UrdfImport, MissingMeshNamesLinkUriAndPlacesSearched)
{
    const std::string urdf = R"(<robot name="r"><link name="base"><visual><geometry>
        <mesh filename="package://nowhere/meshes/base.stl"/></geometry></visual></link></robot>)";
    const fs::path file = gw::test::scratchRoot() / "missing_mesh" / "r.urdf";
    try {
        importUrdfText(urdf, file);
        FAIL() << "expected LoadError";
    } catch (const LoadError &e) {
        const std::string prefix
            = file.string() + ": link 'base': mesh 'package://nowhere/meshes/base.stl' not found; searched: ";
        EXPECT_EQ(std::string(e.what()).substr(0, prefix.size()), prefix) << e.what();
        EXPECT_NE(
            std::string(e.what()).find((file.parent_path() / "nowhere/meshes/base.stl").string()), std::string::npos)
            << e.what();
    }
}

TEST(UrdfImport, PackagePathIsSearchedFirst)
{
    const fs::path sdh = fs::path(GW_SHARED_DATA) / "hands" / "schunk_sdh";
    if (!fs::exists(sdh))
        GTEST_SKIP() << "shared data not found: " << sdh;
    const PackagePath packages({ sdh });
    const auto r = packages.resolve("package://schunk_description/meshes/sdh/palm.stl", "/nonexistent/x.urdf");
    ASSERT_TRUE(r.file);
    EXPECT_EQ(*r.file, sdh / "schunk_description/meshes/sdh/palm.stl");
    EXPECT_EQ(r.searched.size(), 1u);
}

TEST(UrdfImport, CommentBeforeXmlDeclarationIsAccepted)
{
    const std::string urdf = "<!-- generated -->\n<?xml version=\"1.0\"?>\n<robot name=\"r\"><link "
                             "name=\"a\"/></robot>";
    const UrdfImport r = importUrdfText(urdf, "inline.urdf");
    EXPECT_EQ(r.model->links().size(), 1u);
}

TEST(UrdfImport, MalformedUrdfNamesTheFile)
{
    try {
        importUrdfText("<robot name=\"r\"><link name=\"a\"></robot>", "broken.urdf");
        FAIL() << "expected LoadError";
    } catch (const LoadError &e) {
        EXPECT_EQ(e.file(), "broken.urdf");
        EXPECT_STREQ(e.what(), "broken.urdf:1:34: expected end of tag 'link'.");
    }
}

struct BadUrdf {
    const char *name;
    const char *text;
    const char *message;
};

class BadUrdfs : public ::testing::TestWithParam<BadUrdf> { };

TEST_P(BadUrdfs, ExactMessage)
{
    try {
        importUrdfText(GetParam().text, "bad.urdf");
        FAIL() << "expected LoadError";
    } catch (const LoadError &e) {
        EXPECT_STREQ(e.what(), GetParam().message);
    }
}

#define GW_TWO_LINKS "<robot name=\"r\"><link name=\"a\"/><link name=\"b\"/>"
INSTANTIATE_TEST_SUITE_P(Urdf, BadUrdfs,
    ::testing::Values(
        BadUrdf{ "UnknownJointType",
            GW_TWO_LINKS "<joint name=\"j\" type=\"spiral\"><parent link=\"a\"/><child link=\"b\"/></joint></robot>",
            "bad.urdf: not a valid URDF: Joint [j] has no known type [spiral]" },
        BadUrdf{ "Loop",
            GW_TWO_LINKS "<joint name=\"j1\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint>"
                         "<joint name=\"j2\" type=\"fixed\"><parent link=\"b\"/><child link=\"a\"/></joint></robot>",
            "bad.urdf: not a valid URDF: Failed to find root link: No root link found. The robot xml is not a valid "
            "tree." },
        BadUrdf{ "NanInAnOrigin",
            GW_TWO_LINKS "<joint name=\"j\" type=\"fixed\"><origin xyz=\"0 nan 0\"/><parent link=\"a\"/>"
                         "<child link=\"b\"/></joint></robot>",
            "bad.urdf:1:101: <origin xyz=\"0 nan 0\">: 'nan' is not finite." },
        // What urdfdom lets through (read as 0, 1 or passed on): refused with the element's place.
        BadUrdf{ "NanMass",
            "<robot name=\"r\">\n<link name=\"a\"><inertial><mass value=\"nan\"/></inertial></link></robot>",
            "bad.urdf:2:45: <mass value=\"nan\">: 'nan' is not finite." },
        BadUrdf{ "WordForABoxSize",
            "<robot name=\"r\"><link name=\"a\"><collision><geometry><box size=\"0.1 abc 0.1\"/></geometry>"
            "</collision></link></robot>",
            "bad.urdf:1:78: <box size=\"0.1 abc 0.1\">: 'abc' is not a number." },
        BadUrdf{ "DecimalCommaRadius",
            "<robot name=\"r\"><link name=\"a\"><visual><geometry><sphere radius=\"1,5\"/></geometry></visual>"
            "</link></robot>",
            "bad.urdf:1:72: <sphere radius=\"1,5\">: '1,5' is not a number." },
        BadUrdf{ "EmptyLength",
            "<robot name=\"r\"><link name=\"a\"><visual><geometry><cylinder radius=\"1\" length=\"\"/></geometry>"
            "</visual></link></robot>",
            "bad.urdf:1:82: <cylinder length=\"\">: a number was expected." },
        BadUrdf{ "HugeInertia",
            "<robot name=\"r\"><link name=\"a\"><inertial><mass value=\"1\"/><inertia ixx=\"1e400\" ixy=\"0\" "
            "ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial></link></robot>",
            "bad.urdf:1:121: <inertia ixx=\"1e400\">: '1e400' is out of range." },
        BadUrdf{ "InfiniteOrigin",
            GW_TWO_LINKS "<joint name=\"j\" type=\"fixed\"><origin xyz=\"0 0 0\" rpy=\"inf 0 0\"/><parent link=\"a\"/>"
                         "<child link=\"b\"/></joint></robot>",
            "bad.urdf:1:113: <origin rpy=\"inf 0 0\">: 'inf' is not finite." },
        BadUrdf{ "ZeroRadius",
            "<robot name=\"r\"><link name=\"a\"><collision><geometry><sphere radius=\"0\"/></geometry>"
            "</collision></link></robot>",
            "bad.urdf:1:73: <sphere radius=\"0\">: a size must be above 0." },
        BadUrdf{ "InvertedLimits",
            GW_TWO_LINKS "<joint name=\"j\" type=\"revolute\"><axis xyz=\"0 0 1\"/><limit lower=\"1\" upper=\"0\" "
                         "effort=\"1\" velocity=\"1\"/><parent link=\"a\"/><child link=\"b\"/></joint></robot>",
            "bad.urdf: joint 'j': the limits are not a finite range" }),
    [](const ::testing::TestParamInfo<BadUrdf> &info) { return std::string(info.param.name); });

TEST(UrdfImport, UnreadableFileSaysWhy)
{
    try {
        importUrdf("/nonexistent/hand.urdf");
        FAIL() << "expected LoadError";
    } catch (const LoadError &e) {
        EXPECT_STREQ(e.what(), "/nonexistent/hand.urdf: cannot open the file: No such file or directory");
    }
}

} // namespace
