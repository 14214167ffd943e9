// The hand's template grasp (model/grasp/grasp_template.h): placed on an object with the fingertips
// around it, carried to another object, and an object wider than the hand opens out of reach.
#include "model/bodies/hand.h"
#include "model/bodies/parametric_shape.h"
#include "model/grasp/grasp_algorithm.h"
#include "model/grasp/grasp_template.h"
#include "model/grasp/grasp_transfer.h"
#include "model/io/urdf_import.h"
#include "model/kinematics/kinematics.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

using namespace gw::model;

namespace {

const Hand &trident()
{
    static const Hand hand = loadHand(std::filesystem::path(GW_RESOURCES) / "hands/trident/trident.gwhand.xml");
    return hand;
}

TEST(GraspTemplate, TemplateGraspPutsTheFingertipsAroundTheObject)
{
    ParametricShape s;
    s.kind = ParametricShape::Kind::Cylinder;
    s.size = { 0.01, 0.14 };
    const auto m = shapeModel(s);
    KinematicState st(*m);
    forwardKinematics(*m, st, m->neutralConfiguration());
    const ShapeMeasures measures = measureShape(*m, st);
    const Grasp g = GraspTemplate(trident()).place(measures);
    EXPECT_EQ(g.preshape, "open");
    EXPECT_EQ(g.algorithm, "fingertip-cylindrical");
    ASSERT_EQ(g.contacts.size(), 3u);
    // Cylindrical alignment: 1/4 P1 + 1/4 P2 + 1/2 P3 on the centroid.
    const Eigen::Vector3d centre = 0.25 * g.contacts[0].point + 0.25 * g.contacts[1].point + 0.5 * g.contacts[2].point;
    EXPECT_LT((centre - measures.centroid).norm(), 1e-9);
    // The same grasp applied to a cylinder twice as long keeps the centre on the centroid.
    s.size = { 0.01, 0.28 };
    const auto m2 = shapeModel(s);
    KinematicState st2(*m2);
    forwardKinematics(*m2, st2, m2->neutralConfiguration());
    const ShapeMeasures longer = measureShape(*m2, st2);
    const Grasp moved
        = carryGrasp(g, measures, longer, longer.principalAxes, graspAlgorithm(g.algorithm).scale(g, measures, longer));
    EXPECT_EQ(moved.provenance.method, "retrieved");
    const Eigen::Vector3d c2
        = 0.25 * moved.contacts[0].point + 0.25 * moved.contacts[1].point + 0.5 * moved.contacts[2].point;
    EXPECT_LT(c2.norm(), 1e-9);
}

// A hand cannot enclose an object whose narrowest extent is wider than its fingertips open: the
// template says so, with both widths.
// A URDF that cannot seed a grasp says what it lacks, whatever it is called.
TEST(GraspTemplate, AHandWithoutFingersSaysWhatItsUrdfLacks)
{
    const auto hand = [](const char *urdf) {
        return detectHand(
            importUrdfText(urdf, std::filesystem::temp_directory_path() / "lacking.urdf"), "lacking.urdf");
    };
    const Hand rigid = hand(R"(<robot name="block"><link name="base"/><link name="lid"/>
        <joint name="glued" type="fixed"><parent link="base"/><child link="lid"/></joint></robot>)");
    const Hand arm = hand(R"(<robot name="arm"><link name="base"/><link name="upper"/><link name="fore"/>
        <joint name="shoulder" type="revolute"><parent link="base"/><child link="upper"/><axis xyz="0 1 0"/>
          <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
        <joint name="elbow" type="revolute"><parent link="upper"/><child link="fore"/><axis xyz="0 1 0"/>
          <limit lower="-1" upper="1" effort="1" velocity="1"/></joint></robot>)");
    for (const Hand *h : { &rigid, &arm })
        ASSERT_TRUE(h->fingers.empty());
    EXPECT_EQ(whyNoFingers(rigid),
        "hand 'block' has no fingers to grasp with: every joint of its URDF is fixed, so nothing in it can close on "
        "an object");
    const std::string chain = "hand 'arm' has no fingers to grasp with: its 2 movable joints form one chain, from "
                              "'base' to 'fore', with no palm where two chains branch (an arm without a hand, or a "
                              "single finger, cannot hold an object)";
    EXPECT_EQ(whyNoFingers(arm), chain);
    try {
        GraspTemplate t(arm);
        ADD_FAILURE() << "a template for a hand without fingers";
    } catch (const std::invalid_argument &e) {
        EXPECT_EQ(std::string(e.what()), chain);
    }
    EXPECT_EQ(whyNoFingers(trident()), "");
}

TEST(GraspTemplate, TemplateReportsAnObjectWiderThanTheHandOpensAsOutOfReach)
{
    const GraspTemplate seed(trident());
    ASSERT_GT(seed.aperture(), 0.05);
    auto sphere = [](double radius) {
        ParametricShape s;
        s.kind = ParametricShape::Kind::Sphere;
        s.size = { radius };
        const auto m = shapeModel(s);
        KinematicState st(*m);
        forwardKinematics(*m, st, m->neutralConfiguration());
        return measureShape(*m, st);
    };
    EXPECT_EQ(seed.outOfReach(sphere(0.02)), "");
    const double wide = seed.aperture() / 2 + 0.01; // 2 cm wider than the hand opens
    char expected[240];
    std::snprintf(expected, sizeof expected,
        "out of reach for hand 'trident': the object's narrowest extent, %.1f mm, is wider than the hand opens "
        "(%.1f mm at most between two fingertips)",
        sphere(wide).extents.minCoeff() * 1000.0, seed.aperture() * 1000.0);
    EXPECT_EQ(seed.outOfReach(sphere(wide)), expected);
    EXPECT_EQ(GraspTemplate::typeFor(sphere(0.02)), "fingertip");
    EXPECT_EQ(GraspTemplate::typeFor(sphere(0.04)), "whole-hand");
}

} // namespace
