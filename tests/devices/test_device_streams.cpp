// Devices on their real transports: the Polhemus tracker and the CyberGlove on pseudo-terminals
// that emulators answer, unplugged mid-stream and plugged in again; and the SpaceNavigator through
// Debian's real spacenavd, fed by an emulated serial Magellan SpaceMouse.
#include "devices/device_factory.h"
#include "devices/space_navigator.h"

#include "device_emulators.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <condition_variable>
#include <filesystem>

using namespace gw;
using namespace gw::devices;
namespace fs = std::filesystem;

namespace {

/// A device's samples and statuses as its thread hands them over.
struct Collector {
    std::mutex m;
    std::condition_variable changed;
    std::vector<DeviceSample> samples;
    std::vector<std::pair<DeviceStatus, std::string>> statuses;

    void open(InputDevice &d)
    {
        d.open(
            [this](const DeviceSample &s) {
                const std::lock_guard lock(m);
                samples.push_back(s);
                changed.notify_all();
            },
            [this](DeviceStatus st, const std::string &message) {
                const std::lock_guard lock(m);
                statuses.emplace_back(st, message);
                changed.notify_all();
            });
    }
    template <class F> bool waitFor(F done, std::chrono::milliseconds timeout = std::chrono::seconds(10))
    {
        std::unique_lock lock(m);
        return changed.wait_for(lock, timeout, [&] { return done(*this); });
    }
    std::size_t count()
    {
        const std::lock_guard lock(m);
        return samples.size();
    }
    DeviceSample last()
    {
        const std::lock_guard lock(m);
        return samples.back();
    }
};

bool has(const Collector &c, DeviceStatus s)
{
    for (const auto &st : c.statuses)
        if (st.first == s)
            return true;
    return false;
}

} // namespace

TEST(PolhemusStream, SamplesThenUnplugThenBackAgain)
{
    const fs::path link = fs::temp_directory_path() / ("gw_polhemus_" + std::to_string(::getpid()));
    auto tracker = std::make_unique<test::PolhemusEmulator>(true, 240.0, 2);
    tracker->setPose(1, { 10.f, 20.f, -5.f }, { 1.f, 0.f, 0.f, 0.f });
    tracker->setPose(2, { 0.f, 0.f, 1.f }, { 0.f, 1.f, 0.f, 0.f });
    tracker->terminal().link(link);
    std::string error;
    auto device = makeDevice("polhemus:" + link.string(), error);
    device->setRetryInterval(std::chrono::milliseconds(20));
    Collector c;
    c.open(*device);
    ASSERT_TRUE(c.waitFor([](Collector &x) { return x.samples.size() >= 20; })) << device->message();
    EXPECT_EQ(device->status(), DeviceStatus::Connected);
    EXPECT_EQ(device->name(), "Polhemus LIBERTY on " + link.string());
    // It asked for binary output in centimetres, position and quaternion, continuously.
    EXPECT_EQ(tracker->received().substr(0, 20), "PF1\rU1\rO*,2,7,1\rC\r");
    const DeviceSample s = c.last();
    const std::vector<double> expected = s.station == 1 ? std::vector<double>{ 0.1, 0.2, -0.05, 1, 0, 0, 0 }
                                                        : std::vector<double>{ 0, 0, 0.01, 0, 1, 0, 0 };
    for (std::size_t i = 0; i < 7; ++i)
        EXPECT_NEAR(s.values[i], expected[i], 1e-7) << i;

    // Unplugged mid-stream: the device says so and keeps looking.
    tracker->unplug();
    ASSERT_TRUE(c.waitFor([](Collector &x) { return has(x, DeviceStatus::Disconnected); }));
    EXPECT_EQ(device->status(), DeviceStatus::Disconnected);
    const auto unplugged = std::find_if(
        c.statuses.begin(), c.statuses.end(), [](const auto &st) { return st.first == DeviceStatus::Disconnected; });
    EXPECT_EQ(unplugged->second.rfind("unplugged: " + link.string() + ": read: ", 0), 0u) << unplugged->second;
    // While it is away, each attempt says why it failed.
    ASSERT_TRUE(c.waitFor(
        [&](Collector &x) { return x.statuses.back().second == link.string() + ": No such file or directory"; }));
    // Plugged in again (another terminal under the same name): it reconnects and streams.
    const std::size_t before = c.count();
    tracker = std::make_unique<test::PolhemusEmulator>(false, 60.0, 1);
    tracker->terminal().link(link);
    ASSERT_TRUE(c.waitFor([&](Collector &x) { return x.samples.size() >= before + 5; })) << device->message();
    EXPECT_EQ(device->status(), DeviceStatus::Connected);
    device->close();
    fs::remove(link);
}

TEST(PolhemusStream, GarbageACutOffRecordAndSilenceAreSaidAndNoSampleIsWrong)
{
    test::PolhemusEmulator tracker(true, 240.0, 1);
    tracker.setPose(1, { 10.f, 20.f, -5.f }, { 1.f, 0.f, 0.f, 0.f });
    std::string error;
    auto device = makeDevice("polhemus:" + tracker.path(), error);
    Collector c;
    c.open(*device);
    ASSERT_TRUE(c.waitFor([](Collector &x) { return x.samples.size() >= 10; })) << device->message();
    EXPECT_EQ(device->message(), "connected");
    // Garbage before every record, at ten times the rate: skipped, said, and every sample right.
    tracker.setGarbage(13);
    tracker.setRate(2400.0);
    std::size_t from = c.count();
    ASSERT_TRUE(c.waitFor([&](Collector &x) { return x.samples.size() >= from + 2000; })) << device->message();
    EXPECT_EQ(device->status(), DeviceStatus::Connected);
    const std::string garbage = device->message();
    EXPECT_EQ(garbage.rfind("connected; skipped ", 0), 0u) << garbage;
    EXPECT_NE(garbage.find(" bytes that were no record"), std::string::npos) << garbage;
    // A record cut off half way, then the stream again: the half is dropped, never completed by
    // the next record's bytes into a sample of nonsense.
    tracker.setGarbage(0);
    tracker.setPose(1, { 30.f, 0.f, 0.f }, { 0.f, 0.f, 0.f, 1.f });
    tracker.stopMidRecord();
    ASSERT_TRUE(c.waitFor([](Collector &x) {
        return !x.statuses.empty() && x.statuses.back().second.find("dropped 1 record") != std::string::npos;
    })) << device->message();
    from = c.count();
    tracker.resume();
    ASSERT_TRUE(c.waitFor([&](Collector &x) { return x.samples.size() >= from + 20; })) << device->message();
    {
        const std::lock_guard lock(c.m);
        for (const DeviceSample &s : c.samples) {
            const bool first = std::abs(s.values[0] - 0.1) < 1e-7 && std::abs(s.values[1] - 0.2) < 1e-7;
            const bool second = std::abs(s.values[0] - 0.3) < 1e-7 && std::abs(s.values[6] - 1.0) < 1e-7;
            ASSERT_TRUE(first || second) << "a sample of nonsense: " << s.values[0] << " " << s.values[1];
        }
    }
    // The stream stops: after a second of nothing, it is said; the device stays connected.
    tracker.stopMidRecord();
    ASSERT_TRUE(c.waitFor(
        [](Collector &x) {
            return !x.statuses.empty() && x.statuses.back().second.find("nothing for 1 s") != std::string::npos;
        },
        std::chrono::seconds(5)))
        << device->message();
    EXPECT_EQ(device->status(), DeviceStatus::Connected);
    EXPECT_NE(device->message().find("dropped 2 records (cut off or with an error)"), std::string::npos)
        << device->message();
    device->close();
}

TEST(PolhemusStream, SomethingElseOnThePortIsSaid)
{
    test::PseudoTerminal silent;
    std::string error;
    auto device = makeDevice("polhemus:" + silent.slavePath(), error);
    Collector c;
    c.open(*device);
    ASSERT_TRUE(c.waitFor(
        [](Collector &x) {
            return !x.statuses.empty() && !x.statuses.back().second.empty() && x.statuses.back().second != "connecting";
        },
        std::chrono::seconds(5)));
    EXPECT_EQ(device->message(),
        silent.slavePath()
            + ": no Polhemus records within 1 s of the continuous-output command (is it a PATRIOT or LIBERTY at "
              "115200 baud?)");
    EXPECT_EQ(device->status(), DeviceStatus::Connecting);
    device->close();
}

TEST(CyberGloveStream, SensorsThenUnplug)
{
    test::CyberGloveEmulator glove(18);
    std::vector<std::uint8_t> values(18);
    for (int i = 0; i < 18; ++i)
        values[std::size_t(i)] = std::uint8_t(10 + 10 * i);
    glove.setValues(values);
    std::string error;
    auto device = makeDevice("cyberglove:" + glove.path(), error);
    Collector c;
    c.open(*device);
    ASSERT_TRUE(c.waitFor([](Collector &x) { return x.samples.size() >= 5; })) << device->message();
    EXPECT_EQ(device->name(), "CyberGlove (18 sensors) on " + glove.path());
    EXPECT_EQ(device->channelNames().size(), 18u);
    EXPECT_EQ(c.last().values, std::vector<double>(values.begin(), values.end()));
    glove.unplug();
    ASSERT_TRUE(c.waitFor([](Collector &x) { return has(x, DeviceStatus::Disconnected); }));
    device->close();
}

// The real daemon: the emulated Magellan answers spacenavd's probe, then pushes. spacenavd passes a
// serial Magellan's axes on with z and rz negated (its Spaceball convention), and only when they
// change: a steady push varies by a count.
TEST(SpaceNavigatorStream, TheRealDaemonFedByAnEmulatedMagellan)
{
    if (test::SpacenavdProcess::executable().empty())
        GTEST_SKIP() << "spacenavd is not installed (scripts/install-deps.sh installs it)";
    test::MagellanEmulator magellan;
    test::SpacenavdProcess daemon;
    std::string error;
    ASSERT_TRUE(daemon.start(magellan.path(), error)) << error;
    ASSERT_TRUE(magellan.waitDetected(std::chrono::seconds(5)));
    EXPECT_EQ(SpaceNavigator::socketPath(), daemon.socket());
    const std::vector<AttachedDevice> attached = attachedDevices();
    ASSERT_FALSE(attached.empty());
    EXPECT_EQ(attached.front().spec, "spacenav");
    EXPECT_EQ(attached.front().description, "spacenavd at " + daemon.socket());

    auto device = makeDevice("spacenav", error);
    Collector c;
    c.open(*device);
    ASSERT_TRUE(c.waitFor([](Collector &x) { return has(x, DeviceStatus::Connected); })) << device->message();
    for (int i = 0; i < 10; ++i) {
        magellan.sendMotion({ 100 + i % 2, 0, -50, 0, 30, 20 });
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    ASSERT_TRUE(c.waitFor([](Collector &x) { return x.samples.size() >= 5; })) << device->message();
    const DeviceSample s = c.last();
    ASSERT_EQ(s.values.size(), 6u);
    EXPECT_NEAR(s.values[0], 100.5, 0.5);
    EXPECT_EQ(s.values[1], 0);
    EXPECT_EQ(s.values[2], 50);
    EXPECT_EQ(s.values[3], 0);
    EXPECT_EQ(s.values[4], 30);
    EXPECT_EQ(s.values[5], -20);
    magellan.sendKeys(1u << 1); // key 2 down
    ASSERT_TRUE(c.waitFor([](Collector &x) { return x.samples.back().buttons == 2u; })) << device->message();

    // The daemon stops: the device says so and does not crash.
    daemon.stop();
    ASSERT_TRUE(c.waitFor([](Collector &x) { return has(x, DeviceStatus::Disconnected); }));
    EXPECT_EQ(device->status(), DeviceStatus::Disconnected);
    device->close();
}
