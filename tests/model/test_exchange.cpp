// The exchange formats (docs/file-formats.md): each written, read back and compared field by field
// with what the format holds; the files' layouts as the other tools read them; and bad files
// refused with the file, line and column.
#include "error_text.h"
#include "model/bodies/hand.h"
#include "model/core/errors.h"
#include "model/exchange/exchange.h"
#include "model/kinematics/kinematic_state.h"
#include "model/kinematics/kinematics.h"
#include "scratch.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

using namespace gw::model;
using namespace std::string_literals;
namespace ex = gw::model::exchange;
namespace fs = std::filesystem;
using gw::test::errorOf;

namespace {

const fs::path kTrident = fs::path(GW_RESOURCES) / "hands/trident/trident.gwhand.xml";
const fs::path kGripper = fs::path(GW_RESOURCES) / "hands/parallel_gripper/parallel_gripper.urdf";

void write(const fs::path &file, const std::string &text)
{
    std::ofstream(file, std::ios::binary) << text;
}

std::string read(const fs::path &file)
{
    std::ifstream in(file, std::ios::binary);
    return { std::istreambuf_iterator<char>(in), {} };
}

/// A grasp as Refine leaves it: approach, preshape, close, the touch and the squeeze; quality,
/// contacts with forces, a validation.
Grasp refinedGrasp(const Hand &hand, double turn)
{
    Grasp g;
    g.name = "refined " + std::to_string(int(turn * 10));
    g.hand = hand.name;
    g.wrist = Eigen::Translation3d(0.01, -0.2, 0.03) * Eigen::AngleAxisd(turn, Eigen::Vector3d(1, 2, 3).normalized());
    JointValues open, touch, squeeze;
    for (const std::string &j : ex::postureJoints(hand)) {
        open[j] = 0.05;
        touch[j] = 0.61 + 0.01 * double(touch.size());
        squeeze[j] = touch[j] + 0.037;
    }
    Eigen::Isometry3d back = g.wrist;
    back.translation() -= g.wrist.linear() * Eigen::Vector3d(0, 0, 0.08);
    g.path = { { "approach", 0.0, open, back }, { "preshape", 1.0, open, g.wrist }, { "close", 2.0, squeeze, g.wrist },
        { "grasp", 2.0, touch, g.wrist }, { "squeeze", 2.3, squeeze, g.wrist } };
    g.joints = touch;
    g.contacts = { { "thumb", "thumb_distal", { 0, 0, 0.01 }, { 0, 0, -1 }, 3.25, true, std::nullopt },
        { "finger_1", "finger_1_distal", { 0, 0, -0.01 }, { 0, 0, 1 }, 7.5, true, std::nullopt } };
    g.quality = GraspQualityRecord{ true, 0.0731, 0.01, std::nullopt, 6, 0.5, 8 };
    g.validation = ValidationRecord{};
    g.validation->passed = true;
    g.provenance.method = "refined";
    return g;
}

void expectNear(const Eigen::Isometry3d &a, const Eigen::Isometry3d &b, double tolerance)
{
    EXPECT_LT((a.matrix() - b.matrix()).cwiseAbs().maxCoeff(), tolerance) << a.matrix() << "\nvs\n" << b.matrix();
}

const GraspWaypoint &phase(const Grasp &g, const std::string &name)
{
    for (const GraspWaypoint &w : g.path)
        if (w.phase == name)
            return w;
    throw std::logic_error("no waypoint " + name);
}

} // namespace

TEST(MoveItYaml, RoundTripsEveryFieldMoveItHolds)
{
    const Hand hand = loadHand(kTrident);
    const ex::ExchangeHand eh{ &hand, std::nullopt, {} };
    const ex::ObjectGrasps pen{ "pen", {}, 1.0, 0.02, { refinedGrasp(hand, 0.4), refinedGrasp(hand, -1.1) } };
    const fs::path file = gw::test::scratchFolder("moveit") / "grasps.yaml";
    ex::exportGrasps(ex::Format::MoveIt, { pen }, eh, file);
    const std::vector<ex::ObjectGrasps> back = ex::importGrasps(ex::Format::MoveIt, file, eh);
    ASSERT_EQ(back.size(), 1u);
    EXPECT_EQ(back[0].object, "pen");
    ASSERT_EQ(back[0].grasps.size(), 2u);
    for (std::size_t i = 0; i < 2; ++i) {
        const Grasp &a = pen.grasps[i], &b = back[0].grasps[i];
        EXPECT_EQ(b.name, a.name);                                           // id: "pen/<name>"
        expectNear(b.wrist, a.wrist, 1e-12);                                 // grasp_pose
        EXPECT_EQ(phase(b, "preshape").joints, phase(a, "preshape").joints); // pre_grasp_posture, exactly
        EXPECT_EQ(phase(b, "preshape").time, 1.0);
        EXPECT_EQ(phase(b, "grasp").joints, phase(a, "grasp").joints);     // grasp_posture: the touch
        EXPECT_EQ(phase(b, "squeeze").joints, phase(a, "squeeze").joints); // and the squeeze
        EXPECT_EQ(phase(b, "squeeze").time, 2.3);
        EXPECT_EQ(b.joints, phase(a, "squeeze").joints);
        expectNear(phase(b, "approach").wrist, phase(a, "approach").wrist, 1e-8); // pre_grasp_approach (float32)
        ASSERT_TRUE(b.quality.has_value());
        EXPECT_EQ(b.quality->epsilonL1, 0.0731); // grasp_quality
        EXPECT_EQ(b.parameters.at("max_contact_force"), "7.5");
        EXPECT_EQ(b.provenance.method, "imported");
        EXPECT_TRUE(b.contacts.empty()); // MoveIt holds no contacts: they stay in the database
        EXPECT_FALSE(b.validation.has_value());
    }
    // Written again from what was read, every number is the same to 1e-12.
    const fs::path again = file.parent_path() / "again.yaml";
    ex::exportGrasps(ex::Format::MoveIt, back, eh, again);
    std::istringstream one(read(file)), two(read(again));
    std::string l1, l2;
    int lines = 0;
    while (std::getline(one, l1) && std::getline(two, l2)) {
        ++lines;
        const std::size_t c1 = l1.rfind(": "), c2 = l2.rfind(": ");
        if (c1 != std::string::npos && l1.find_first_of("-0123456789", c1) == c1 + 2
            && l1.substr(0, c1) == l2.substr(0, c2))
            EXPECT_NEAR(std::stod(l1.substr(c1 + 2)), std::stod(l2.substr(c2 + 2)), 1e-12) << l1;
        else
            EXPECT_EQ(l1, l2);
    }
    EXPECT_GT(lines, 200);
    EXPECT_FALSE(std::getline(two, l2)) << "the second file is longer";
}

TEST(MoveItYaml, IsLaidOutAsRos2TopicEchoPrintsIt)
{
    const Hand hand = loadHand(kTrident);
    const std::string text = ex::writeMoveIt(
        { { "pen", {}, 1.0, std::nullopt, { refinedGrasp(hand, 0.4) } } }, ex::ExchangeHand{ &hand, std::nullopt, {} });
    // Fields in moveit_msgs/Grasp's order, ROS 2 headers, sequences not indented under their key,
    // floats with a point, the message ended by "---".
    std::vector<std::string> keys;
    std::istringstream lines(text);
    for (std::string l; std::getline(lines, l);)
        if (!l.empty() && l[0] != ' ' && l[0] != '-')
            keys.push_back(l.substr(0, l.find(':')));
    const std::vector<std::string> order{ "id", "pre_grasp_posture", "grasp_posture", "grasp_pose", "grasp_quality",
        "pre_grasp_approach", "post_grasp_retreat", "post_place_retreat", "max_contact_force",
        "allowed_touch_objects" };
    EXPECT_EQ(keys, order);
    EXPECT_EQ(text.rfind("id: pen/refined 4\npre_grasp_posture:\n  header:\n    stamp:\n      sec: 0\n"
                         "      nanosec: 0\n    frame_id: ''\n  joint_names:\n  - knuckle\n",
                  0),
        0u);
    EXPECT_NE(text.find("    time_from_start:\n      sec: 2\n      nanosec: 300000000\n"), std::string::npos);
    EXPECT_NE(text.find("grasp_quality: 0.0731\n"), std::string::npos);
    EXPECT_NE(text.find("max_contact_force: 7.5\nallowed_touch_objects:\n- pen\n---\n"), std::string::npos);
    EXPECT_NE(text.find("  desired_distance: 0.08\n  min_distance: 0.08\n"), std::string::npos);
}

TEST(MoveItYaml, TheSrdfGivesTheParentLinkAndNamedPreshapes)
{
    Hand hand = loadHand(kTrident);
    const fs::path dir = gw::test::scratchFolder("srdf");
    write(dir / "trident.srdf", R"(<?xml version="1.0"?>
<robot name="trident">
  <group name="hand"><link name="palm"/></group>
  <group_state name="wide" group="hand">
    <joint name="knuckle" value="0.25"/>
    <joint name="thumb_proximal_joint" value=" -0.1  0 "/>
  </group_state>
  <group_state name="arm_home" group="arm"><joint name="shoulder" value="1"/></group_state>
  <end_effector name="trident_ee" group="hand" parent_link="thumb_base"/>
</robot>
)");
    const ex::Srdf srdf = ex::loadSrdf(dir / "trident.srdf");
    ASSERT_EQ(srdf.endEffectors.size(), 1u);
    EXPECT_EQ(srdf.endEffectors[0].parentLink, "thumb_base");
    EXPECT_EQ(ex::addSrdfPreshapes(hand, srdf), 1); // "arm_home" names no joint of the hand
    ASSERT_NO_THROW(hand.preshape("wide"));
    EXPECT_DOUBLE_EQ(hand.preshape("wide")[hand.model->joints()[hand.model->jointIndex("knuckle")].qIndex], 0.25);

    const ex::ExchangeHand eh{ &hand, srdf.endEffectors[0], srdf.groupStates };
    Grasp g = refinedGrasp(hand, 0.4);
    JointValues wide = { { "knuckle", 0.25 }, { "thumb_proximal_joint", -0.1 } };
    for (GraspWaypoint &w : g.path)
        if (w.phase == "preshape" || w.phase == "approach")
            w.joints = wide;
    const std::string text = ex::writeMoveIt({ { "pen", {}, 1.0, std::nullopt, { g } } }, eh);
    // grasp_pose is the parent link's pose in the object's frame; the approach is in its frame.
    KinematicState s(*hand.model);
    Eigen::VectorXd q = hand.model->neutralConfiguration();
    forwardKinematics(*hand.model, s, q);
    const Eigen::Isometry3d parent = g.wrist * s.linkPoses[std::size_t(hand.model->linkIndex("thumb_base"))];
    ASSERT_GT(s.linkPoses[std::size_t(hand.model->linkIndex("thumb_base"))].translation().norm(), 0.01);
    const std::size_t at = text.find("    position:\n      x: ", text.find("grasp_pose:"));
    ASSERT_NE(at, std::string::npos);
    EXPECT_NEAR(std::stod(text.substr(at + 23)), parent.translation().x(), 1e-15);
    write(dir / "g.yaml", text);
    const std::vector<ex::ObjectGrasps> back = ex::importGrasps(ex::Format::MoveIt, dir / "g.yaml", eh);
    ASSERT_EQ(back.size(), 1u);
    expectNear(back[0].grasps[0].wrist, g.wrist, 1e-12);
    EXPECT_EQ(back[0].grasps[0].preshape, "wide"); // the pre-grasp posture is the SRDF's group state
    EXPECT_NE(text.find("frame_id: thumb_base\n"), std::string::npos); // the approach's direction

    // An SRDF whose parent link the hand lacks, and one that is no XML.
    const ex::ExchangeHand wrong{ &hand, ex::EndEffector{ "ee", "hand", "panda_link8", "" }, {} };
    EXPECT_EQ(errorOf([&] {
        ex::writeMoveIt({ { "pen", {}, 1.0, std::nullopt, { g } } }, wrong);
    }),
        "the SRDF's end effector 'ee' has parent link 'panda_link8', which is no link of hand 'trident'");
    write(dir / "bad.srdf", "<robot>\n  <end_effector name='e' group='hand'/>\n</robot>\n");
    EXPECT_EQ(errorOf([&] { ex::loadSrdf(dir / "bad.srdf"); }),
        (dir / "bad.srdf").string() + ":2:40: <end_effector> needs a parent_link attribute.");
    write(dir / "broken.srdf", "<robot>\n  <group_state name='x'>\n</robot>\n");
    EXPECT_EQ(errorOf([&] { ex::loadSrdf(dir / "broken.srdf"); }).rfind((dir / "broken.srdf").string() + ":3:", 0), 0u);
}

TEST(MoveItYaml, BadFilesNameTheLineAndColumn)
{
    const Hand hand = loadHand(kTrident);
    const ex::ExchangeHand eh{ &hand, std::nullopt, {} };
    const fs::path dir = gw::test::scratchFolder("moveit-bad");
    const std::string good = ex::writeMoveIt({ { "pen", {}, 1.0, std::nullopt, { refinedGrasp(hand, 0.4) } } }, eh);
    const auto importing = [&](const std::string &text) {
        write(dir / "g.yaml", text);
        return errorOf([&] { ex::importGrasps(ex::Format::MoveIt, dir / "g.yaml", eh); });
    };
    const std::string f = (dir / "g.yaml").string();
    std::string noPose = good;
    noPose.replace(noPose.find("grasp_pose:"), 11, "grasp_place:");
    EXPECT_EQ(importing(noPose), f + ":1:1: the field 'grasp_pose' is missing.");
    std::string joint = good;
    joint.replace(joint.find("  - knuckle"), 11, "  - elbow");
    EXPECT_EQ(importing(joint), f + ":9:5: joint 'elbow' is no joint of hand 'trident' that moves.");
    std::string nan = good;
    nan.replace(nan.find("grasp_quality: 0.0731"), 21, "grasp_quality: .nan");
    EXPECT_EQ(importing(nan).substr(0, f.size() + 1), f + ":");
    EXPECT_NE(importing(nan).find("'grasp_quality' is not a finite number."), std::string::npos);
    EXPECT_EQ(importing("id: [unclosed\n"), f + ":2:1: end of sequence flow not found.");
    EXPECT_EQ(importing(""), f + ":1:1: no moveit_msgs/Grasp in the file.");
}

TEST(SimoxXml, RoundTripsThePoseInMillimetresTheJointsAndThePreshape)
{
    const Hand hand = loadHand(kTrident);
    const ex::ExchangeHand eh{ &hand, std::nullopt, {} };
    Grasp g = refinedGrasp(hand, 0.9);
    g.preshape = "spherical";
    const fs::path file = gw::test::scratchFolder("simox") / "pen.xml";
    ex::exportGrasps(ex::Format::Simox, { { "pen", "objects/pen.obj", 1.0, std::nullopt, { g } } }, eh, file);
    const std::string text = read(file);
    // The object in the TCP's frame (Simox's poseTcp), in millimetres, as Simox writes it.
    const Eigen::Matrix4d m = g.wrist.inverse().matrix();
    std::ostringstream c4;
    c4.precision(17);
    c4 << "c4='" << m(0, 3) * 1000.0 << "'";
    EXPECT_NE(text.find(c4.str()), std::string::npos) << text;
    EXPECT_NE(text.find("<GraspSet name='Graspwright' RobotType='trident' EndEffector='trident'>"), std::string::npos);
    EXPECT_NE(text.find("Preshape='spherical'>"), std::string::npos);
    EXPECT_NE(text.find("<Node name='finger_1_distal_joint' unit='radian' value='"), std::string::npos);
    const ex::ObjectGrasps back = ex::importGrasps(ex::Format::Simox, file, eh).at(0);
    EXPECT_EQ(back.object, "pen");
    EXPECT_EQ(back.objectFile, "objects/pen.obj");
    ASSERT_EQ(back.grasps.size(), 1u);
    expectNear(back.grasps[0].wrist, g.wrist, 1e-12);
    EXPECT_EQ(back.grasps[0].joints, phase(g, "squeeze").joints); // the hand as it holds the object
    EXPECT_EQ(back.grasps[0].preshape, "spherical");
    EXPECT_EQ(back.grasps[0].quality->epsilonL1, 0.0731);

    write(file,
        "<ManipulationObject name='x'><GraspSet name='s' RobotType='r' EndEffector='e'>\n"
        "  <Grasp name='g'><Transform><Matrix4x4><row1 c1='1' c2='0' c3='0' c4='abc'/></Matrix4x4>"
        "</Transform></Grasp></GraspSet></ManipulationObject>\n");
    EXPECT_EQ(errorOf([&] { ex::importGrasps(ex::Format::Simox, file, eh); }),
        file.string() + ":2:78: c4='abc' is not a finite number.");
}

TEST(DexGraspBench, ThePickledDictReadsBackAndRunsNoCode)
{
    const Hand hand = loadHand(kTrident);
    const ex::ExchangeHand eh{ &hand, std::nullopt, {} };
    const fs::path dir = gw::test::scratchFolder("dexgraspbench");
    const ex::ObjectGrasps pen{ "pen", "objects/pen", 1.0, std::nullopt,
        { refinedGrasp(hand, 0.4), refinedGrasp(hand, 2.0) } };
    ex::exportGrasps(ex::Format::DexGraspBench, { pen }, eh, dir / "pen.npy");
    EXPECT_EQ(read(dir / "pen.npy").substr(0, 8), std::string("\x93NUMPY\x01\x00", 8));
    const ex::ObjectGrasps back = ex::importGrasps(ex::Format::DexGraspBench, dir / "pen.npy", eh).at(0);
    EXPECT_EQ(back.object, "pen");
    EXPECT_EQ(back.objectFile, "objects/pen");
    ASSERT_EQ(back.grasps.size(), 2u);
    for (std::size_t i = 0; i < 2; ++i) {
        const Grasp &a = pen.grasps[i], &b = back.grasps[i];
        EXPECT_EQ(b.name, a.name);
        expectNear(b.wrist, a.wrist, 1e-12);
        EXPECT_EQ(phase(b, "preshape").joints, phase(a, "preshape").joints); // pregrasp_qpos
        EXPECT_EQ(phase(b, "grasp").joints, phase(a, "grasp").joints);       // grasp_qpos
        EXPECT_EQ(phase(b, "squeeze").joints, phase(a, "squeeze").joints);   // squeeze_qpos
    }
    // A folder: one file per grasp, as DexGraspBench's evaluation finds them.
    ex::exportGrasps(ex::Format::DexGraspBench, { pen }, eh, dir / "graspdata");
    EXPECT_TRUE(fs::is_regular_file(dir / "graspdata/pen/0.npy"));
    EXPECT_TRUE(fs::is_regular_file(dir / "graspdata/pen/1.npy"));
    EXPECT_EQ(ex::importGrasps(ex::Format::DexGraspBench, dir / "graspdata/pen/1.npy", eh).at(0).grasps.at(0).name,
        pen.grasps[1].name);
}

TEST(DexGraspBench, AHostilePickleIsRefusedBeforeAnythingRuns)
{
    const Hand hand = loadHand(kTrident);
    const ex::ExchangeHand eh{ &hand, std::nullopt, {} };
    const fs::path file = gw::test::scratchFolder("pickle") / "evil.npy";
    write(file,
        "\x80\x03"
        "cos\nsystem\nX\x05\x00\x00\x00touch\x85R."s);
    EXPECT_EQ(errorOf([&] { ex::importGrasps(ex::Format::DexGraspBench, file, eh); }),
        file.string() + ": byte 25: the pickle calls os.system, which no NumPy file of grasps needs");
    write(file,
        "\x80\x03}(X\x03\x00\x00\x00"
        "abc"s);
    EXPECT_EQ(errorOf([&] { ex::importGrasps(ex::Format::DexGraspBench, file, eh); }),
        file.string() + ": byte 12: the pickle ends before its STOP");
    write(file, "\x80\x03}."s);
    EXPECT_EQ(errorOf([&] { ex::importGrasps(ex::Format::DexGraspBench, file, eh); }),
        file.string() + ": 'pregrasp_qpos' is missing, or no array of one or two dimensions");
}

TEST(Acronym, TwoJawGraspsRoundTripWithTheirSuccess)
{
    const Hand gripper = loadHand(kGripper);
    ASSERT_EQ(gripper.fingers.size(), 2u);
    const ex::ExchangeHand eh{ &gripper, std::nullopt, {} };
    Grasp held = refinedGrasp(gripper, 0.3), dropped = refinedGrasp(gripper, 1.7);
    dropped.validation->passed = false;
    const fs::path file = gw::test::scratchFolder("acronym") / "mug.h5";
    ex::exportGrasps(ex::Format::Acronym, { { "mug", "meshes/mug.obj", 1.0, 0.25, { held, dropped } } }, eh, file);
    EXPECT_EQ(read(file).substr(0, 8), std::string("\x89HDF\r\n\x1a\n", 8));
    const ex::ObjectGrasps back = ex::importGrasps(ex::Format::Acronym, file, eh).at(0);
    EXPECT_EQ(back.objectFile, "meshes/mug.obj");
    EXPECT_EQ(back.object, "mug");
    EXPECT_EQ(back.mass, 0.25);
    ASSERT_EQ(back.grasps.size(), 2u);
    EXPECT_EQ(back.grasps[0].wrist.matrix(), held.wrist.matrix()); // bit for bit
    EXPECT_EQ(back.grasps[1].wrist.matrix(), dropped.wrist.matrix());
    EXPECT_EQ(back.grasps[0].joints, phase(held, "squeeze").joints);
    EXPECT_EQ(back.grasps[0].provenance.note, "ACRONYM grasps from mug.h5 (held there)");
    EXPECT_EQ(back.grasps[1].provenance.note, "ACRONYM grasps from mug.h5 (failed there)");

    const Hand trident = loadHand(kTrident);
    EXPECT_EQ(errorOf([&] {
        ex::exportGrasps(ex::Format::Acronym, { { "mug", {}, 1.0, std::nullopt, { refinedGrasp(trident, 0.3) } } },
            ex::ExchangeHand{ &trident, std::nullopt, {} }, file);
    }),
        "ACRONYM's format is for grippers of two jaws; hand 'trident' has 3 fingers");
    EXPECT_EQ(ex::importGrasps(ex::Format::Acronym, file, eh).at(0).grasps.size(), 2u); // the file as it was
    write(file, "not hdf5");
    EXPECT_EQ(
        errorOf([&] { ex::importGrasps(ex::Format::Acronym, file, eh); }), file.string() + ": is not an HDF5 file");
}

TEST(Formats, ByNameAndByFile)
{
    EXPECT_EQ(ex::formatByName("simox"), ex::Format::Simox);
    EXPECT_EQ(errorOf([] { ex::formatByName("graspit"); }),
        "unknown format 'graspit' (the formats: moveit, simox, dexgraspbench, acronym)");
    EXPECT_EQ(ex::formatOfFile("a/b.YAML"), ex::Format::MoveIt);
    EXPECT_EQ(ex::formatOfFile("b.hdf5"), ex::Format::Acronym);
    EXPECT_EQ(ex::formatOfFile("b.npy"), ex::Format::DexGraspBench);
    EXPECT_FALSE(ex::formatOfFile("b.json"));
}

TEST(MoveItYaml, InputsTheFuzzerFoundAreRefused)
{
    // tests/fuzz/regressions/fuzz_exchange: a 19-byte input (its first byte picks the format) on
    // which yaml-cpp 0.7 looped for ever: YAML allows no NUL, and it is refused before yaml-cpp.
    std::ifstream in(fs::path(GW_TESTS_SOURCE) / "fuzz/regressions/fuzz_exchange/yaml-nul-loops.bin", std::ios::binary);
    const std::string bytes{ std::istreambuf_iterator<char>(in), {} };
    ASSERT_EQ(bytes.size(), 20u);
    const fs::path file = gw::test::scratchFolder("fuzzed") / "in.yaml";
    write(file, bytes.substr(1));
    const Hand hand = loadHand(kTrident);
    EXPECT_EQ(errorOf([&] {
        ex::importGrasps(ex::Format::MoveIt, file, ex::ExchangeHand{ &hand, std::nullopt, {} });
    }),
        file.string() + ":1:3: a control character (0x00), which YAML does not allow.");
    // A 69-byte one whose byte 0x90 is no UTF-8: yaml-cpp looped on it too.
    std::ifstream in2(
        fs::path(GW_TESTS_SOURCE) / "fuzz/regressions/fuzz_exchange/yaml-not-utf8-loops.bin", std::ios::binary);
    const std::string bytes2{ std::istreambuf_iterator<char>(in2), {} };
    write(file, bytes2.substr(1));
    EXPECT_EQ(errorOf([&] {
        ex::importGrasps(ex::Format::MoveIt, file, ex::ExchangeHand{ &hand, std::nullopt, {} });
    }),
        file.string() + ":1:50: bytes that are no UTF-8, which YAML needs.");
}
