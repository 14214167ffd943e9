// The refinement manager on the paper's hand and a real object: the Schunk SDH closing on the YCB
// golf ball (both from ../shared/data). Closing stops at the surface, the multibody follows its
// motors and mimic joints, touch sensors read penetration, refinement reaches force closure with
// forces that balance gravity, and validation tells a held grasp from one opened by 2 cm.
#include "sim/physics/force_control.h"
#include "sim/physics/grasp_closing.h"
#include "sim/physics/grasp_simulation.h"
#include "sim/refinement/refinement.h"
#include "sim/validation/validation.h"

#include "model/bodies/hand.h"
#include "model/bodies/object.h"
#include "model/grasp/grasp_template.h"
#include "model/kinematics/kinematics.h"

#include "sdh_golf_ball.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <limits>

using namespace gw;

namespace {

struct SdhGolfBall : ::testing::Test {
    void SetUp() override
    {
        std::optional<test::SdhGolfBall> s = test::loadSdhGolfBall();
        if (!s)
            GTEST_SKIP() << "the shared hands and objects are not beside the project (" << test::kSdh << ")";
        hand = std::move(s->hand);
        ball = std::move(s->ball);
        open = s->open;
        closed = s->closed;
        objectPose = s->objectPose;
        geometry = std::make_unique<sim::GraspGeometry>(hand, ball);
    }

    int q(const char *joint) const { return hand.model->joints()[hand.model->jointIndex(joint)].qIndex; }

    model::Hand hand;
    model::GraspObject ball;
    Eigen::VectorXd open, closed;
    Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
    Eigen::Isometry3d objectPose = Eigen::Isometry3d::Identity();
    std::unique_ptr<sim::GraspGeometry> geometry;
};

TEST_F(SdhGolfBall, ClosingStopsEveryFingertipAtTheSurface)
{
    const sim::ClosingResult r = sim::closeFingers(*geometry, base, open, closed, objectPose);
    ASSERT_EQ(r.contacts.size(), 3u);
    EXPECT_FALSE(r.startedInContact);
    const double radius = ball.measures.extents.maxCoeff() / 2;
    for (const sim::FoundContact &c : r.contacts) {
        EXPECT_TRUE(hand.model->links()[c.link].name.ends_with("3_link")) << hand.model->links()[c.link].name;
        EXPECT_GE(c.distance, 0.0);
        EXPECT_LE(c.distance, 5e-4);
        // On the ball's surface (a scanned sphere, 21.2-21.4 mm), the normal pointing to its
        // centre.
        const Eigen::Vector3d toCentre = objectPose.translation() - c.point;
        EXPECT_NEAR(toCentre.norm(), radius, 1e-3);
        EXPECT_GT(c.normal.dot(toCentre.normalized()), 0.99);
    }
    // The knuckle (spread) did not move; the fingers stopped short of their closing targets.
    EXPECT_DOUBLE_EQ(r.q[q("sdh_knuckle_joint")], 1.047);
    EXPECT_LT(r.q[q("sdh_finger_13_joint")], 0.5);
}

TEST_F(SdhGolfBall, MimicJointFollowsItsLeaderAndMotorsReachTheirTargets)
{
    Eigen::Isometry3d away = Eigen::Isometry3d::Identity();
    away.translation() = Eigen::Vector3d(0.5, 0, 0.21); // out of reach: nothing to touch
    sim::GraspSimulation s(hand, base, open, ball, away);
    s.setGravity(Eigen::Vector3d::Zero());
    Eigen::VectorXd target = open;
    target[q("sdh_knuckle_joint")] = 0.5;
    target[q("sdh_finger_13_joint")] = 0.3;
    s.holdPosition(target);
    s.step(500);
    const Eigen::VectorXd now = s.configuration();
    EXPECT_NEAR(now[q("sdh_knuckle_joint")], 0.5, 2e-3);
    EXPECT_NEAR(now[q("sdh_finger_13_joint")], 0.3, 2e-3);
    // sdh_finger_21_joint mimics the knuckle (multiplier 1): the model's state shows it through q.
    EXPECT_TRUE(s.contacts().empty());
}

TEST_F(SdhGolfBall, TouchSensorsReadPenetration)
{
    const sim::ClosingResult r = sim::closeFingers(*geometry, base, open, closed, objectPose);
    sim::GraspSimulation s(hand, base, r.q, ball, objectPose);
    const auto sensors = sim::defaultTouchSensors(hand, 0.003, 1000.0);
    ASSERT_EQ(sensors.size(), 10u); // every link of the three fingers' chains (three each) and the palm
    EXPECT_EQ(sensors.back().name, "palm");
    for (const sim::TouchSensor &t : sensors)
        s.addTouchSensor(t);
    // A fingertip touching the ball (within 0.5 mm): its 3 mm skin is compressed.
    int touching = 0;
    for (std::size_t i = 0; i < sensors.size(); ++i) {
        const sim::TouchReading reading = s.readTouchSensor(int(i));
        EXPECT_DOUBLE_EQ(reading.force, 0.0); // nothing has been simulated: no contact force yet
        if (sensors[i].name.ends_with("3_link")) {
            EXPECT_GT(reading.penetration, 0.002) << sensors[i].name;
            EXPECT_LT(reading.penetration, 0.0035) << sensors[i].name;
            ++touching;
        }
    }
    EXPECT_EQ(touching, 3);
    EXPECT_DOUBLE_EQ(s.readTouchSensor(9).force, 0.0); // the palm is far from the ball
}

TEST_F(SdhGolfBall, ValidationHoldsTheGraspAndDropsItOpenedByTwoCentimetres)
{
    const sim::ClosingResult r = sim::closeFingers(*geometry, base, open, closed, objectPose);
    const std::vector<double> forces(r.contacts.size(), 8.0);
    const sim::ValidationOptions o;
    const sim::ValidationResult held = sim::validateGrasp(hand, base, r.q, r.contacts, forces, ball, objectPose, o);
    EXPECT_TRUE(held.passed) << held.reason;
    // Six directions of gravity, each in its own world: -z with the shake (3.1 s), the other five
    // with the lift and hold alone (1.6 s each), at 1 kHz.
    EXPECT_EQ(held.steps, 11100);
    ASSERT_EQ(held.directions.size(), 6u);
    EXPECT_EQ(held.direction, "-z");
    EXPECT_LT(held.maxTranslation, 0.01);
    EXPECT_LT(held.maxRotation, o.rotationTolerance);
    ASSERT_FALSE(held.drift.empty());
    EXPECT_NEAR(held.drift.back().time, 3.1, 1e-9);

    // Opened by 2 cm and pressing with nothing, the fingers hold where they are and the ball falls
    // out. (Told to press, fingers under torque control close the 2 cm in the squeeze and hold it.)
    const Eigen::VectorXd opened = sim::openedGrasp(hand, base, r.q, r.contacts, 0.02);
    const sim::ValidationResult dropped = sim::validateGrasp(
        hand, base, opened, r.contacts, std::vector<double>(r.contacts.size(), 0.0), ball, objectPose, o);
    EXPECT_FALSE(dropped.passed);
    EXPECT_GT(dropped.maxTranslation, 0.01);
    EXPECT_TRUE(dropped.reason.starts_with("with gravity along -z: the object moved ")) << dropped.reason;
    EXPECT_TRUE(dropped.reason.ends_with(" (tolerance 10.0 mm)")) << dropped.reason;
}

// Force refinement's answer, fed to the simulation as the fingers' torques (tau = J^T f), holds the
// ball still through lift, hold and shaking; each contact keeps carrying force to the end. Without
// the fingers pressing, the same grasp drops the ball.
TEST_F(SdhGolfBall, TheForcesTheProgrammeFoundHoldTheBallInTheSimulation)
{
    sim::RefinementOptions ro;
    ro.validate = false;
    const sim::RefinementResult r = sim::refineGrasp(*geometry, base, open, closed, objectPose, ro);
    ASSERT_TRUE(r.forces.feasible) << r.forces.reason;
    const sim::ValidationResult v
        = sim::validateGrasp(hand, r.handBase, r.q, r.contacts, r.forces.forces, ball, objectPose);
    EXPECT_TRUE(v.passed) << v.reason;
    EXPECT_LT(v.maxTranslation, 0.002);
    EXPECT_LT(v.maxRotation, 0.05);
    ASSERT_EQ(v.contacts.size(), r.contacts.size());
    for (std::size_t i = 0; i < v.contacts.size(); ++i) {
        EXPECT_FALSE(v.contacts[i].lostAt) << "contact " << i << " lost at " << *v.contacts[i].lostAt;
        EXPECT_NEAR(v.contacts[i].commandedForce, r.forces.forces[i].dot(r.contacts[i].normal), 1e-12);
        EXPECT_GT(v.contacts[i].meanForce, 0.5 * v.contacts[i].commandedForce) << "contact " << i;
        EXPECT_LT(v.contacts[i].maxSlip, 0.002) << "contact " << i;
    }
    ASSERT_EQ(v.phases.size(), 6u);
    EXPECT_EQ(v.phases[5].name, "shake z");
    EXPECT_TRUE(v.phases[5].reached);
    EXPECT_EQ(v.frames.size(), v.drift.size() + 1);

    const std::vector<Eigen::Vector3d> none(r.contacts.size(), Eigen::Vector3d::Zero());
    const sim::ValidationResult loose = sim::validateGrasp(hand, r.handBase, r.q, r.contacts, none, ball, objectPose);
    EXPECT_FALSE(loose.passed);
    EXPECT_EQ(loose.failedPhase, "lift");

    // A contact that carries far more than the hand presses with is a wedge, not a hold. With the
    // threshold at a thousandth of the fingers' 30 N and the ball's weight, every contact is one,
    // and each direction fails naming its first contact.
    sim::ValidationOptions strict;
    strict.wedgedForce = 1e-3;
    const sim::ValidationResult wedged
        = sim::validateGrasp(hand, r.handBase, r.q, r.contacts, r.forces.forces, ball, objectPose, strict);
    EXPECT_FALSE(wedged.passed);
    ASSERT_EQ(wedged.directions.size(), 6u);
    const sim::ContactTrace &first = wedged.directions[0].contacts[0];
    double pressing = ball.mass.mass * 9.81;
    for (const model::Finger &f : hand.fingers)
        pressing += f.maxForce;
    EXPECT_NEAR(pressing, 30.0 + ball.mass.mass * 9.81, 1e-12); // three fingers of 10 N
    char expected[300];
    std::snprintf(expected, sizeof expected,
        "with gravity along -z: the object is wedged: %s pressed on it with %.0f N on average, %.0f times what "
        "the fingers press with and its weight together (links overlap it)",
        hand.model->links()[first.link].name.c_str(), first.meanForce, first.meanForce / pressing);
    EXPECT_EQ(wedged.reason, expected);
    EXPECT_NEAR(wedged.maxTranslation, v.maxTranslation, 1e-12); // the same run, judged on its forces too
    for (const sim::ValidationRun &d : wedged.directions)
        EXPECT_FALSE(d.passed) << d.direction;
}

TEST_F(SdhGolfBall, RefinementReachesForceClosureBalancesGravityAndValidates)
{
    // The supervisor's grasp, 6 mm off centre.
    Eigen::Isometry3d offCentre = base;
    offCentre.translation().x() += 0.006;
    const sim::RefinementResult r = sim::refineGrasp(*geometry, offCentre, open, closed, objectPose);
    EXPECT_FALSE(r.cancelled);
    ASSERT_EQ(r.contacts.size(), 3u);
    EXPECT_TRUE(r.after.forceClosure);
    EXPECT_GE(r.after.epsilonL1, r.before.epsilonL1);
    EXPECT_EQ(r.after.graspMatrixRank, 6);
    ASSERT_TRUE(r.forces.feasible) << r.forces.reason;
    EXPECT_LE(r.forces.residual, 1e-9);
    // The forces hold the ball's weight in each of the six directions; what the fingers are told
    // to press with is their mean, a squeeze that sums to nothing.
    ASSERT_EQ(r.forces.wrenchForces.size(), 6u);
    Eigen::Vector3d up = Eigen::Vector3d::Zero(), sum = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < r.contacts.size(); ++i) {
        up += r.forces.wrenchForces[0][i];
        sum += r.forces.forces[i];
    }
    EXPECT_NEAR(up.z(), ball.mass.mass * 9.81, 1e-9);
    EXPECT_NEAR(up.x(), 0.0, 1e-9);
    EXPECT_LE(sum.norm(), 1e-9);
    ASSERT_TRUE(r.validation.has_value());
    EXPECT_TRUE(r.validation->passed) << r.validation->reason;
    EXPECT_EQ(r.log.size(), 4u);

    model::Grasp grasp;
    grasp.contacts.push_back({ hand.fingers[0].name, "", {}, Eigen::Vector3d::UnitZ(), 3.0, false, {} });
    sim::storeRefinement(r, hand, objectPose, {}, ball.surface.friction, grasp);
    ASSERT_EQ(grasp.contacts.size(), 3u);
    EXPECT_FALSE(grasp.contacts[0].active); // the supervisor's flag survives
    EXPECT_EQ(grasp.provenance.method, "refined");
    ASSERT_TRUE(grasp.quality && grasp.validation);
    EXPECT_TRUE(grasp.quality->forceClosure);
    EXPECT_TRUE(grasp.validation->passed);
    EXPECT_EQ(grasp.validation->gravity, "six-directions");
    ASSERT_EQ(grasp.validation->directions.size(), 6u);
    EXPECT_EQ(grasp.validation->directions[3].direction, "-x");
    EXPECT_TRUE(grasp.validation->directions[3].passed);
    EXPECT_TRUE(grasp.wrist.isApprox(objectPose.inverse() * r.handBase));
    // The grasp as a robot executes it: preshape, the closing's target, where the fingers touched
    // (the grasp's joints), and where the squeeze settled in the validation.
    std::vector<std::string> phases;
    for (const model::GraspWaypoint &w : grasp.path)
        phases.push_back(w.phase);
    EXPECT_EQ(phases, (std::vector<std::string>{ "preshape", "close", "grasp", "squeeze" }));
    EXPECT_EQ(grasp.path[2].joints, grasp.joints);
    const int j = hand.model->actuatedJoints().front();
    const std::string &name = hand.model->joints()[j].name;
    EXPECT_DOUBLE_EQ(grasp.path[3].joints.at(name), r.validation->squeezed[hand.model->joints()[j].qIndex]);
}

// A finger through the object that no opening takes out is not simulated, where the physics
// would throw the object at its release: the reason names the link and how deep it is.
TEST_F(SdhGolfBall, AGraspWithAFingerThroughTheObjectIsNotSimulated)
{
    model::KinematicState state(*hand.model);
    model::forwardKinematics(*hand.model, state, open);
    const model::Finger &finger = hand.fingers.front();
    Eigen::Isometry3d through = Eigen::Isometry3d::Identity();
    through.translation() = state.linkPoses[finger.tipLink] * finger.contactPoint; // the ball about the tip
    sim::RefinementOptions o;
    o.search = false;
    o.maxIterations = 0;
    o.maxPenetration = 0.002;
    const sim::RefinementResult r = sim::refineGrasp(*geometry, base, open, open, through, o);
    ASSERT_FALSE(r.contacts.empty());
    EXPECT_FALSE(r.validation.has_value());
    const std::string link = hand.model->links()[r.contacts.front().link].name;
    EXPECT_EQ(geometry->fingerOf(r.contacts.front().link), 0);
    EXPECT_TRUE(r.notValidated.starts_with(link + " is ")) << r.notValidated;
    EXPECT_TRUE(r.notValidated.ends_with(" mm inside the object (more than 2.0 mm): not simulated")) << r.notValidated;
    EXPECT_EQ(r.log.back(), "validation: " + r.notValidated);
    ASSERT_EQ(r.attempts.size(), 1u);
    EXPECT_EQ(r.attempts.front().reason, r.notValidated);

    o.maxPenetration = std::numeric_limits<double>::infinity(); // the default: simulated all the same
    const sim::RefinementResult simulated = sim::refineGrasp(*geometry, base, open, open, through, o);
    ASSERT_TRUE(simulated.validation.has_value());
    EXPECT_FALSE(simulated.validation->passed);
    EXPECT_TRUE(simulated.notValidated.empty());
}

// The Robotiq 2F-85's inner knuckles close the four-bar with the fingers but belong to none: the
// closing does not stop at them, so their depth in the object is measured apart, counts against
// the grasp, and a search's candidate with one through the object is not simulated.
TEST(LinkageHand, AKnuckleOfNoFingerInsideTheObjectIsMeasured)
{
    const std::filesystem::path gripper = std::filesystem::path(GW_SHARED_DATA)
        / "hands/robotiq_2f_85/robotiq_2f_85_gripper_visualization/urdf/robotiq_arg2f_85_model_expanded.urdf";
    if (!std::filesystem::exists(gripper) || !std::filesystem::exists(test::kGolfBall))
        GTEST_SKIP() << "the shared hands and objects are not beside the project (" << gripper << ")";
    const model::Hand hand = model::loadHand(gripper);
    const model::GraspObject ball = model::loadObject(test::kGolfBall);
    const model::KinematicModel &m = *hand.model;
    const sim::GraspGeometry geometry(hand, ball);
    const int knuckle = m.linkIndex("left_inner_knuckle");
    ASSERT_GE(knuckle, 0);
    EXPECT_EQ(geometry.fingerOf(knuckle), -2);

    const Eigen::VectorXd open = hand.preshape("open");
    model::KinematicState state(m);
    model::forwardKinematics(m, state, open);
    Eigen::Isometry3d atKnuckle = Eigen::Isometry3d::Identity();
    // The ball about the knuckle's middle, between its joint and the inner finger it carries.
    atKnuckle.translation() = 0.5
        * (state.linkPoses[knuckle].translation() + state.linkPoses[m.linkIndex("left_inner_finger")].translation());
    const sim::ClosingResult c = sim::closeFingers(geometry, Eigen::Isometry3d::Identity(), open, open, atKnuckle);
    EXPECT_EQ(c.linkageLink, knuckle);
    EXPECT_GT(c.linkagePenetration, 0.015); // most of the ball's 21 mm radius
    for (const sim::FoundContact &f : c.contacts)
        EXPECT_NE(f.link, knuckle);

    sim::RefinementOptions o;
    o.search = false;
    o.maxIterations = 0;
    o.maxPenetration = 0.002;
    const sim::RefinementResult r = sim::refineGrasp(geometry, Eigen::Isometry3d::Identity(), open, open, atKnuckle, o);
    ASSERT_FALSE(r.contacts.empty()); // a finger touches the ball too: the grasp would be simulated
    EXPECT_FALSE(r.validation.has_value());
    char expected[160];
    std::snprintf(expected, sizeof expected,
        "left_inner_knuckle is %.1f mm inside the object (more than 2.0 mm): not simulated",
        c.linkagePenetration * 1000.0);
    EXPECT_EQ(r.notValidated, expected);
}

// Every direction of gravity runs in a world of its own: the same verdicts whatever the number of
// worker threads; the paper's single lift is one run of its own name; a search's candidate stops
// at the first direction that fails.
TEST_F(SdhGolfBall, ValidationJudgesSixDirectionsOfGravity)
{
    const sim::ClosingResult r = sim::closeFingers(*geometry, base, open, closed, objectPose);
    const std::vector<double> forces(r.contacts.size(), 8.0);
    sim::ValidationOptions o;
    o.jobs = 1;
    const sim::ValidationResult one = sim::validateGrasp(hand, base, r.q, r.contacts, forces, ball, objectPose, o);
    o.jobs = 2;
    const sim::ValidationResult two = sim::validateGrasp(hand, base, r.q, r.contacts, forces, ball, objectPose, o);
    ASSERT_EQ(one.directions.size(), 6u);
    ASSERT_EQ(two.directions.size(), 6u);
    const char *names[] = { "-z", "+z", "+x", "-x", "+y", "-y" };
    for (std::size_t d = 0; d < 6; ++d) {
        EXPECT_EQ(one.directions[d].direction, names[d]);
        EXPECT_EQ(one.directions[d].maxTranslation, two.directions[d].maxTranslation) << names[d];
        EXPECT_EQ(one.directions[d].passed, two.directions[d].passed) << names[d];
        EXPECT_NEAR(one.directions[d].gravity.norm(), 9.81, 1e-12);
        EXPECT_EQ(one.directions[d].phases.size(), d == 0 ? 6u : 3u) << names[d];
    }
    EXPECT_TRUE(one.directions[2].gravity.isApprox(Eigen::Vector3d(9.81, 0, 0)));

    o.directions = sim::GravityDirections::Down;
    const sim::ValidationResult down = sim::validateGrasp(hand, base, r.q, r.contacts, forces, ball, objectPose, o);
    ASSERT_EQ(down.directions.size(), 1u);
    EXPECT_EQ(down.direction, "down");
    EXPECT_EQ(down.steps, 3100);
    EXPECT_EQ(down.directions[0].maxTranslation, one.directions[0].maxTranslation); // the same run as -z

    o.directions = sim::GravityDirections::Six;
    o.stopAtFailure = true;
    const Eigen::VectorXd opened = sim::openedGrasp(hand, base, r.q, r.contacts, 0.02);
    const sim::ValidationResult dropped = sim::validateGrasp(
        hand, base, opened, r.contacts, std::vector<double>(r.contacts.size(), 0.0), ball, objectPose, o);
    EXPECT_FALSE(dropped.passed);
    EXPECT_EQ(dropped.directions.size(), 1u); // -z failed: the other five never ran
    EXPECT_EQ(dropped.failedPhase, "lift");
}

TEST_F(SdhGolfBall, WholeHandRefinementHoldsWithTheThumbOnItsRefinedForce)
{
    sim::RefinementOptions o;
    o.wholeHand = true;
    o.validate = false;
    const sim::RefinementResult r = sim::refineGrasp(*geometry, base, open, closed, objectPose, o);
    ASSERT_TRUE(r.forces.feasible) << r.forces.reason;
    ASSERT_TRUE(r.wholeHand.has_value());
    const int thumb = sim::activeFinger(hand);
    EXPECT_TRUE(hand.fingers[thumb].name.find("thumb") != std::string::npos) << hand.fingers[thumb].name;
    // The thumb's target is its refined normal force, or the floor of 1 N.
    double refined = 0.0;
    for (std::size_t i = 0; i < r.contacts.size(); ++i)
        if (r.contacts[i].finger == thumb)
            refined += r.forces.forces[i].dot(r.contacts[i].normal);
    EXPECT_DOUBLE_EQ(r.wholeHand->targetForce, std::max(1.0, refined));
    EXPECT_NEAR(r.wholeHand->meanActiveReading, r.wholeHand->targetForce, 0.05 * r.wholeHand->targetForce);
    EXPECT_TRUE(r.wholeHand->holds);
    ASSERT_EQ(r.log.size(), 4u);
    EXPECT_TRUE(r.log[3].starts_with("whole-hand force control: " + hand.fingers[thumb].name + " ")) << r.log[3];
    EXPECT_TRUE(r.log[3].find(", object held (") != std::string::npos) << r.log[3];
}

TEST_F(SdhGolfBall, RefinementCanBeCancelled)
{
    int calls = 0;
    const sim::RefinementResult r = sim::refineGrasp(
        *geometry, base, open, closed, objectPose, {}, [&](double, const std::string &) { return ++calls < 2; });
    EXPECT_TRUE(r.cancelled);
    EXPECT_EQ(calls, 2);
}

TEST_F(SdhGolfBall, WholeHandGraspThumbActiveOthersPassive)
{
    // A power grasp: the proximal links close around the ball 16 cm above the palm's base; the
    // thumb then pushes with a set force measured by its touch sensors, the fingers and palm hold.
    Eigen::VectorXd wrap = open;
    for (int j : hand.model->actuatedJoints()) {
        const model::Joint &joint = hand.model->joints()[j];
        if (joint.name != "sdh_knuckle_joint")
            wrap[joint.qIndex] = joint.name.ends_with("2_joint") ? 1.2 : 0.0;
    }
    Eigen::Isometry3d low = Eigen::Isometry3d::Identity();
    low.translation() = Eigen::Vector3d(0, 0, 0.16);
    const sim::ClosingResult closing = sim::closeFingers(*geometry, base, open, wrap, low);
    ASSERT_EQ(closing.contacts.size(), 3u);
    const int thumb = 2;
    ASSERT_TRUE(hand.fingers[thumb].thumb || hand.fingers[thumb].name.find("thumb") != std::string::npos);
    for (double force : { 3.0, 5.0, 8.0 }) {
        const sim::ForceControlResult r = sim::holdWholeHand(hand, base, closing.q, ball, low, thumb, force);
        // The thumb's sensors read the force asked for (within 2 % over the last half second) ...
        EXPECT_NEAR(r.meanActiveReading, force, 0.02 * force);
        // ... the passive fingers and the palm carry it and the ball's weight: it rests in the
        // hand.
        double passive = 0.0;
        for (double p : r.passiveReadings)
            passive += p;
        EXPECT_GT(passive, force * 0.5);
        EXPECT_LT(r.finalSpeed, 1e-3);
        EXPECT_LT(r.drift, 0.08); // it settles onto the palm, but stays in the hand
        EXPECT_GE(r.contacts.size(), 3u);
    }
    EXPECT_THROW(sim::holdWholeHand(hand, base, closing.q, ball, low, 7, 1.0), std::invalid_argument);
}

} // namespace

namespace {

// A forearm whose palm is not the URDF's root (the Robonaut 2's, from the shared data): its two
// wrist joints stand still in the open and closed preshapes, and in the validation every finger
// presses with its own joints, not with the wrist, which carries every finger alike and is not in
// the simulation. (When the wrist counted as the joint that moved a contact most, the finger held
// position and touched with 0.0 N when the object was let go.)
TEST(ForearmHand, TheWristIsNoFingersJointAndTheFingersPress)
{
    const std::filesystem::path r2
        = std::filesystem::path(GW_SHARED_DATA) / "hands/r2_hand/r2_description/robots/r2_left_forearm.urdf";
    if (!std::filesystem::exists(r2) || !std::filesystem::exists(test::kGolfBall))
        GTEST_SKIP() << "the shared hands and objects are not beside the project (" << r2 << ")";
    const model::Hand hand = model::loadHand(r2);
    const model::GraspObject ball = model::loadObject(test::kGolfBall);
    const model::KinematicModel &m = *hand.model;
    ASSERT_NE(hand.palmLink, m.rootLink());
    const Eigen::VectorXd open = hand.preshape("open"), shut = hand.preshape("closed");
    int wristJoints = 0;
    for (int l = hand.palmLink; m.links()[l].parentJoint >= 0; l = m.joints()[m.links()[l].parentJoint].parentLink) {
        const model::Joint &j = m.joints()[m.links()[l].parentJoint];
        if (!j.isActuated())
            continue;
        ++wristJoints;
        EXPECT_EQ(open[j.qIndex], shut[j.qIndex]) << j.name;
    }
    EXPECT_EQ(wristJoints, 2);

    // The seeded grasp as refine takes it (its preshape, then its path), refined without the search.
    const model::Grasp seeded = model::GraspTemplate(hand).place(ball.measures);
    auto withJoints = [&](Eigen::VectorXd q, const model::JointValues &values) {
        for (const auto &[name, value] : values)
            q[m.joints()[m.jointIndex(name)].qIndex] = value;
        return q;
    };
    Eigen::VectorXd start = seeded.preshape.empty() ? m.neutralConfiguration() : hand.preshape(seeded.preshape);
    std::optional<Eigen::VectorXd> target;
    for (const model::GraspWaypoint &w : seeded.path)
        if (w.phase == "preshape")
            start = withJoints(start, w.joints);
        else if (w.phase == "close")
            target = withJoints(start, w.joints);
    const Eigen::VectorXd closed
        = target.value_or(sim::closingTarget(hand, seeded.wrist, start, shut, ball.measures.centroid));
    const sim::GraspGeometry geometry(hand, ball);
    sim::RefinementOptions o;
    o.search = false;
    o.validation.directions = sim::GravityDirections::Down;
    const sim::RefinementResult r
        = sim::refineGrasp(geometry, seeded.wrist, start, closed, Eigen::Isometry3d::Identity(), o);
    ASSERT_TRUE(r.validation);
    // No finger is pressed from inside the object: one the preshape put through it opened back to
    // its surface (closeFingers), where the simulation's contact carries only what the finger pushes.
    for (const sim::FoundContact &c : r.contacts)
        EXPECT_GE(c.distance, -sim::ClosingOptions{}.touchDistance) << m.links()[c.link].name;
    // The fingers whose own joints press their contact into the object do so with their force at
    // the end of the squeeze (the middle finger, which the wrist's column used to take, with all of
    // it within 15 %: 4.48 of 5 N with its phalanges' inertia from their geometry); a contact its
    // finger's joints move along the surface (the ring's side) carries none.
    int pressing = 0;
    for (const sim::ContactTrace &t : r.validation->contacts) {
        if (t.finger < 0)
            continue;
        ASSERT_FALSE(t.samples.empty());
        if (t.samples.front().normalForce > 0.5 * t.commandedForce)
            ++pressing;
        if (m.links()[t.link].name == "r2/left_middle_medial") {
            EXPECT_NEAR(t.samples.front().normalForce, t.commandedForce, 0.15 * t.commandedForce);
        }
    }
    EXPECT_GT(pressing, 0);
}

} // namespace
