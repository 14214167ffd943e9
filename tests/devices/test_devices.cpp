// Device drivers: what works on a machine with no devices (spacenavd absent) and the mapping of
// 6-DOF motion to poses.
#include "devices/six_dof.h"
#include "devices/space_navigator.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <numbers>
#include <thread>

using namespace gw::devices;

namespace {

TEST(SpaceNavigator, AbsentDaemonIsNamed)
{
    setenv("SPNAV_SOCKET", "/nonexistent/spnav.sock", 1);
    SpaceNavigator device;
    device.open({}, {});
    for (int i = 0; i < 100 && device.message() == "connecting"; ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    EXPECT_EQ(device.status(), DeviceStatus::Connecting);
    EXPECT_EQ(device.message(),
        "SpaceNavigator: cannot connect to spacenavd at /nonexistent/spnav.sock (is the daemon running?)");
    device.close();
    unsetenv("SPNAV_SOCKET");
}

TEST(SixDof, TranslationAndRotationScaleWithPeriod)
{
    SixDofMapping m;
    m.metresPerSecondPerUnit = 0.001;
    m.radiansPerSecondPerUnit = 0.01;
    m.deadZone = 5;
    SixDofSample s;
    s.translation = { 100, 0, -3 }; // z inside the dead zone
    s.rotation = { 0, 0, 50 };
    s.period = 0.5;
    const Eigen::Isometry3d out = applySixDof(Eigen::Isometry3d::Identity(), s, m);
    EXPECT_TRUE(out.translation().isApprox(Eigen::Vector3d(0.05, 0, 0), 1e-15));
    const Eigen::AngleAxisd turn(out.linear());
    EXPECT_NEAR(turn.angle(), 0.25, 1e-12);
    EXPECT_TRUE(turn.axis().isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
}

TEST(SixDof, DeviceAxesMapIntoTheFrame)
{
    SixDofMapping m;
    m.metresPerSecondPerUnit = 0.001;
    m.deadZone = 0;
    // A device whose y axis points along the frame's z (the SpaceNavigator's "push down" is -y).
    m.deviceToFrame = Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
    SixDofSample s;
    s.translation = { 0, 10, 0 };
    s.period = 1.0;
    const Eigen::Isometry3d out = applySixDof(Eigen::Isometry3d::Identity(), s, m);
    EXPECT_TRUE(out.translation().isApprox(Eigen::Vector3d(0, 0, 0.01), 1e-15));
}

TEST(SixDof, NonFiniteSampleLeavesThePose)
{
    SixDofSample s;
    s.translation = { std::numeric_limits<double>::quiet_NaN(), 0, 0 };
    s.period = 0.01;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = Eigen::Vector3d(1, 2, 3);
    EXPECT_TRUE(applySixDof(pose, s, SixDofMapping{}).isApprox(pose));
}

} // namespace
