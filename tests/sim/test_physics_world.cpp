// The Bullet world: real objects fall under gravity and come to rest on the ground where they
// should.
#include "sim/physics/physics_world.h"

#include "model/io/urdf_import.h"
#include "model/kinematics/pose.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <numbers>

using namespace gw;
namespace fs = std::filesystem;

namespace {

TEST(PhysicsWorld, FreeFallFollowsGravity)
{
    sim::PhysicsWorld world;
    const auto pen = model::importUrdf(std::string(GW_RESOURCES) + "/objects/pen/pen.urdf");
    const int id = world.addBody(*pen.model, model::poseFromXyzRpy({ 0, 0, 1.0 }, { 0, 0, 0 }));
    world.simulate(0.25, 1.0 / 1000.0);
    // z = z0 - g t^2 / 2, within the integrator's first-order error (semi-implicit Euler: g t dt /
    // 2)
    EXPECT_NEAR(world.pose(id).translation().z(), 1.0 - 9.81 * 0.25 * 0.25 / 2, 9.81 * 0.25 * 0.001);
    EXPECT_NEAR(world.speed(id), 9.81 * 0.25, 1e-6);
}

TEST(PhysicsWorld, PenComesToRestLyingOnTheGround)
{
    sim::PhysicsWorld world;
    world.addGroundPlane();
    const auto pen = model::importUrdf(std::string(GW_RESOURCES) + "/objects/pen/pen.urdf");
    const int id = world.addBody(*pen.model, model::poseFromXyzRpy({ 0, 0, 0.05 }, { std::numbers::pi / 2, 0, 0 }));
    world.simulate(2.0);
    const Eigen::Isometry3d pose = world.pose(id);
    // It lies on its barrel (radius 5 mm) or its cap (5.25 mm), axis horizontal within 1.5 degrees.
    EXPECT_GT(pose.translation().z(), 0.0045);
    EXPECT_LT(pose.translation().z(), 0.0060);
    const Eigen::Vector3d axis = pose.linear() * Eigen::Vector3d::UnitZ();
    EXPECT_LT(std::abs(axis.z()), std::sin(1.5 * std::numbers::pi / 180));
    EXPECT_LT(world.speed(id), 1e-3);
}

TEST(PhysicsWorld, GolfBallMeshRestsOnItsLowestPoint)
{
    const fs::path urdf = fs::path(GW_SHARED_DATA) / "objects/golf_ball_ycb058/model.urdf";
    if (!fs::exists(urdf))
        GTEST_SKIP() << "shared data not found: " << urdf;
    const auto ball = model::importUrdf(urdf);
    sim::PhysicsWorld world;
    world.addGroundPlane();
    const int id = world.addBody(*ball.model, model::poseFromXyzRpy({ 0, 0, 0.1 }, { 0, 0, 0 }), 0.046, 0.5);
    world.simulate(1.5);
    const Eigen::Isometry3d pose = world.pose(id);
    double lowest = 1e9;
    for (const Eigen::Vector3f &p : ball.model->links()[0].collisions[0].mesh->positions)
        lowest = std::min(lowest, (pose * p.cast<double>()).z());
    EXPECT_NEAR(lowest, 0.0, 0.0015); // the convex hull's collision margin is 0.5 mm
    EXPECT_NEAR(pose.translation().z() - lowest, 0.0427 / 2, 0.003);
}

TEST(PhysicsWorld, BallDroppedIntoTheMugLandsInsideIt)
{
    // The YCB mug's collision mesh is a convex decomposition (62 pieces): each piece is a hull, so
    // the cup stays hollow. One hull of the whole mesh would hold the ball above the rim.
    const fs::path mugFile = fs::path(GW_SHARED_DATA) / "objects/mug_ycb025/model.urdf";
    const fs::path ballFile = fs::path(GW_SHARED_DATA) / "objects/golf_ball_ycb058/model.urdf";
    if (!fs::exists(mugFile) || !fs::exists(ballFile))
        GTEST_SKIP() << "shared data not found: " << mugFile;
    const auto mug = model::importUrdf(mugFile);
    const auto ball = model::importUrdf(ballFile);
    sim::PhysicsWorld world;
    world.addGroundPlane(Eigen::Vector3d::UnitZ(), -0.041); // the mug's bottom is at z = -41 mm
    const int mugId = world.addBody(*mug.model, Eigen::Isometry3d::Identity(), 0.3, 0.5);
    // Above the cup's axis (x = 12 mm: the handle is on the -x side), rim at z = +41 mm.
    const int ballId
        = world.addBody(*ball.model, model::poseFromXyzRpy({ 0.012, 0.001, 0.1 }, { 0, 0, 0 }), 0.046, 0.5);
    world.simulate(2.0, 1.0 / 1000.0);
    const Eigen::Vector3d at = world.pose(ballId).translation() - world.pose(mugId).translation();
    // Wholly below the rim (centre under 41 - 21 mm); on one hull it would rest at 62 mm or higher.
    EXPECT_LT(at.z(), 0.020) << "the ball rests at z = " << at.z() << " m";
    EXPECT_LT(std::hypot(at.x() - 0.012, at.y() - 0.001), 0.047 - 0.021); // within the cup's walls
    EXPECT_LT(world.speed(ballId), 0.01);
}

TEST(PhysicsWorld, BadInputIsRefused)
{
    sim::PhysicsWorld world;
    const auto pen = model::importUrdf(std::string(GW_RESOURCES) + "/objects/pen/pen.urdf");
    Eigen::Isometry3d nan = Eigen::Isometry3d::Identity();
    nan.translation().x() = std::numeric_limits<double>::quiet_NaN();
    try {
        world.addBody(*pen.model, nan);
        FAIL();
    } catch (const std::invalid_argument &e) {
        EXPECT_STREQ(e.what(), "PhysicsWorld: the pose of 'pen' is not finite");
    }
    EXPECT_EQ(world.bodyCount(), 0);
    EXPECT_THROW(world.pose(3), std::invalid_argument);
}

} // namespace
