// The grasp language: round trip of every element and attribute, one test per kind of schema
// violation with the exact message and line, and the semantic checks the schema cannot make.
#include "model/core/errors.h"
#include "model/grasp/grasp_xml.h"
#include "model/kinematics/pose.h"

#include "scratch.h"

#include <gtest/gtest.h>

#include <filesystem>

using namespace gw::model;

namespace {

/// A grasp that sets every field, with poses whose rpy does and does not read back exactly.
Grasp fullGrasp()
{
    Grasp g;
    g.name = "pen pinch \"A\" & <B>";
    g.type = "whole-hand";
    g.hand = "trident";
    g.wrist = poseFromXyzRpy({ 0.01, -0.02, 0.215 }, { 3.141592653589793, 0.1, -0.7 });
    g.preshape = "pen-pinch";
    g.joints = { { "knuckle", 0.5 }, { "thumb_distal_joint", 1.1089 }, { "a_first", -1e-9 } };
    GraspWaypoint approach{ "approach", 0.0, { { "knuckle", 0.0 } }, poseFromXyzRpy({ 0, 0, 0.3 }, { 0.3, 0.2, 0.1 }) };
    GraspWaypoint preshape{ "preshape", 0.5, { { "knuckle", 0.25 } }, Eigen::Isometry3d::Identity() };
    GraspWaypoint close{ "close", 1.25, { { "knuckle", 0.5 }, { "thumb_distal_joint", 1.1089 } }, g.wrist };
    g.path = { approach, preshape, close };
    GraspContact c1;
    c1.finger = "thumb";
    c1.link = "thumb_tip";
    c1.point = { 0.005, 0, 0.01 };
    c1.normal = { -1, 0, 0 };
    c1.force = 3.5;
    c1.active = false;
    c1.appliedForce = Eigen::Vector3d(0.1, 0.2, 3.4);
    GraspContact c2;
    c2.finger = "palm";
    g.contacts = { c1, c2 };
    g.algorithm = "fingertip-cylindrical";
    g.parameters = { { "offset", "0.003" }, { "mode", "thumb active" } };
    GraspQualityRecord q;
    q.forceClosure = true;
    q.epsilonL1 = 0.27592515;
    q.volumeL1 = 0.0012;
    q.epsilonLinf = 0.31;
    q.graspMatrixRank = 6;
    q.friction = 0.4;
    q.coneEdges = 12;
    g.quality = q;
    ValidationRecord v;
    v.passed = false;
    v.reason = "slipped at 2.1 s";
    v.translationTolerance = 0.005;
    v.shakeAcceleration = 3.0;
    v.duration = 4.0;
    v.maxTranslation = 0.02;
    v.maxRotation = 0.05;
    v.drift = { { 0.0, 0.0, 0.0 }, { 2.1, 0.011, 0.02 } };
    v.gravity = "six-directions";
    v.directions = { { "-z", true, 0.001, 0.01, "" }, { "+z", false, 0.02, 0.05, "slipped at 2.1 s" } };
    StudyRecord paper; // a grid with a trial at every default, and one at none
    paper.name = "paper";
    paper.time = "2026-12-18T13:00:00Z";
    paper.passed = 1;
    paper.low = 0.0945;
    paper.high = 0.9055;
    paper.trials.push_back({ { 0.0, 0.0, 0.0 }, 0.0, Eigen::Vector3d::UnitZ(), 1.0, 1.0, true, 0.0009, 0.01, "" });
    paper.trials.push_back(
        { { 0.05, -0.025, 0.0 }, -0.1308996938995747, { 0, 1, 0 }, 0.7, 2.0, false, 0.05, 0.4, "slipped at 0.3 s" });
    StudyRecord mc;
    mc.name = "monte-carlo";
    mc.kind = "monte-carlo";
    mc.handFollows = true;
    mc.palmOffset = -0.003;
    mc.low = 0.0;
    mc.high = 0.7935;
    mc.trials.push_back({ { 0.001, 0.002, -0.003 }, 0.02, { 0.6, 0.8, 0.0 }, 1.2, 0.5, false, 0.1, 1.0, "dropped" });
    v.studies = { paper, mc };
    g.validation = v;
    g.provenance = { "supervisor one", "2026-12-13T14:05:00Z", "refined", "second try" };
    return g;
}

TEST(GraspXml, EveryElementAndAttributeRoundTrips)
{
    const Grasp g = fullGrasp();
    const std::string text = writeGraspFile(g);
    const Grasp back = readGrasp(parseXml(text, "full.gwgrasp.xml"), "full.gwgrasp.xml");
    EXPECT_TRUE(back == g) << text;
    EXPECT_EQ(writeGraspFile(back), text); // the file is a fixed point: saving again changes nothing
}

TEST(GraspXml, DefaultsRoundTrip)
{
    const Grasp g;
    const std::string text = writeGraspFile(g);
    EXPECT_TRUE(readGrasp(parseXml(text, "d.xml"), "d.xml") == g) << text;
}

TEST(GraspXml, RandomPosesRoundTripBitForBit)
{
    std::srand(3);
    for (int i = 0; i < 200; ++i) {
        Grasp g;
        g.wrist = poseFromXyzRpy(Eigen::Vector3d::Random(), 3 * Eigen::Vector3d::Random());
        const Grasp back = readGrasp(parseXml(writeGraspFile(g), "r.xml"), "r.xml");
        ASSERT_EQ(back.wrist.matrix(), g.wrist.matrix()) << writeGraspFile(g);
    }
}

TEST(GraspXml, SaveAndLoadAFile)
{
    const auto dir = gw::test::scratchRoot() / "grasp";
    std::filesystem::create_directories(dir);
    const Grasp g = fullGrasp();
    saveGrasp(g, dir / "g.gwgrasp.xml");
    EXPECT_TRUE(loadGrasp(dir / "g.gwgrasp.xml") == g);
    std::filesystem::remove_all(dir);
}

// A grasp file names the hand and the object it is for, relative to its own folder: a folder moved
// whole still opens, and a file that names neither reads as before.
TEST(GraspXml, AGraspFileNamesItsHandAndObjectRelativeToItsFolder)
{
    const auto dir = gw::test::scratchRoot() / "grasp_refs";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir / "grasps");
    GraspFile file{ fullGrasp(), dir / "hands" / "trident.urdf", dir / "objects" / "pen" / "pen.gwobject.xml" };
    saveGraspFile(file, dir / "grasps" / "g.gwgrasp.xml");
    const std::string text = writeGraspFile(file, dir / "grasps");
    EXPECT_NE(text.find("version=\"3\""), std::string::npos) << text;
    EXPECT_NE(text.find("\">\n  <hand href=\"../hands/trident.urdf\"/>\n"
                        "  <object href=\"../objects/pen/pen.gwobject.xml\"/>\n  <wrist "),
        std::string::npos)
        << text;
    std::filesystem::rename(dir, dir.string() + "_moved");
    const auto moved = std::filesystem::path(dir.string() + "_moved");
    const GraspFile back = loadGraspFile(moved / "grasps" / "g.gwgrasp.xml");
    EXPECT_TRUE(back.grasp == file.grasp);
    EXPECT_EQ(back.hand, moved / "hands" / "trident.urdf");
    EXPECT_EQ(back.object, moved / "objects" / "pen" / "pen.gwobject.xml");

    saveGrasp(file.grasp, moved / "bare.gwgrasp.xml");
    const GraspFile bare = loadGraspFile(moved / "bare.gwgrasp.xml");
    EXPECT_TRUE(bare.hand.empty());
    EXPECT_TRUE(bare.object.empty());
    std::filesystem::remove_all(moved);
}

const std::string kHead = "<?xml version=\"1.0\"?>\n<grasp xmlns=\"http://graspwright.org/xml/1\" version=\"1\"";

void expectError(const std::string &xml, const std::string &message)
{
    try {
        const XmlElement e = parseXml(xml, "bad.gwgrasp.xml");
        readGrasp(e, "bad.gwgrasp.xml");
        FAIL() << "expected LoadError " << message;
    } catch (const LoadError &e) {
        EXPECT_EQ(std::string(e.what()), "bad.gwgrasp.xml:" + message);
    }
}

TEST(GraspXml, UnknownElement)
{
    expectError(kHead + ">\n  <wrist/>\n  <finger/>\n</grasp>\n", "4:12: no declaration found for element 'finger'.");
}

TEST(GraspXml, ElementOutOfOrder)
{
    expectError(kHead + ">\n  <provenance method=\"supervised\"/>\n  <wrist/>\n</grasp>\n",
        "5:9: element 'wrist' is not allowed for content model "
        "'(hand?,object?,wrist?,joint*,path?,contact*,algorithm?,quality?,validation?,provenance?)'.");
}

TEST(GraspXml, MissingRequiredAttribute)
{
    expectError(kHead + ">\n  <contact finger=\"thumb\" xyz=\"0 0 0\"/>\n</grasp>\n",
        "3:40: missing required attribute 'normal'.");
}

TEST(GraspXml, UnknownAttribute)
{
    expectError(
        kHead + " colour=\"red\">\n</grasp>\n", "2:70: attribute 'colour' is not declared for element 'grasp'.");
}

TEST(GraspXml, BadEnumeration)
{
    expectError(kHead + " type=\"pinch\">\n</grasp>\n", "2:70: value 'pinch' not in enumeration.");
}

TEST(GraspXml, WrongVectorLength)
{
    expectError(kHead + ">\n  <wrist xyz=\"0 1\"/>\n</grasp>\n",
        "3:21: value '0 1' has length '2' which is not equal to length facet value '3'.");
}

TEST(GraspXml, NotANumber)
{
    expectError(kHead + ">\n  <joint name=\"a\" value=\"NaN\"/>\n</grasp>\n", "3:32: 'NaN' is not a finite number.");
}

TEST(GraspXml, NumberTooLarge)
{
    expectError(
        kHead + ">\n  <joint name=\"a\" value=\"1e400\"/>\n</grasp>\n", "3:34: '1e400' is not a finite number.");
}

TEST(GraspXml, NegativeForce)
{
    expectError(kHead + ">\n  <contact finger=\"f\" xyz=\"0 0 0\" normal=\"1 0 0\" force=\"-2\"/>\n</grasp>\n",
        "3:62: value '-2' must be greater than or equal to minInclusive facet value '0'.");
}

TEST(GraspXml, MissingVersion)
{
    expectError("<?xml version=\"1.0\"?>\n<grasp xmlns=\"http://graspwright.org/xml/1\">\n</grasp>\n",
        "2:45: missing required attribute 'version'.");
}

TEST(GraspXml, JointTwice)
{
    expectError(kHead + ">\n  <joint name=\"a\" value=\"1\"/>\n  <joint name=\"a\" value=\"2\"/>\n</grasp>\n",
        "4:30: joint 'a' is given twice.");
}

TEST(GraspXml, RpyAndRotationTogether)
{
    expectError(kHead + ">\n  <wrist rpy=\"0 0 0\" rotation=\"1 0 0 0 1 0 0 0 1\"/>\n</grasp>\n",
        "3:52: <wrist> gives both rpy and rotation; give one.");
}

TEST(GraspXml, NotARotation)
{
    expectError(kHead + ">\n  <wrist rotation=\"2 0 0 0 1 0 0 0 1\"/>\n</grasp>\n",
        "3:40: <wrist> has a rotation that is not a rotation matrix.");
}

TEST(GraspXml, PathTimesMustNotDecrease)
{
    expectError(kHead
            + ">\n  <path>\n    <waypoint phase=\"a\" time=\"1\"/>\n    <waypoint phase=\"b\" time=\"0.5\"/>\n  "
              "</path>\n</grasp>\n",
        "5:37: waypoint 'b' comes before the one above it (time 0.5 s); times must not decrease.");
}

// A file of format version 1 (the paper's single lift, before directions of gravity) reads as it
// did: its validation is gravity down, with no directions; saved again it is version 3.
TEST(GraspXml, VersionOneFilesReadAsTheSingleLift)
{
    const std::string v1 = kHead
        + ">\n  <validation passed=\"true\" translationTolerance=\"0.01\" rotationTolerance=\"0.17\" "
          "shakeAcceleration=\"3\" duration=\"3\" maxTranslation=\"0.002\" maxRotation=\"0.01\">\n"
          "    <drift time=\"0.3\" translation=\"0\" rotation=\"0\"/>\n  </validation>\n</grasp>\n";
    const Grasp g = readGrasp(parseXml(v1, "v1.gwgrasp.xml"), "v1.gwgrasp.xml");
    ASSERT_TRUE(g.validation);
    EXPECT_EQ(g.validation->gravity, "down");
    EXPECT_TRUE(g.validation->directions.empty());
    EXPECT_TRUE(g.validation->passed);
    EXPECT_EQ(g.validation->drift.size(), 1u);
    const std::string again = writeGraspFile(g);
    EXPECT_NE(again.find("version=\"3\""), std::string::npos) << again;
    EXPECT_NE(again.find("gravity=\"down\""), std::string::npos) << again;
}

TEST(GraspXml, AVersionFromTheFutureIsRefused)
{
    expectError("<?xml version=\"1.0\"?>\n<grasp xmlns=\"http://graspwright.org/xml/1\" version=\"4\">\n</grasp>\n",
        "2:57: value '4' must be less than or equal to maxInclusive facet value '3'.");
}

TEST(GraspXml, AReferenceNeedsItsHref)
{
    expectError(
        "<?xml version=\"1.0\"?>\n<grasp xmlns=\"http://graspwright.org/xml/1\" version=\"3\">\n  <hand/>\n</grasp>\n",
        "3:10: missing required attribute 'href'.");
}

TEST(GraspXml, ADirectionOfGravityIsOneOfTheSixAxes)
{
    expectError(kHead
            + ">\n  <validation passed=\"true\" translationTolerance=\"0.01\" rotationTolerance=\"0.17\" "
              "shakeAcceleration=\"3\" duration=\"4\" maxTranslation=\"0\" maxRotation=\"0\" "
              "gravity=\"six-directions\">\n"
              "    <direction name=\"up\" passed=\"true\" maxTranslation=\"0\" maxRotation=\"0\"/>\n"
              "  </validation>\n</grasp>\n",
        "4:76: value 'up' not in enumeration.");
}

TEST(GraspXml, StudyCountMustMatchItsTrials)
{
    expectError(kHead
            + ">\n  <validation passed=\"true\" translationTolerance=\"0.01\" rotationTolerance=\"0.17\" "
              "shakeAcceleration=\"3\" duration=\"4\" maxTranslation=\"0\" maxRotation=\"0\">\n"
              "    <study name=\"paper\" passed=\"2\" low=\"0.2\" high=\"0.9\">\n"
              "      <trial passed=\"true\" maxTranslation=\"0\" maxRotation=\"0\"/>\n"
              "    </study>\n  </validation>\n</grasp>\n",
        "4:57: study 'paper' says 2 trials passed, its trials say 1");
}

TEST(GraspXml, StudyTrialMassMustBePositive)
{
    expectError(kHead
            + ">\n  <validation passed=\"true\" translationTolerance=\"0.01\" rotationTolerance=\"0.17\" "
              "shakeAcceleration=\"3\" duration=\"4\" maxTranslation=\"0\" maxRotation=\"0\">\n"
              "    <study name=\"paper\" passed=\"0\" low=\"0\" high=\"0.9\">\n"
              "      <trial mass=\"0\" passed=\"false\" maxTranslation=\"0\" maxRotation=\"0\"/>\n"
              "    </study>\n  </validation>\n</grasp>\n",
        "5:74: value '0' must be greater than minExclusive facet value '0'.");
}

} // namespace
