// Forward kinematics on small hand-built trees, checked against hand-computed poses.
#include "model/kinematics/kinematics.h"
#include "model/kinematics/pose.h"

#include <gtest/gtest.h>

#include <numbers>

using namespace gw::model;

namespace {

constexpr double kPi = std::numbers::pi;

Link link(const std::string &name)
{
    Link l;
    l.name = name;
    return l;
}

Joint makeJoint(const std::string &name, JointType type, int parent, int child, Eigen::Vector3d offset,
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ())
{
    Joint j;
    j.name = name;
    j.type = type;
    j.parentLink = parent;
    j.childLink = child;
    j.origin = Eigen::Isometry3d(Eigen::Translation3d(offset));
    j.axis = axis;
    return j;
}

/// A planar two-link arm in the xy plane: links of 1.0 m and 0.5 m, revolute about z.
KinematicModel planarArm()
{
    KinematicModel m;
    m.name = "arm";
    const int base = m.addLink(link("base"));
    const int upper = m.addLink(link("upper"));
    const int lower = m.addLink(link("lower"));
    const int tip = m.addLink(link("tip"));
    m.addJoint(makeJoint("shoulder", JointType::Revolute, base, upper, { 0, 0, 0 }));
    m.addJoint(makeJoint("elbow", JointType::Revolute, upper, lower, { 1.0, 0, 0 }));
    m.addJoint(makeJoint("wrist", JointType::Fixed, lower, tip, { 0.5, 0, 0 }));
    m.finalize();
    return m;
}

TEST(Kinematics, PlanarArmTipPosition)
{
    const KinematicModel m = planarArm();
    ASSERT_EQ(m.nq(), 2);
    KinematicState s(m);
    forwardKinematics(m, s, Eigen::Vector2d(kPi / 2, -kPi / 2));
    const Eigen::Vector3d tip = s.linkPoses[m.linkIndex("tip")].translation();
    EXPECT_NEAR(tip.x(), 0.5, 1e-12);
    EXPECT_NEAR(tip.y(), 1.0, 1e-12);
    EXPECT_NEAR(tip.z(), 0.0, 1e-12);
}

TEST(Kinematics, WrongConfigurationSizeNamesBothSizes)
{
    const KinematicModel m = planarArm();
    KinematicState s(m);
    try {
        forwardKinematics(m, s, Eigen::Vector3d(0, 0, 0));
        FAIL() << "expected std::invalid_argument";
    } catch (const std::invalid_argument &e) {
        EXPECT_STREQ(e.what(), "forwardKinematics: configuration size: expected 2, got 3");
    }
}

TEST(Kinematics, MimicJointFollowsItsLeader)
{
    KinematicModel m;
    const int palm = m.addLink(link("palm"));
    const int a = m.addLink(link("a"));
    const int b = m.addLink(link("b"));
    m.addJoint(makeJoint("lead", JointType::Revolute, palm, a, { 0, 0.1, 0 }));
    Joint follower = makeJoint("follow", JointType::Revolute, palm, b, { 0, -0.1, 0 });
    follower.mimic = Mimic{ 0, -2.0, 0.1 };
    m.addJoint(follower);
    m.finalize();
    ASSERT_EQ(m.nq(), 1);
    EXPECT_FALSE(m.joints()[1].isActuated());

    KinematicState s(m);
    forwardKinematics(m, s, Eigen::VectorXd::Constant(1, 0.3));
    EXPECT_DOUBLE_EQ(s.jointValues[1], -2.0 * 0.3 + 0.1);
    const Eigen::Matrix3d expected = Eigen::AngleAxisd(-0.5, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    EXPECT_TRUE(s.linkPoses[b].linear().isApprox(expected, 1e-12));
}

TEST(Kinematics, PrismaticMovesAlongItsAxis)
{
    KinematicModel m;
    const int base = m.addLink(link("base"));
    const int slider = m.addLink(link("slider"));
    m.addJoint(makeJoint("slide", JointType::Prismatic, base, slider, { 0, 0, 0.2 }, Eigen::Vector3d(0, 1, 0)));
    m.finalize();
    KinematicState s(m);
    forwardKinematics(m, s, Eigen::VectorXd::Constant(1, 0.04));
    EXPECT_TRUE(s.linkPoses[slider].translation().isApprox(Eigen::Vector3d(0, 0.04, 0.2), 1e-15));
}

TEST(Kinematics, FloatingJointTakesSixCoordinates)
{
    KinematicModel m;
    const int world = m.addLink(link("world"));
    const int body = m.addLink(link("body"));
    m.addJoint(makeJoint("free", JointType::Floating, world, body, { 0, 0, 0 }));
    m.finalize();
    ASSERT_EQ(m.nq(), 6);
    KinematicState s(m);
    Eigen::VectorXd q(6);
    q << 1, 2, 3, 0, 0, kPi / 2;
    forwardKinematics(m, s, q);
    EXPECT_TRUE(s.linkPoses[body].isApprox(poseFromXyzRpy({ 1, 2, 3 }, { 0, 0, kPi / 2 }), 1e-12));
}

TEST(Kinematics, TreeErrorsAreExplained)
{
    KinematicModel twoRoots;
    twoRoots.addLink(link("a"));
    twoRoots.addLink(link("b"));
    try {
        twoRoots.finalize();
        FAIL();
    } catch (const std::invalid_argument &e) {
        EXPECT_STREQ(e.what(), "the model has two root links, 'a' and 'b'");
    }

    KinematicModel cycle;
    const int root = cycle.addLink(link("root"));
    const int a = cycle.addLink(link("a"));
    const int b = cycle.addLink(link("b"));
    cycle.addJoint(makeJoint("ra", JointType::Fixed, root, a, { 0, 0, 0 }));
    cycle.addJoint(makeJoint("ab", JointType::Fixed, a, b, { 0, 0, 0 }));
    cycle.addJoint(makeJoint("ba", JointType::Fixed, b, a, { 0, 0, 0 }));
    EXPECT_THROW(cycle.finalize(), std::invalid_argument);
}

TEST(Kinematics, DepthFirstOrderKeepsBranchesTogether)
{
    KinematicModel m;
    const int palm = m.addLink(link("palm"));
    const int f1a = m.addLink(link("f1a")), f1b = m.addLink(link("f1b")), f2a = m.addLink(link("f2a")),
              f2b = m.addLink(link("f2b"));
    m.addJoint(makeJoint("f1_1", JointType::Revolute, palm, f1a, { 0.1, 0, 0 }));
    m.addJoint(makeJoint("f2_1", JointType::Revolute, palm, f2a, { -0.1, 0, 0 }));
    m.addJoint(makeJoint("f1_2", JointType::Revolute, f1a, f1b, { 0, 0, 0.05 }));
    m.addJoint(makeJoint("f2_2", JointType::Revolute, f2a, f2b, { 0, 0, 0.05 }));
    m.finalize();
    std::vector<std::string> names;
    for (int j : m.actuatedJoints())
        names.push_back(m.joints()[j].name);
    EXPECT_EQ(names, (std::vector<std::string>{ "f1_1", "f1_2", "f2_1", "f2_2" }));
}

TEST(Kinematics, RpyRoundTrip)
{
    const Eigen::Vector3d rpy(0.3, -0.7, 2.1);
    EXPECT_TRUE(rpyFromRotation(rotationFromRpy(rpy)).isApprox(rpy, 1e-12));
    // URDF convention: R = Rz(yaw) Ry(pitch) Rx(roll), so a yaw of 90 degrees maps x to y.
    EXPECT_TRUE(
        (rotationFromRpy({ 0, 0, kPi / 2 }) * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY(), 1e-15));
}

} // namespace
