// The devices' byte streams at the report level: Polhemus binary records, CyberGlove records, P5
// glove reports and 3Dconnexion HID reports, each byte-exact in and values out; the specs the
// factory takes; recordings; the glove's calibration and the tracker's clutch.
#include "devices/cyberglove.h"
#include "devices/device_factory.h"
#include "devices/hid_devices.h"
#include "devices/hid_enumeration.h"
#include "devices/mapping.h"
#include "devices/polhemus.h"
#include "devices/recording.h"

#include "model/core/errors.h"

#include "scratch.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>

using namespace gw::devices;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string &name)
{
    return gw::test::scratchRoot() / name;
}

void writeText(const fs::path &file, const std::string &text)
{
    std::ofstream(file) << text;
}

std::string loadError(const fs::path &file)
{
    try {
        loadRecording(file);
    } catch (const gw::model::LoadError &e) {
        return e.what();
    }
    return "no error";
}

} // namespace

TEST(DeviceFactory, SpecsAndTheirErrors)
{
    std::string error;
    EXPECT_EQ(makeDevice("spacenav", error)->kind(), DeviceKind::SixDof);
    EXPECT_EQ(makeDevice("spacenav-hid", error)->kind(), DeviceKind::SixDof);
    EXPECT_EQ(makeDevice("p5", error)->kind(), DeviceKind::Glove);
    const auto tracker = makeDevice("polhemus:/dev/ttyS7", error);
    EXPECT_EQ(tracker->kind(), DeviceKind::Tracker);
    EXPECT_EQ(tracker->name(), "Polhemus tracker on /dev/ttyS7");
    EXPECT_EQ(tracker->status(), DeviceStatus::Closed);
    EXPECT_EQ(makeDevice("cyberglove:/dev/ttyUSB0", error)->name(), "CyberGlove (22 sensors) on /dev/ttyUSB0");
    EXPECT_EQ(makeDevice("wiimote", error), nullptr);
    EXPECT_EQ(error,
        "unknown device 'wiimote' (give spacenav, spacenav-hid, p5, polhemus:/dev/ttyX, cyberglove:/dev/ttyX or "
        "replay:FILE)");
    EXPECT_EQ(makeDevice("polhemus:", error), nullptr);
    EXPECT_EQ(error, "device 'polhemus:' needs a serial port after the colon");
    EXPECT_EQ(makeDevice("replay:/nonexistent/x.gwrec", error), nullptr);
    EXPECT_EQ(error, "/nonexistent/x.gwrec: cannot open the recording");
}

TEST(Polhemus, RecordsParseToMetresAndQuaternions)
{
    const float cm[3] = { 12.5f, -3.0f, 40.0f };
    const float q[4] = { 0.0f, 0.0f, 0.0f, 2.0f }; // not normalised: 180 degrees about z
    std::string stream = "\x01junk" + polhemusRecord(true, 2, cm, q);
    const std::string second = polhemusRecord(false, 1, cm, q);
    EXPECT_EQ(second.size(), 38u);
    EXPECT_EQ(second.substr(0, 8),
        std::string("PA\x01"
                    "C\0\0\x1e\0",
            8));
    stream += second.substr(0, 20); // half a record
    int skipped = 0, dropped = 0;
    std::vector<DeviceSample> s = takePolhemusRecords(stream, &skipped, &dropped);
    ASSERT_EQ(s.size(), 1u);
    EXPECT_EQ(skipped, 5);
    EXPECT_EQ(s[0].station, 2);
    ASSERT_EQ(s[0].values.size(), 7u);
    EXPECT_NEAR(s[0].values[0], 0.125, 1e-7);
    EXPECT_NEAR(s[0].values[1], -0.03, 1e-7);
    EXPECT_NEAR(s[0].values[2], 0.40, 1e-7);
    EXPECT_DOUBLE_EQ(s[0].values[6], 1.0);
    EXPECT_EQ(stream.size(), 20u); // the half record waits for the rest
    stream += second.substr(20);
    s = takePolhemusRecords(stream, &skipped, &dropped);
    ASSERT_EQ(s.size(), 1u);
    EXPECT_EQ(s[0].station, 1);
    EXPECT_TRUE(stream.empty());

    std::string failed = polhemusRecord(true, 1, cm, q);
    failed[4] = 3; // the tracker's error code
    EXPECT_TRUE(takePolhemusRecords(failed, &skipped, &dropped).empty());
    EXPECT_EQ(dropped, 1);
}

TEST(CyberGlove, RecordsAndSensorNames)
{
    EXPECT_EQ(cyberGloveSensorNames(22).size(), 22u);
    EXPECT_EQ(cyberGloveSensorNames(22)[6], "index_dij");
    EXPECT_EQ(cyberGloveSensorNames(18).size(), 18u);
    EXPECT_EQ(cyberGloveSensorNames(18)[6], "middle_mpj");
    std::string stream = std::string("\x07S\x01\x02\x03", 5) + '\0' + "S\x0a\x0b";
    int skipped = 0;
    const std::vector<DeviceSample> s = takeCyberGloveRecords(stream, 3, &skipped);
    ASSERT_EQ(s.size(), 1u);
    EXPECT_EQ(s[0].values, (std::vector<double>{ 1, 2, 3 }));
    EXPECT_EQ(skipped, 1);
    EXPECT_EQ(stream, "S\x0a\x0b");
}

// A report built bit by bit as libp5glove reads it: bends 5, 63, 0, 33, 17; buttons A and C; LED 4 in
// the first slot with readings -3, 500, -512; the other slots empty.
TEST(P5Glove, AReportByteForByte)
{
    const std::uint8_t report[24] = { 0x01, 0x17, 0xf0, 0x21, 0x44, 0x54, 0xff, 0xff, 0xf5, 0xf4, 0x80, 0x00, 0x00, 0,
        0, 0, 0, 0, 0, 0, 0, 0, 0, 0 };
    const std::optional<P5Report> r = parseP5Report(report, sizeof report);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->fingers, (std::array<int, 5>{ 5, 63, 0, 33, 17 }));
    EXPECT_EQ(r->buttons, 5u);
    EXPECT_EQ(r->leds[0].id, 4);
    EXPECT_EQ(r->leds[0].v2, -3);
    EXPECT_EQ(r->leds[0].v1, 500);
    EXPECT_EQ(r->leds[0].h, -512);
    EXPECT_EQ(r->leds[1].id, -1);
    const DeviceSample s = p5Sample(*r);
    ASSERT_EQ(s.values.size(), 9u);
    EXPECT_EQ(std::vector<double>(s.values.begin(), s.values.begin() + 5), (std::vector<double>{ 5, 63, 0, 33, 17 }));
    EXPECT_EQ(s.values[8], 1.0); // LED 4 seen: its position is the glove's
    EXPECT_EQ(Eigen::Vector3d(s.values[5], s.values[6], s.values[7]), *p5LedPosition(r->leds[0]));
    EXPECT_EQ(s.buttons, 5u);
    EXPECT_FALSE(parseP5Report(report, 20));
    std::uint8_t other[24] = { 2 };
    EXPECT_FALSE(parseP5Report(other, 24));
}

// The tower's triangulation with libp5glove's nominal geometry (7.9 inches, +17 and -10 degrees),
// against values worked by hand from its formula.
TEST(P5Glove, LedPositionsByTriangulation)
{
    P5Report::Led led;
    led.id = 3;
    const Eigen::Vector3d ahead = *p5LedPosition(led);
    EXPECT_NEAR(ahead.x(), 0.0, 1e-6);
    EXPECT_NEAR(ahead.y(), 0.026933, 1e-6);
    EXPECT_NEAR(ahead.z(), 0.014937, 1e-6);
    led.v1 = -100;
    led.h = 50;
    const Eigen::Vector3d aside = *p5LedPosition(led);
    EXPECT_NEAR(aside.x(), -0.069523, 1e-6);
    EXPECT_NEAR(aside.y(), -0.025798, 1e-6);
    EXPECT_NEAR(aside.z(), 0.310599, 1e-6);
    led.id = -1;
    EXPECT_FALSE(p5LedPosition(led));
    // A reading past the range wraps around; libp5glove unwraps it against the previous one.
    EXPECT_EQ(unwrapP5Reading(-500, 500), 524);
    EXPECT_EQ(unwrapP5Reading(500, -500), -524);
    EXPECT_EQ(unwrapP5Reading(450, -300), -574);
    EXPECT_EQ(unwrapP5Reading(-500, -400), -500);
    // No LED seen: the glove keeps its last position and says so.
    P5Report none;
    const DeviceSample s = p5Sample(none, Eigen::Vector3d(0.1, 0.2, 0.3));
    EXPECT_EQ(std::vector<double>(s.values.begin() + 5, s.values.end()), (std::vector<double>{ 0.1, 0.2, 0.3, 0.0 }));
}

// spacenavd's convention from the USB axes: (x, -z, -y, rx, -rz, -ry).
TEST(SpaceMouseHid, ReportsInTheDaemonsConvention)
{
    SpaceMouseState s;
    const std::uint8_t translation[7] = { 1, 100, 0, 0x38, 0xff, 20, 0 }; // x 100, y -200, z 20
    ASSERT_TRUE(applySpaceMouseReport(translation, 7, s));
    const std::uint8_t rotation[7] = { 2, 1, 0, 2, 0, 3, 0 };
    ASSERT_TRUE(applySpaceMouseReport(rotation, 7, s));
    EXPECT_EQ(s.axes, (std::array<double, 6>{ 100, -20, 200, 1, -3, -2 }));
    const std::uint8_t both[13] = { 1, 10, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0xfb, 0xff }; // x 10, rz -5
    ASSERT_TRUE(applySpaceMouseReport(both, 13, s));
    EXPECT_EQ(s.axes, (std::array<double, 6>{ 10, 0, 0, 0, 5, 0 }));
    const std::uint8_t buttons[3] = { 3, 2, 0 };
    ASSERT_TRUE(applySpaceMouseReport(buttons, 3, s));
    EXPECT_EQ(s.buttons, 2u);
    const std::uint8_t battery[2] = { 0x17, 80 };
    EXPECT_FALSE(applySpaceMouseReport(battery, 2, s));
    EXPECT_TRUE(isSpaceMouse(0x046d, 0xc626));
    EXPECT_TRUE(isSpaceMouse(0x256f, 0xc635));
    EXPECT_FALSE(isSpaceMouse(0x256f, 0xc652)); // a receiver's mouse
    EXPECT_FALSE(isSpaceMouse(0x046d, 0xc077)); // an ordinary mouse
}

// This machine has no hidraw: the enumeration is empty, and the HID devices say what is missing.
TEST(HidDevices, NothingAttachedIsSaidWithoutACrash)
{
    std::string error;
    EXPECT_TRUE(enumerateHidDevices(kP5VendorId, kP5ProductId, &error).empty());
    auto glove = makeDevice("p5", error);
    std::vector<std::string> messages;
    std::mutex m;
    glove->open({}, [&](DeviceStatus, const std::string &message) {
        const std::lock_guard lock(m);
        messages.push_back(message);
    });
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    EXPECT_EQ(glove->status(), DeviceStatus::Connecting);
    EXPECT_EQ(glove->message(), "P5 glove: no USB device 0d7f:0100 attached");
    glove->close();
    EXPECT_EQ(glove->status(), DeviceStatus::Closed);
}

TEST(Recording, RoundTripAndErrors)
{
    DeviceRecording r;
    r.kind = DeviceKind::Glove;
    r.spec = "cyberglove:/dev/ttyUSB0";
    r.name = "CyberGlove (18 sensors) on /dev/ttyUSB0";
    r.channels = { "a", "b" };
    r.samples = { { 0.0, { 1, 2.5 }, 0, 1 }, { 0.25, { 3, -1e-7 }, 6, 2 } };
    const fs::path file = scratch("glove.gwrec");
    saveRecording(r, file);
    const DeviceRecording back = loadRecording(file);
    EXPECT_EQ(back.kind, r.kind);
    EXPECT_EQ(back.name, r.name);
    EXPECT_EQ(back.channels, r.channels);
    EXPECT_EQ(back.samples, r.samples);
    EXPECT_DOUBLE_EQ(back.duration(), 0.25);

    const std::string head = "graspwright-device-recording 1\nkind glove\nchannels a b\nsamples\n";
    writeText(file, head + "0 1 0 1 2\n0.5 1 0 1\n");
    EXPECT_EQ(loadError(file), file.string() + ":6:1: a sample has 1 values, the recording 2 channels");
    writeText(file, head + "1 1 0 1 2\n0.5 1 0 1 2\n");
    EXPECT_EQ(loadError(file), file.string() + ":6:1: the samples' times must not decrease");
    writeText(file, head + "0 1 0 nan 2\n");
    EXPECT_EQ(loadError(file), file.string() + ":5:1: a sample's values must be numbers");
    writeText(file, "graspwright-device-recording 1\nkind wand\n");
    EXPECT_EQ(loadError(file), file.string() + ":2:1: unknown device kind 'wand' (six-dof, tracker or glove)");
    writeText(file, "hello\n");
    EXPECT_EQ(loadError(file),
        file.string() + ":1:1: not a device recording (its first line must be \"graspwright-device-recording 1\")");
}

TEST(Recording, AReplayPlaysAtItsTimesThenFinishes)
{
    DeviceRecording r;
    r.kind = DeviceKind::Tracker;
    r.name = "Polhemus LIBERTY on /dev/ttyS0";
    r.channels = { "x", "y", "z", "qw", "qx", "qy", "qz" };
    for (int i = 0; i < 5; ++i)
        r.samples.push_back({ 0.05 * i, { 0.01 * i, 0, 0, 1, 0, 0, 0 }, 0, 1 });
    const fs::path file = scratch("tracker.gwrec");
    saveRecording(r, file);
    ReplayDevice replay("replay:" + file.string(), file);
    EXPECT_EQ(replay.name(), "replay of Polhemus LIBERTY on /dev/ttyS0 (tracker.gwrec)");
    EXPECT_EQ(replay.kind(), DeviceKind::Tracker);
    std::mutex m;
    std::vector<std::pair<double, DeviceSample>> got;
    const auto start = std::chrono::steady_clock::now();
    replay.open(
        [&](const DeviceSample &s) {
            const std::lock_guard lock(m);
            got.emplace_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), s);
        },
        {});
    for (int i = 0; i < 200 && replay.status() != DeviceStatus::Finished; ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    EXPECT_EQ(replay.status(), DeviceStatus::Finished);
    EXPECT_EQ(replay.message(), "end of the recording (5 samples, 0.2 s)");
    replay.close();
    ASSERT_EQ(got.size(), 5u);
    for (std::size_t i = 0; i < got.size(); ++i) {
        EXPECT_EQ(got[i].second, replay.recording().samples[i]);
        EXPECT_NEAR(got[i].second.values[0], 0.01 * double(i), 1e-9);
        EXPECT_GE(got[i].first, got[i].second.time - 1e-3); // never early
    }
}

TEST(GloveCalibration, BendsCouplingAndProfiles)
{
    GloveCalibration c
        = defaultGloveCalibration({ "s0", "s1" }, 50, 200, { "j0", "j1", "j2" }, { 0, 0, -1 }, { 1, 2, 1 });
    EXPECT_EQ(c.problem(), "");
    EXPECT_EQ(c.sensorToJoint, (Eigen::MatrixXd(3, 2) << 1, 0, 0, 1, 0, 1).finished()); // round(j * 2 / 3)
    c.sensorToJoint.row(2) << 0.5, 0.5; // a synergy: j2 follows both sensors
    DeviceSample s;
    s.values = { 125, 250 }; // half bent, past the fist
    EXPECT_TRUE(c.bends(s).isApprox(Eigen::Vector2d(0.5, 1.0)));
    EXPECT_TRUE(c.jointValues(s).isApprox(Eigen::Vector3d(0.5, 2.0, 0.5)));
    c.hand = "dexter";
    c.user = "supervisor one";
    const fs::path file = scratch("dexter.gwglove");
    saveGloveCalibration(c, file);
    const GloveCalibration back = loadGloveCalibration(file);
    EXPECT_EQ(back.user, "supervisor one");
    EXPECT_EQ(back.sensorToJoint, c.sensorToJoint);
    EXPECT_EQ(back.open, c.open);
    writeText(file, "graspwright-glove-calibration 1\nsensor s0 50 200\njoint j0 0 1 1 1\n");
    try {
        loadGloveCalibration(file);
        FAIL();
    } catch (const gw::model::LoadError &e) {
        EXPECT_EQ(std::string(e.what()), file.string() + ":3:1: joint j0 has 2 weights for 1 sensors");
    }
}

TEST(TrackerClutch, TheWristMovesByTheTrackersMotionSinceEngaged)
{
    TrackerClutch clutch;
    Eigen::Isometry3d wrist = Eigen::Isometry3d::Identity();
    wrist.translation() = Eigen::Vector3d(0.1, 0.2, 0.3);
    Eigen::Isometry3d t0 = Eigen::Isometry3d::Identity();
    t0.translation() = Eigen::Vector3d(5, 5, 5); // the supervisor's hand starts anywhere
    clutch.setReference(Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix());
    clutch.engage(t0, wrist);
    Eigen::Isometry3d t1 = t0;
    t1.translation() += Eigen::Vector3d(0.01, 0, 0);
    t1.linear() = Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX()).toRotationMatrix();
    const Eigen::Isometry3d w = clutch.wrist(t1);
    EXPECT_TRUE(w.translation().isApprox(Eigen::Vector3d(0.1, 0.21, 0.3), 1e-12)); // tracker x is world y
    EXPECT_TRUE(Eigen::AngleAxisd(w.linear()).axis().isApprox(Eigen::Vector3d::UnitY(), 1e-9));
    clutch.release();
    EXPECT_TRUE(clutch.wrist(t1).isApprox(wrist));
    EXPECT_EQ(shapedSixDof({ 1, -30, 5, 2, 0, 40 }, 4, false), (std::vector<double>{ 0, -30, 5, 0, 0, 40 }));
    EXPECT_EQ(shapedSixDof({ 1, -30, 5, 2, 0, 40 }, 4, true), (std::vector<double>{ 0, 0, 0, 0, 0, 40 }));
}
