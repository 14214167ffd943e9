// Force refinement (paper eq. 3-6): the forces balance gravity, respect the cones and the limits,
// and an impossible problem names the constraint that binds.
#include "sim/quality/force_optimization.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <numbers>
#include <thread>

using namespace gw::sim;

namespace {

/// Three fingertips around a golf ball's equator, 120 degrees apart, normals into the ball.
ForceProblem golfBallPinch(double friction)
{
    ForceProblem p;
    const double r = 0.02135;
    for (int i = 0; i < 3; ++i) {
        const double a = 2.0 * std::numbers::pi * i / 3;
        const Eigen::Vector3d u(std::cos(a), std::sin(a), 0);
        p.contacts.push_back({ r * u, -u, 1.0, 10.0 });
    }
    p.friction = friction;
    p.externalWrench = gravityWrench(0.0459, Eigen::Vector3d::Zero());
    return p;
}

TEST(ForceOptimization, BalancesGravityWithinTheCones)
{
    const ForceProblem p = golfBallPinch(0.5);
    const ForceSolution s = optimizeForces(p);
    ASSERT_TRUE(s.feasible) << s.reason;
    EXPECT_LE(s.residual, 1e-9);
    double lift = 0.0;
    for (std::size_t i = 0; i < s.forces.size(); ++i) {
        const Eigen::Vector3d &f = s.forces[i];
        const double normal = f.dot(p.contacts[i].normal);
        const double tangential = (f - normal * p.contacts[i].normal).norm();
        EXPECT_GE(normal, -1e-9);
        EXPECT_LE(normal, 10.0 + 1e-9);
        EXPECT_LE(tangential, 0.5 * normal + 1e-9); // inside the (inscribed) linearised cone
        lift += f.z();
    }
    EXPECT_NEAR(lift, 0.0459 * 9.81, 1e-9);
    // mu = -sum w f_z / f_max: with the forces' bounds this pushes every normal force to its maximum
    EXPECT_NEAR(s.objective, -3.0, 1e-6);
}

TEST(ForceOptimization, TooLittleFrictionIsNamed)
{
    ForceProblem p = golfBallPinch(0.5);
    for (ForceContact &c : p.contacts)
        c.maxForce = 0.2; // 0.6 N of squeeze holds 0.45 N only with friction above 0.75
    const ForceSolution s = optimizeForces(p);
    EXPECT_FALSE(s.feasible);
    EXPECT_EQ(s.reason, "friction too low for this external wrench");
}

TEST(ForceOptimization, NoFrictionCannotLiftIt)
{
    const ForceSolution s = optimizeForces(golfBallPinch(0.0));
    EXPECT_FALSE(s.feasible);
    EXPECT_EQ(s.reason, "friction too low for this external wrench");
}

// Where no forces hold the whole weight, the fingers press with the forces that hold the largest
// share of it: all the friction they have upward, and nothing sideways that would throw the ball.
TEST(ForceOptimization, TheLargestShareOfAWeightTooHeavyIsHeldWithoutAPush)
{
    ForceProblem p = golfBallPinch(0.5);
    for (ForceContact &c : p.contacts)
        c.maxForce = 0.2; // 3 x 0.2 N x 0.5 = 0.3 N up, of a 0.450 N weight
    const ForceSolution s = optimizeLargestShare(p);
    EXPECT_FALSE(s.feasible);
    EXPECT_EQ(s.reason, "friction too low for this external wrench");
    const double weight = 0.0459 * 9.81;
    EXPECT_LE(s.share, 0.3 / weight);
    EXPECT_GE(s.share, 0.3 / weight - 1.0 / 128);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d &f : s.forces)
        sum += f;
    EXPECT_NEAR(sum.z(), s.share * weight, 1e-9);
    EXPECT_NEAR(sum.head<2>().norm(), 0.0, 1e-9);

    // Without friction nothing lifts it: the share is 0, and the squeeze is the strongest whose
    // forces cancel, every finger at its maximum.
    const ForceSolution none = optimizeLargestShare(golfBallPinch(0.0));
    EXPECT_FALSE(none.feasible);
    EXPECT_EQ(none.share, 0.0);
    ASSERT_EQ(none.forces.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i)
        EXPECT_NEAR(none.forces[i].dot(golfBallPinch(0.0).contacts[i].normal), 10.0, 1e-9);

    // A problem it can hold whole is optimizeForces' answer.
    const ForceSolution whole = optimizeLargestShare(golfBallPinch(0.5));
    EXPECT_TRUE(whole.feasible);
    EXPECT_EQ(whole.share, 1.0);
    EXPECT_NEAR(whole.objective, -3.0, 1e-6);
}

TEST(ForceOptimization, MaximumAngleNarrowsTheCone)
{
    ForceProblem p = golfBallPinch(2.0);
    p.maxAngle = 0.01; // forces almost along the normals: gravity cannot be held at any squeeze
    for (ForceContact &c : p.contacts)
        c.maxForce = 10.0;
    const ForceSolution s = optimizeForces(p);
    EXPECT_FALSE(s.feasible);
}

/// The ball's weight with gravity along each of its six axes.
std::vector<ForceProblem::NamedWrench> sixWeights(double mass)
{
    std::vector<ForceProblem::NamedWrench> out;
    const char *names[] = { "-z", "+z", "+x", "-x", "+y", "-y" };
    const Eigen::Vector3d g[] = { -Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX(),
        -Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitY() };
    for (int d = 0; d < 6; ++d)
        out.push_back({ std::string("with gravity along ") + names[d],
            gravityWrench(mass, Eigen::Vector3d::Zero(), 9.81 * g[d]) });
    return out;
}

// With the weight in all six directions the programme finds forces for each one within the same
// cones and limits, and the forces it asks the fingers for are their mean: a squeeze that balances
// no weight of its own (the six weights cancel), so the same command serves any orientation.
TEST(ForceOptimization, SixWeightsAreEachBalancedAndTheCommandIsTheirSqueeze)
{
    ForceProblem p = golfBallPinch(0.5);
    p.externalWrenches = sixWeights(0.0459);
    const ForceSolution s = optimizeForces(p);
    ASSERT_TRUE(s.feasible) << s.reason;
    ASSERT_EQ(s.wrenchForces.size(), 6u);
    EXPECT_LE(s.residual, 1e-9);
    for (std::size_t w = 0; w < 6; ++w) {
        Eigen::Vector3d net = p.externalWrenches[w].wrench.head<3>();
        for (std::size_t i = 0; i < 3; ++i) {
            const Eigen::Vector3d &f = s.wrenchForces[w][i];
            const double normal = f.dot(p.contacts[i].normal);
            EXPECT_LE(normal, 10.0 + 1e-9);
            EXPECT_LE((f - normal * p.contacts[i].normal).norm(), 0.5 * normal + 1e-9);
            net += f;
        }
        EXPECT_LE(net.norm(), 1e-9) << p.externalWrenches[w].name;
    }
    Eigen::Vector3d squeeze = Eigen::Vector3d::Zero(), torque = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < 3; ++i) {
        squeeze += s.forces[i];
        torque += p.contacts[i].point.cross(s.forces[i]);
        EXPECT_GT(s.forces[i].dot(p.contacts[i].normal), 9.0); // the paper's objective: pressed near the maximum
    }
    EXPECT_LE(squeeze.norm(), 1e-9);
    EXPECT_LE(torque.norm(), 1e-9);
    EXPECT_NEAR(s.objective, -18.0, 1e-6); // every contact at its maximum in every direction
}

// A tray under the object holds it with gravity down and no other way: the reason names the first
// direction that cannot be balanced.
TEST(ForceOptimization, AWeightThatCannotBeHeldIsNamedByItsDirection)
{
    ForceProblem p;
    for (int i = 0; i < 3; ++i) {
        const double a = 2.0 * std::numbers::pi * i / 3;
        p.contacts.push_back(
            { Eigen::Vector3d(0.02 * std::cos(a), 0.02 * std::sin(a), -0.02), Eigen::Vector3d::UnitZ(), 1.0, 10.0 });
    }
    p.externalWrench = gravityWrench(0.1, Eigen::Vector3d::Zero());
    EXPECT_TRUE(optimizeForces(p).feasible);
    p.externalWrenches = sixWeights(0.1);
    const ForceSolution s = optimizeForces(p);
    EXPECT_FALSE(s.feasible);
    EXPECT_EQ(s.reason,
        "with gravity along +z: the contacts cannot balance this external wrench in any direction they can push");
}

} // namespace

// The programme a thread keeps and changes in place gives each problem the answer a fresh thread
// gives it, after problems of the same shape that could not be balanced too: a grasp must not
// depend on what its thread solved before. (The double free in Clp's pricing arrays after an
// infeasible solve showed only on the search's own sequence: cli_refine_holds_panda_capsule.)
TEST(ForceOptimization, AThreadsProgrammeAnswersAsAFreshOneAfterInfeasibleProblems)
{
    std::vector<ForceProblem> problems;
    for (int n = 0; n < 120; ++n) {
        ForceProblem p = golfBallPinch(0.2 + 0.01 * (n % 60));
        const double tilt = 0.02 * (n % 17);
        p.contacts[0].normal = Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitZ()) * p.contacts[0].normal;
        const Eigen::Vector3d centre(0.001 * (n % 7), 0.0, 0.004 * (n % 5));
        for (const Eigen::Vector3d &g : { Eigen::Vector3d(0, 0, -9.81), Eigen::Vector3d(9.81, 0, 0) })
            p.externalWrenches.push_back({ "g", gravityWrench(0.05 + 0.1 * (n % 11), centre, g) });
        problems.push_back(std::move(p));
    }
    int feasible = 0, infeasible = 0;
    for (const ForceProblem &p : problems) {
        const ForceSolution here = optimizeForces(p);
        ForceSolution fresh;
        std::thread([&] { fresh = optimizeForces(p); }).join();
        ASSERT_EQ(here.feasible, fresh.feasible) << here.reason << " / " << fresh.reason;
        EXPECT_EQ(here.reason, fresh.reason);
        (here.feasible ? feasible : infeasible) += 1;
        for (std::size_t i = 0; i < here.forces.size(); ++i)
            EXPECT_LE((here.forces[i] - fresh.forces[i]).norm(), 1e-9);
    }
    EXPECT_GT(feasible, 10);
    EXPECT_GT(infeasible, 10);
}
