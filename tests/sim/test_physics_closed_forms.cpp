// The simulation checked against closed forms before any grasp is judged by it: the friction limit
// of a two-pad squeeze, a box sliding to rest, a ball falling at g and resting, a pad pressing with
// a commanded force as its touch sensor reads it, a light finger pressing with its force and resting. Hands and objects
// are small URDFs written here, so each number has one physical meaning; then real meshes in the
// same world (a scanned ball at rest, a ball dropped into the YCB mug).
#include "sim/physics/grasp_closing.h"
#include "sim/physics/grasp_simulation.h"
#include "sim/refinement/refinement.h"
#include "sim/validation/validation.h"

#include "refinement/grasp_search.h" // sim/src: the search's ranking

#include "model/bodies/hand.h"
#include "model/bodies/object.h"
#include "model/io/urdf_import.h"

#include "scratch.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace gw;

namespace {

constexpr double kG = 9.81;

/// Two box pads on prismatic joints along x, facing each other 60 mm apart at the hand's origin; a
/// palm far below them.
const char *kPadsUrdf = R"(<robot name="pads">
  <link name="base"/>
  <link name="palm">
    <inertial><mass value="0.2"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0 0 -0.2"/><geometry><box size="0.02 0.02 0.02"/></geometry></collision>
  </link>
  <joint name="mount" type="fixed"><parent link="base"/><child link="palm"/></joint>
  <link name="left">
    <inertial><mass value="0.05"/><inertia ixx="1e-5" iyy="1e-5" izz="1e-5" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><box size="0.01 0.05 0.05"/></geometry></collision>
  </link>
  <joint name="left_joint" type="prismatic"><parent link="palm"/><child link="left"/>
    <origin xyz="-0.035 0 0"/><axis xyz="1 0 0"/><limit lower="-0.02" upper="0.03" effort="100" velocity="1"/></joint>
  <link name="right">
    <inertial><mass value="0.05"/><inertia ixx="1e-5" iyy="1e-5" izz="1e-5" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><box size="0.01 0.05 0.05"/></geometry></collision>
  </link>
  <joint name="right_joint" type="prismatic"><parent link="palm"/><child link="right"/>
    <origin xyz="0.035 0 0"/><axis xyz="-1 0 0"/><limit lower="-0.02" upper="0.03" effort="100" velocity="1"/></joint>
</robot>)";

/// A finger of three phalanges in the x-z plane (revolute about y, +q bends it down) and a stub of a
/// second one pointing up (so that the palm is a palm, not an arm's link), links without
/// an <inertial> as many published hands have (the Allegro's): the simulation gives each a small
/// mass on its joint axis, the lightest chain it can meet.
const char *kLightFingerUrdf = R"(<robot name="light">
  <link name="palm"><collision><origin xyz="-0.02 0 0"/><geometry><box size="0.02 0.02 0.02"/></geometry></collision></link>
  <link name="proximal"><collision><origin xyz="0.02 0 0"/><geometry><box size="0.04 0.01 0.01"/></geometry></collision></link>
  <joint name="j1" type="revolute"><parent link="palm"/><child link="proximal"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1.5" effort="1" velocity="1"/></joint>
  <link name="middle"><collision><origin xyz="0.015 0 0"/><geometry><box size="0.03 0.01 0.01"/></geometry></collision></link>
  <joint name="j2" type="revolute"><parent link="proximal"/><child link="middle"/><origin xyz="0.04 0 0"/>
    <axis xyz="0 1 0"/><limit lower="-1" upper="1.5" effort="1" velocity="1"/></joint>
  <link name="distal"><collision><origin xyz="0.0125 0 0"/><geometry><box size="0.025 0.01 0.01"/></geometry></collision></link>
  <joint name="j3" type="revolute"><parent link="middle"/><child link="distal"/><origin xyz="0.03 0 0"/>
    <axis xyz="0 1 0"/><limit lower="-1" upper="1.5" effort="1" velocity="1"/></joint>
  <link name="tip"><collision><geometry><sphere radius="0.008"/></geometry></collision></link>
  <joint name="tip_joint" type="fixed"><parent link="distal"/><child link="tip"/><origin xyz="0.025 0 0"/></joint>
  <link name="other"><collision><origin xyz="0 0 0.02"/><geometry><box size="0.01 0.01 0.04"/></geometry></collision></link>
  <joint name="j4" type="revolute"><parent link="palm"/><child link="other"/><origin xyz="-0.03 0 0"/>
    <axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>)";

std::string objectUrdf(const std::string &geometry, double mass)
{
    const double i = mass * 1e-4;
    return "<robot name=\"thing\"><link name=\"thing\"><inertial><mass value=\"" + std::to_string(mass)
        + "\"/><inertia ixx=\"" + std::to_string(i) + "\" iyy=\"" + std::to_string(i) + "\" izz=\"" + std::to_string(i)
        + "\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial><collision><geometry>" + geometry
        + "</geometry></collision></link></robot>";
}

struct ClosedForms : ::testing::Test {
    void SetUp() override
    {
        folder = gw::test::scratchFolder(
            std::string("closed_forms_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
        std::filesystem::create_directories(folder);
        const auto file = write("pads.urdf", kPadsUrdf);
        hand = model::loadHand(file);
        ASSERT_EQ(hand.fingers.size(), 2u);
        table = model::importUrdfText(
            "<robot name=\"table\"><link name=\"top\"><collision><origin xyz=\"0 0 -0.05\"/><geometry>"
            "<box size=\"2 2 0.1\"/></geometry></collision></link></robot>",
            folder / "table.urdf")
                    .model;
    }
    void TearDown() override { std::filesystem::remove_all(folder); }

    std::filesystem::path write(const std::string &name, const std::string &text)
    {
        const auto file = folder / name;
        std::ofstream(file) << text;
        return file;
    }

    model::GraspObject object(const std::string &geometry, double mass, double friction)
    {
        model::GraspObject o = model::loadObject(write("object.urdf", objectUrdf(geometry, mass)));
        o.surface.friction = friction;
        return o;
    }

    int coordinate(const char *joint) const { return hand.model->joints()[hand.model->jointIndex(joint)].qIndex; }

    /// Squeezes a 40 mm cube of mass `mass` between the pads with `force` newtons each, holding
    /// the cube until the squeeze has built up, then lets gravity act on it for 0.5 s: how far it
    /// slid down (metres).
    double squeezeAndDrop(double mass, double friction, double force)
    {
        const model::GraspObject cube = object("<box size=\"0.04 0.04 0.04\"/>", mass, friction);
        Eigen::VectorXd q = Eigen::VectorXd::Zero(hand.model->nq());
        q[coordinate("left_joint")] = q[coordinate("right_joint")] = 0.0149; // 0.1 mm gap each
        sim::GraspSimulation s(hand, Eigen::Isometry3d::Identity(), q, cube, Eigen::Isometry3d::Identity());
        s.setGravity(Eigen::Vector3d(0, 0, -kG));
        s.setTorque(coordinate("left_joint"), force);
        s.setTorque(coordinate("right_joint"), force);
        s.holdObject(true);
        s.step(200);
        s.holdObject(false);
        const double z0 = s.objectPose().translation().z();
        s.step(500);
        return z0 - s.objectPose().translation().z();
    }

    std::filesystem::path folder;
    model::Hand hand;
    std::shared_ptr<const model::KinematicModel> table;
};

// Two pads pressing N each hold a mass m against gravity while 2 mu N >= m g: the squeeze at which
// the cube stops slipping is found by bisection and must lie within 10 % of m g / (2 mu).
TEST_F(ClosedForms, TwoPadsHoldExactlyUpToTheFrictionLimit)
{
    const double mass = 0.2;
    for (double mu : { 0.3, 0.5, 1.0 }) {
        const double expected = mass * kG / (2.0 * mu);
        double slips = 0.5 * expected, holds = 2.0 * expected;
        ASSERT_GT(squeezeAndDrop(mass, mu, slips), 0.01) << "mu " << mu;
        ASSERT_LT(squeezeAndDrop(mass, mu, holds), 1e-3) << "mu " << mu;
        for (int i = 0; i < 7; ++i) {
            const double mid = 0.5 * (slips + holds);
            (squeezeAndDrop(mass, mu, mid) < 1e-3 ? holds : slips) = mid;
        }
        const double threshold = 0.5 * (slips + holds);
        EXPECT_NEAR(threshold / expected, 1.0, 0.10)
            << "mu " << mu << ": holds from " << threshold << " N, closed form " << expected << " N";
    }
}

// A box sliding on a table decelerates at mu g.
// The search ranks a candidate by whether the fingers' forces can hold the object's weight, not
// only by force closure: the two pads (10 N each, mu 0.5) hold a cube in every direction of
// gravity while m g <= 2 mu f_max (0.8 kg: 2), not at all above it (1.1 kg: 0); a palm under the
// heavier cube holds it with gravity along -z only (1).
TEST_F(ClosedForms, TheSearchRanksAGraspByTheWeightItsFingersCanHold)
{
    const int left = hand.model->linkIndex("left"), right = hand.model->linkIndex("right");
    auto fingerOf = [&](int link) {
        for (std::size_t f = 0; f < hand.fingers.size(); ++f)
            if (hand.fingers[f].tipLink == link)
                return static_cast<int>(f);
        return -1;
    };
    std::vector<sim::FoundContact> pinch{ { fingerOf(left), left, { -0.02, 0, 0 }, Eigen::Vector3d::UnitX(), 0.0 },
        { fingerOf(right), right, { 0.02, 0, 0 }, -Eigen::Vector3d::UnitX(), 0.0 } };
    ASSERT_GE(pinch[0].finger, 0);
    ASSERT_GE(pinch[1].finger, 0);
    const sim::RefinementOptions o; // six directions of gravity
    for (const auto &[mass, expected] : { std::pair{ 0.8, 2.0 }, std::pair{ 1.1, 0.0 } }) {
        const model::GraspObject cube = object("<box size=\"0.04 0.04 0.04\"/>", mass, 0.5);
        const sim::GraspGeometry g(hand, cube);
        EXPECT_EQ(sim::weightScore(g, pinch, Eigen::Isometry3d::Identity(), o, 0.5), expected) << mass << " kg";
    }
    const model::GraspObject heavy = object("<box size=\"0.04 0.04 0.04\"/>", 1.1, 0.5);
    const sim::GraspGeometry g(hand, heavy);
    std::vector<sim::FoundContact> onPalm = pinch;
    onPalm.push_back({ -1, hand.palmLink, { 0, 0, -0.02 }, Eigen::Vector3d::UnitZ(), 0.0 });
    EXPECT_EQ(sim::weightScore(g, onPalm, Eigen::Isometry3d::Identity(), o, 0.5), 1.0);
}

TEST_F(ClosedForms, ABoxSlidingOnATableDeceleratesAtMuG)
{
    for (double mu : { 0.3, 0.6 }) {
        model::GraspObject box = object("<box size=\"0.06 0.06 0.04\"/>", 0.5, mu);
        Eigen::Isometry3d away = Eigen::Isometry3d::Identity();
        away.translation() = Eigen::Vector3d(0, 0, 1.0); // the pads are far above
        Eigen::Isometry3d onTable = Eigen::Isometry3d::Identity();
        onTable.translation() = Eigen::Vector3d(0, 0, 0.02);
        sim::GraspSimulation s(hand, away, Eigen::VectorXd::Zero(hand.model->nq()), box, onTable);
        s.addStaticBody(*table, Eigen::Isometry3d::Identity());
        s.setGravity(Eigen::Vector3d(0, 0, -kG));
        s.step(100); // rests on the table
        const double v0 = 1.0;
        s.setObjectVelocity(Eigen::Vector3d(v0, 0, 0));
        const double x0 = s.objectPose().translation().x();
        const int steps = 100; // 0.1 s, well before it stops
        s.step(steps);
        const double t = steps * s.timeStep();
        const double v = s.objectVelocity().x();
        const double decelerationFromSpeed = (v0 - v) / t;
        const double decelerationFromDistance = 2.0 * (v0 * t - (s.objectPose().translation().x() - x0)) / (t * t);
        EXPECT_NEAR(decelerationFromSpeed / (mu * kG), 1.0, 0.05) << "mu " << mu;
        EXPECT_NEAR(decelerationFromDistance / (mu * kG), 1.0, 0.05) << "mu " << mu;
        s.step(1000);
        EXPECT_LT(s.objectVelocity().norm(), 1e-3) << "mu " << mu << ": it comes to rest";
    }
}

// A ball let go from rest falls at g, then rests on the table without creeping.
TEST_F(ClosedForms, ABallFallsAtGAndThenRests)
{
    const double radius = 0.02;
    model::GraspObject ball = object("<sphere radius=\"0.02\"/>", 0.05, 0.5);
    Eigen::Isometry3d away = Eigen::Isometry3d::Identity();
    away.translation() = Eigen::Vector3d(0, 0, 2.0);
    Eigen::Isometry3d start = Eigen::Isometry3d::Identity();
    start.translation() = Eigen::Vector3d(0, 0, 0.5);
    sim::GraspSimulation s(hand, away, Eigen::VectorXd::Zero(hand.model->nq()), ball, start);
    s.addStaticBody(*table, Eigen::Isometry3d::Identity());
    s.setGravity(Eigen::Vector3d(0, 0, -kG));
    s.step(250);
    const double t = 0.25;
    const double fallen = 0.5 - s.objectPose().translation().z();
    EXPECT_NEAR(fallen / (0.5 * kG * t * t), 1.0, 0.01);
    EXPECT_NEAR(-s.objectVelocity().z() / (kG * t), 1.0, 0.01);
    s.step(1750); // lands at 0.32 s and settles
    const Eigen::Vector3d rest = s.objectPose().translation();
    EXPECT_NEAR(rest.z(), radius, 5e-4);
    s.step(3000);
    EXPECT_LT((s.objectPose().translation() - rest).norm(), 1e-4) << "drift over 3 s";
}

// A pad pushing a box on the table against the other pad, held still: the pushing pad's touch
// sensor (its hull, read as stiffness times how far the contact sinks into the compliant pad) reads
// the force it was commanded.
TEST_F(ClosedForms, APadPressesWithItsCommandedForceAsItsSensorReadsIt)
{
    model::GraspObject box = object("<box size=\"0.04 0.04 0.04\"/>", 0.3, 0.5);
    Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
    base.translation() = Eigen::Vector3d(0, 0, 0.03);
    Eigen::Isometry3d onTable = Eigen::Isometry3d::Identity();
    onTable.translation() = Eigen::Vector3d(0, 0, 0.02);
    const double stiffness = 2000.0;
    sim::SimulationOptions so;
    so.padStiffness = stiffness;
    for (double force : { 2.0, 5.0, 10.0 }) {
        Eigen::VectorXd q = Eigen::VectorXd::Zero(hand.model->nq());
        q[coordinate("left_joint")] = q[coordinate("right_joint")] = 0.0149;
        sim::GraspSimulation s(hand, base, q, box, onTable, so);
        s.addStaticBody(*table, Eigen::Isometry3d::Identity());
        s.setGravity(Eigen::Vector3d(0, 0, -kG));
        int sensor = -1;
        for (const sim::TouchSensor &t : sim::defaultTouchSensors(hand, 0.0, stiffness))
            if (t.name.ends_with("/left"))
                sensor = s.addTouchSensor(t);
        ASSERT_GE(sensor, 0);
        s.holdPosition(q, Eigen::VectorXd::Constant(hand.model->nq(), 100.0)); // the right pad: a wall
        s.setTorque(coordinate("left_joint"), force);
        s.step(500);
        double mean = 0.0;
        for (int i = 0; i < 100; ++i) {
            s.step();
            mean += s.readTouchSensor(sensor).force / 100.0;
        }
        EXPECT_NEAR(mean / force, 1.0, 0.05) << force << " N commanded, the sensor reads " << mean;
    }
}

// A light finger (no inertials) pressing a held box with its tip under torque control, tau = J^T f:
// the box feels the commanded force within 5 % and the finger comes to rest. The joints' damping
// and springs were explicit torques once: on links this light they rang at half the step rate
// and the Allegro's fingers bounced off the object they were told to squeeze.
TEST_F(ClosedForms, ALightFingerPressesWithItsCommandedForceAndComesToRest)
{
    const model::Hand finger = model::loadHand(write("light.urdf", kLightFingerUrdf));
    model::GraspObject box = object("<box size=\"0.04 0.04 0.04\"/>", 0.1, 1.0);
    const double q1 = 0.3, q2 = 0.4, q3 = 0.4; // bent, away from the straight finger's singularity
    const Eigen::Vector3d j2(0.04 * std::cos(q1), 0, -0.04 * std::sin(q1));
    const Eigen::Vector3d j3 = j2 + 0.03 * Eigen::Vector3d(std::cos(q1 + q2), 0, -std::sin(q1 + q2));
    const Eigen::Vector3d tip = j3 + 0.025 * Eigen::Vector3d(std::cos(q1 + q2 + q3), 0, -std::sin(q1 + q2 + q3));
    Eigen::Isometry3d under = Eigen::Isometry3d::Identity();
    under.translation() = tip - Eigen::Vector3d(0, 0, 0.008 + 0.0001 + 0.02); // its top 0.1 mm below the tip
    const auto j = [&](const char *name) { return finger.model->joints()[finger.model->jointIndex(name)].qIndex; };
    Eigen::VectorXd q = Eigen::VectorXd::Zero(4);
    q[j("j1")] = q1;
    q[j("j2")] = q2;
    q[j("j3")] = q3;
    // from 5 N on: the joints' friction (5 mN m) is within the tolerance
    for (double force : { 5.0, 10.0 }) {
        for (double stiffness : { 0.0, 2.0 }) {
            sim::GraspSimulation s(finger, Eigen::Isometry3d::Identity(), q, box, under);
            s.setGravity(Eigen::Vector3d::Zero());
            s.holdObject(true);
            // tau = J^T f: each joint's lever arm to a downward push at the tip
            s.setTorque(j("j1"), tip.x() * force);
            s.setTorque(j("j2"), (tip - j2).x() * force);
            s.setTorque(j("j3"), (tip - j3).x() * force);
            s.step(300);
            // the impedance validation keeps around a squeeze: a spring anchored where it settled
            const Eigen::VectorXd settled = s.configuration();
            s.setTorqueSpring(j("j1"), stiffness, settled[j("j1")]);
            s.setTorqueSpring(j("j2"), stiffness, settled[j("j2")]);
            s.setTorqueSpring(j("j3"), stiffness, settled[j("j3")]);
            s.step(100);
            double mean = 0.0, moved = 0.0;
            Eigen::VectorXd last = s.configuration();
            for (int i = 0; i < 100; ++i) {
                s.step();
                double pressed = 0.0;
                for (const sim::SimulationContact &c : s.contacts())
                    pressed += c.normalForce;
                mean += pressed / 100.0;
                moved = std::max(moved, (s.configuration() - last).cwiseAbs().maxCoeff());
                last = s.configuration();
            }
            EXPECT_NEAR(mean / force, 1.0, 0.05)
                << force << " N commanded, k " << stiffness << ", the box feels " << mean;
            EXPECT_LT(moved, 1e-4) << "the joints still move " << moved << " rad a step";
        }
    }
}

/// One link of `mass`, a 40 x 10 x 10 mm box from its joint (about y at the palm) out along x, with
/// the inertia `iyy` (and ixx = izz) its file gives about its centre of mass, `centreOfMass` along x
/// from the joint; a second finger, held, makes the first link below the root a palm.
std::string swingingLinkUrdf(double inertia, double centreOfMass, double mass = 0.05)
{
    char i[32], c[32], m[32];
    std::snprintf(i, sizeof i, "%g", inertia);
    std::snprintf(c, sizeof c, "%g", centreOfMass);
    std::snprintf(m, sizeof m, "%g", mass);
    return R"(<robot name="swing">
  <link name="palm"><collision><origin xyz="-0.02 0 0"/><geometry><box size="0.02 0.02 0.02"/></geometry></collision></link>
  <link name="bar"><inertial><origin xyz=")"
        + std::string(c) + R"( 0 0"/><mass value=")" + m + R"("/><inertia ixx=")" + i + "\" iyy=\"" + i + "\" izz=\""
        + i + R"(" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0.02 0 0"/><geometry><box size="0.04 0.01 0.01"/></geometry></collision></link>
  <joint name="swing" type="revolute"><parent link="palm"/><child link="bar"/><axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="10" velocity="100"/></joint>
  <link name="other"><collision><origin xyz="0 0 0.02"/><geometry><box size="0.01 0.01 0.04"/></geometry></collision></link>
  <joint name="still" type="revolute"><parent link="palm"/><child link="other"/><origin xyz="-0.03 0 0"/>
    <axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>)";
}

// A link swings under a torque as its inertia says, theta = tau t^2 / (2 (I + m d^2)), with the
// inertial of its file when a body within its geometry can have it, and with a solid box of its
// geometry's bounds, at their centre, when the file's is a placeholder no such body can have:
// 1e-3 kg m^2 for 50 g within 40 mm (the finger would turn like a flywheel and push the object on
// after it should stop), the same with its centre of mass on the joint's axis (as placeholders
// put it), 1e-9 (the mass in a point), or a centre of mass 40 mm beyond the bar's end. A link
// lighter than the simulation's 5 g floor keeps its distribution: a gram's inertia grows fivefold.
TEST_F(ClosedForms, ALinkSwingsWithItsInertiaOrItsGeometrysWhenTheFilesIsImpossible)
{
    const double t = 0.01;
    const double box = 0.05 / 12.0 * (0.04 * 0.04 + 0.01 * 0.01); // 50 g about y through the centre
    const model::GraspObject far = [&] { return object("<sphere radius=\"0.01\"/>", 0.05, 1.0); }();
    Eigen::Isometry3d away = Eigen::Isometry3d::Identity();
    away.translation() = Eigen::Vector3d(1.0, 0, 0);
    struct Case {
        double inertia, centreOfMass, fileMass; // in the file
        double used, d, mass;                   // in the simulation
    };
    for (const Case &c : { Case{ 1e-5, 0.02, 0.05, 1e-5, 0.02, 0.05 }, Case{ 1e-5, 0.03, 0.05, 1e-5, 0.03, 0.05 },
             Case{ 1e-3, 0.02, 0.05, box, 0.02, 0.05 }, Case{ 1e-3, 0.0, 0.05, box, 0.02, 0.05 },
             Case{ 1e-9, 0.02, 0.05, box, 0.02, 0.05 }, Case{ 1e-5, 0.08, 0.05, box, 0.02, 0.05 },
             Case{ 2e-7, 0.02, 0.001, 1e-6, 0.02, 0.005 } }) {
        const double given = c.inertia, used = c.used, d = c.d, mass = c.mass;
        const double torque = 0.2 * mass / 0.05; // under Bullet's 100 rad/s for every link
        const model::Hand link
            = model::loadHand(write("swing.urdf", swingingLinkUrdf(c.inertia, c.centreOfMass, c.fileMass)));
        const int j = link.model->joints()[link.model->jointIndex("swing")].qIndex;
        ASSERT_EQ(link.model->links()[link.palmLink].name, "palm");
        sim::SimulationOptions free; // no drive damping: the swing is inertia's alone (its 5 mN m friction stays)
        free.torqueDamping = 0.0;
        sim::GraspSimulation s(link, Eigen::Isometry3d::Identity(), Eigen::VectorXd::Zero(2), far, away, free);
        s.setGravity(Eigen::Vector3d::Zero());
        s.holdObject(true);
        s.setTorque(j, torque);
        s.step(static_cast<int>(std::round(t / 1e-3)));
        // Semi-implicit Euler over n steps: alpha dt^2 n (n + 1) / 2, with the joint's 5 mN m friction.
        const int n = static_cast<int>(std::round(t / 1e-3));
        const double expected = (torque - 0.005) / (used + mass * d * d) * 1e-6 * n * (n + 1) / 2.0;
        EXPECT_NEAR(std::abs(s.configuration()[j]) / expected, 1.0, 0.02)
            << "inertia " << given << " at " << c.centreOfMass << " in the file: swung " << s.configuration()[j]
            << " rad, not " << expected;
    }
}

// A preshape that puts a pad 5 mm into the object: closing opens that pad back along its path,
// past where it started, to the object's face, and closes the other onto the far face, so that
// the simulation does not push the object away with the pad's whole holding force.
TEST_F(ClosedForms, AFingerThatStartsInsideTheObjectOpensBackToItsSurface)
{
    const model::GraspObject cube = object("<box size=\"0.04 0.04 0.04\"/>", 0.1, 0.5);
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation().x() = -0.015; // faces at x = -35 and +5 mm; the left pad's inner face is at -30
    const sim::GraspGeometry g(hand, cube);
    Eigen::VectorXd closed = Eigen::VectorXd::Zero(hand.model->nq());
    closed[coordinate("left_joint")] = closed[coordinate("right_joint")] = 0.03;
    const sim::ClosingResult r
        = sim::closeFingers(g, Eigen::Isometry3d::Identity(), Eigen::VectorXd::Zero(hand.model->nq()), closed, pose);
    EXPECT_TRUE(r.startedInContact);
    ASSERT_EQ(r.contacts.size(), 2u);
    for (const sim::FoundContact &c : r.contacts) {
        EXPECT_GE(c.distance, 0.0) << hand.model->links()[c.link].name;
        EXPECT_LE(c.distance, 5e-4) << hand.model->links()[c.link].name;
    }
    EXPECT_NEAR(r.q[coordinate("left_joint")], -0.005, 5e-4); // opened 5 mm past its start
    EXPECT_NEAR(r.q[coordinate("right_joint")], 0.025, 5e-4); // closed 25 mm onto the far face
}

// The palm, which cannot yield, overlaps a cube by 2 mm while the cube is held; let go without
// gravity, the cube leaves at contactErp * overlap / step, the speed the solver gives it to remove
// the overlap, and no faster: the default of 0.05 sends it off at 0.1 m/s, where Bullet's usual
// 0.4 threw light objects out of hands that overlapped them at 0.8 m/s as the lift began.
TEST_F(ClosedForms, AnObjectLetGoWhereThePalmOverlapsItLeavesAtTheErrorReductionSpeed)
{
    const model::GraspObject cube = object("<box size=\"0.04 0.04 0.04\"/>", 0.05, 0.5);
    const double overlap = 0.002;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation().z() = -0.19 + 0.02 - overlap; // the palm's top face is at z = -190 mm
    for (const double erp : { 0.05, 0.4 }) {
        sim::SimulationOptions o;
        o.contactErp = erp;
        sim::GraspSimulation s(
            hand, Eigen::Isometry3d::Identity(), Eigen::VectorXd::Zero(hand.model->nq()), cube, pose, o);
        s.setGravity(Eigen::Vector3d::Zero());
        s.holdObject(true);
        s.step(100);
        s.holdObject(false);
        s.step(50);
        const double expected = erp * overlap / o.step;
        EXPECT_NEAR(s.objectVelocity().z(), expected, 0.15 * expected) << "contactErp " << erp;
        EXPECT_LT(s.objectVelocity().head<2>().norm(), 0.01 * expected) << "contactErp " << erp;
    }
    sim::SimulationOptions bad;
    bad.contactErp = 0.0;
    try {
        sim::GraspSimulation s(
            hand, Eigen::Isometry3d::Identity(), Eigen::VectorXd::Zero(hand.model->nq()), cube, pose, bad);
        ADD_FAILURE() << "no error";
    } catch (const std::invalid_argument &e) {
        EXPECT_STREQ(e.what(), "grasp simulation: the contacts' error reduction must lie in (0, 1]");
    }
}

// Two round fingertips squeeze a cube, and the cube is set spinning about the line between them:
// each contact resists the twist with its torsion times its normal force and no more, so the spin
// slows at alpha = torsion * (N1 + N2) / I, and without torsion it goes on (the hand's pads once
// gave every contact a lever of half a metre, and nothing spun at all).
TEST_F(ClosedForms, AFingertipPinchResistsATwistWithItsTorsion)
{
    std::string urdf = kPadsUrdf;
    const std::string pad = "<collision><geometry><box size=\"0.01 0.05 0.05\"/></geometry></collision>";
    for (std::size_t at = urdf.find(pad); at != std::string::npos; at = urdf.find(pad))
        urdf.replace(at, pad.size(), "<collision><geometry><sphere radius=\"0.008\"/></geometry></collision>");
    const model::Hand tips = model::loadHand(write("tips.urdf", urdf));
    const double mass = 0.1, inertia = mass * 1e-4, spin = 1.0, t = 0.05; // objectUrdf's inertia
    const model::GraspObject cube = object("<box size=\"0.04 0.04 0.04\"/>", mass, 1.0);
    for (const double torsion : { 0.0, 1e-5 }) {
        Eigen::VectorXd q = Eigen::VectorXd::Zero(tips.model->nq());
        q[coordinate("left_joint")] = q[coordinate("right_joint")] = 0.035 - 0.008 - 0.02 - 0.0001;
        sim::SimulationOptions o;
        o.torsionalFriction = torsion;
        sim::GraspSimulation s(tips, Eigen::Isometry3d::Identity(), q, cube, Eigen::Isometry3d::Identity(), o);
        s.setGravity(Eigen::Vector3d::Zero());
        s.setTorque(coordinate("left_joint"), 10.0);
        s.setTorque(coordinate("right_joint"), 10.0);
        s.holdObject(true);
        s.step(200);
        s.holdObject(false);
        double squeeze = 0.0;
        for (const sim::SimulationContact &c : s.contacts())
            squeeze += c.normalForce;
        EXPECT_NEAR(squeeze, 20.0, 1.0);
        s.setObjectVelocity(Eigen::Vector3d::Zero(), Eigen::Vector3d(spin, 0, 0));
        s.step(static_cast<int>(std::round(t / 1e-3)));
        const double alpha = torsion * squeeze / inertia; // 20 rad/s^2 at 1e-5 m: stops at 50 ms
        const double expected = spin * t - 0.5 * alpha * t * t;
        EXPECT_NEAR(Eigen::AngleAxisd(s.objectPose().linear()).angle(), expected, 0.1 * expected)
            << "torsion " << torsion << " m";
    }
}

/// Two fingers of two phalanges bending about y, either side of the hand's origin, their round tips
/// 0.1 mm from the faces x = -+20 mm of a 40 mm cube there, each reached across and down from its
/// last joint: both joints of a finger move its tip in and up or down, so its torques can press a
/// force with any direction in the x-z plane.
std::string bendingFingersUrdf()
{
    const std::string inertia = "<inertia ixx=\"1e-6\" iyy=\"1e-6\" izz=\"1e-6\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/>";
    auto finger = [&](const std::string &side, double sign) { // sign: -1 left of the cube, +1 right
        const std::string x = std::to_string(0.0581 * sign), tip = std::to_string(-0.03 * sign) + " 0 -0.015",
                          axis = sign < 0 ? "0 -1 0" : "0 1 0";
        return "<link name=\"" + side + "_proximal\"><inertial><origin xyz=\"0 0 -0.02\"/><mass value=\"0.02\"/>"
            + inertia + "</inertial><collision><origin xyz=\"0 0 -0.02\"/><geometry><box size=\"0.01 0.01 0.03\"/>"
            + "</geometry></collision></link><joint name=\"" + side + "_1\" type=\"revolute\"><parent link=\"palm\"/>"
            + "<child link=\"" + side + "_proximal\"/><origin xyz=\"" + x + " 0 0.06\"/><axis xyz=\"" + axis
            + "\"/><limit lower=\"-1\" upper=\"1\" effort=\"10\" velocity=\"1\"/></joint><link name=\"" + side
            + "_tip\"><inertial><origin xyz=\"" + tip + "\"/><mass value=\"0.02\"/>" + inertia
            + "</inertial><collision><origin xyz=\"" + tip + "\"/><geometry><sphere radius=\"0.008\"/></geometry>"
            + "</collision></link><joint name=\"" + side + "_2\" type=\"revolute\"><parent link=\"" + side
            + "_proximal\"/><child link=\"" + side + "_tip\"/><origin xyz=\"0 0 -0.04\"/><axis xyz=\"" + axis
            + "\"/><limit lower=\"-1\" upper=\"1\" effort=\"10\" velocity=\"1\"/></joint>";
    };
    return "<robot name=\"bending\"><link name=\"palm\"><inertial><mass value=\"0.2\"/><inertia ixx=\"1e-4\" "
           "iyy=\"1e-4\" izz=\"1e-4\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial><collision><origin xyz=\"0 0 "
           "0.09\"/><geometry><box size=\"0.08 0.02 0.01\"/></geometry></collision></link>"
        + finger("left", -1.0) + finger("right", 1.0) + "</robot>";
}

// The fingers press along the contacts' normals with the forces' normal parts, and friction carries
// the rest: forces of 4 N along the normals and 3 N up leave a weightless cube where it is, each tip
// pressing 4 N (their up parts commanded too, as they once were, pushed it 5.4 mm up the hand).
TEST_F(ClosedForms, TheFingersPressAlongTheNormalsAndFrictionCarriesTheRest)
{
    const model::Hand fingers = model::loadHand(write("bending.urdf", bendingFingersUrdf()));
    ASSERT_EQ(fingers.fingers.size(), 2u);
    const model::GraspObject cube = object("<box size=\"0.04 0.04 0.04\"/>", 0.1, 0.5);
    std::vector<sim::FoundContact> contacts(2);
    std::vector<Eigen::Vector3d> forces;
    for (int i = 0; i < 2; ++i) {
        const double side = fingers.fingers[i].name == "left_tip" ? -1.0 : 1.0;
        contacts[i].finger = i;
        contacts[i].link = fingers.fingers[i].tipLink;
        contacts[i].point = Eigen::Vector3d(0.02 * side, 0, 0.005);
        contacts[i].normal = Eigen::Vector3d(-side, 0, 0); // into the cube
        contacts[i].distance = 1e-4;
        forces.push_back(4.0 * contacts[i].normal + Eigen::Vector3d(0, 0, 3.0));
    }
    sim::ValidationOptions o;
    o.directions = sim::GravityDirections::Down;
    o.gravity = Eigen::Vector3d::Zero();
    o.shakeAcceleration = 0.0;
    const sim::ValidationResult r = sim::validateGrasp(fingers, Eigen::Isometry3d::Identity(),
        Eigen::VectorXd::Zero(fingers.model->nq()), contacts, forces, cube, Eigen::Isometry3d::Identity(), o);
    EXPECT_TRUE(r.passed) << r.reason;
    EXPECT_LT(r.maxTranslation, 5e-4) << r.maxTranslation;
    ASSERT_EQ(r.contacts.size(), 2u);
    for (const sim::ContactTrace &c : r.contacts) {
        EXPECT_DOUBLE_EQ(c.commandedForce, 4.0);
        EXPECT_NEAR(c.meanForce, 4.0, 0.4);
    }
}

} // namespace

// Real meshes in the same world: a scanned ball lies on its lowest point (it may still roll: no rolling friction), and
// a ball dropped into a mug whose collision mesh is a convex decomposition (the YCB mug's 62 pieces, each a hull) lands
// inside the cup; one hull of the whole mesh would hold it above the rim.
TEST_F(ClosedForms, AScannedBallLiesOnItsLowestPoint)
{
    const std::filesystem::path urdf = std::filesystem::path(GW_SHARED_DATA) / "objects/golf_ball_ycb058/model.urdf";
    if (!std::filesystem::exists(urdf))
        GTEST_SKIP() << "shared data not found: " << urdf;
    const model::GraspObject ball = model::loadObject(urdf);
    Eigen::Isometry3d away = Eigen::Isometry3d::Identity(), start = Eigen::Isometry3d::Identity();
    away.translation() = Eigen::Vector3d(0, 0, 2.0);
    start.translation() = Eigen::Vector3d(0, 0, 0.1);
    sim::GraspSimulation s(hand, away, Eigen::VectorXd::Zero(hand.model->nq()), ball, start);
    s.addStaticBody(*table, Eigen::Isometry3d::Identity());
    s.setGravity(Eigen::Vector3d(0, 0, -kG));
    s.step(1500);
    const Eigen::Isometry3d pose = s.objectPose();
    double lowest = 1e9;
    for (const Eigen::Vector3f &p : ball.model->links()[0].collisions[0].mesh->positions)
        lowest = std::min(lowest, (pose * p.cast<double>()).z());
    EXPECT_NEAR(lowest, 0.0, 0.0015); // the hulls' collision margin is 0.5 mm
    EXPECT_NEAR(pose.translation().z() - lowest, 0.0427 / 2, 0.003);
}

TEST_F(ClosedForms, ABallDroppedIntoTheYcbMugLandsInsideIt)
{
    const std::filesystem::path shared(GW_SHARED_DATA);
    const auto mugFile = shared / "objects/mug_ycb025/model.urdf",
               ballFile = shared / "objects/golf_ball_ycb058/model.urdf";
    if (!std::filesystem::exists(mugFile) || !std::filesystem::exists(ballFile))
        GTEST_SKIP() << "shared data not found: " << mugFile;
    const auto mug = model::importUrdf(mugFile);
    const model::GraspObject ball = model::loadObject(ballFile);
    Eigen::Isometry3d away = Eigen::Isometry3d::Identity(), start = Eigen::Isometry3d::Identity();
    away.translation() = Eigen::Vector3d(0, 0, 2.0);
    start.translation() = Eigen::Vector3d(0.012, 0.001, 0.1); // above the cup's axis (the handle is at -x)
    sim::GraspSimulation s(hand, away, Eigen::VectorXd::Zero(hand.model->nq()), ball, start);
    s.addStaticBody(*mug.model, Eigen::Isometry3d::Identity());
    s.setGravity(Eigen::Vector3d(0, 0, -kG));
    s.step(2000);
    const Eigen::Vector3d at = s.objectPose().translation();
    // Wholly below the rim (at z = +41 mm: the centre under 41 - 21 mm); on one hull it would rest
    // at 62 mm or higher.
    EXPECT_LT(at.z(), 0.020) << "the ball rests at z = " << at.z() << " m";
    EXPECT_LT(std::hypot(at.x() - 0.012, at.y() - 0.001), 0.047 - 0.021); // within the cup's walls
    EXPECT_LT(s.objectVelocity().norm(), 0.01);
}
