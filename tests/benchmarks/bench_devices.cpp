// Input devices in the application: latency from a sample arriving on its device's thread to the
// document (and so the 3D scene) showing it or a newer one (from the oldest sample waiting), and an emulated Polhemus
// LIBERTY streaming at 240 Hz for a minute with the clutch held, watching the queue for a growing backlog. The
// baseline, run in the same process on the same stream, is a GUI that polls the newest sample on a 60 Hz timer.
//
//   QT_QPA_PLATFORM=offscreen build/tests/benchmarks/bench_devices            (60 s each)
//   QT_QPA_PLATFORM=offscreen build/tests/benchmarks/bench_devices --quick    (3 s: what ctest runs)
#include "editing/document.h"
#include "input/device_manager.h"
#include "window/main_window.h"

#include "devices/device_factory.h"

#include "device_emulators.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QSettings>
#include <QTemporaryDir>
#include <QTimer>
#include <QUndoStack>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <mutex>

using namespace gw;
using Clock = std::chrono::steady_clock;

namespace {

struct Stats {
    double median = 0, p95 = 0, max = 0;
};

Stats stats(std::vector<double> v)
{
    Stats s;
    if (v.empty())
        return s;
    std::sort(v.begin(), v.end());
    s.median = v[v.size() / 2];
    s.p95 = v[std::min(v.size() - 1, v.size() * 95 / 100)];
    s.max = v.back();
    return s;
}

/// Runs the event loop for `seconds`, sampling the backlog once a second.
std::vector<std::size_t> run(double seconds, const std::function<std::size_t()> &backlog)
{
    std::vector<std::size_t> samples;
    QEventLoop loop;
    QTimer second;
    QObject::connect(&second, &QTimer::timeout, [&] { samples.push_back(backlog()); });
    second.start(1000);
    QTimer::singleShot(int(seconds * 1000), &loop, &QEventLoop::quit);
    loop.exec();
    return samples;
}

} // namespace

int main(int argc, char **argv)
{
    const bool quick = argc > 1 && !std::strcmp(argv[1], "--quick");
    const double seconds = quick ? 3.0 : 60.0;
    qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication application(argc, argv);
    QTemporaryDir dir;
    QSettings settings(dir.filePath("s.ini"), QSettings::IniFormat);
    app::Document document{ model::PackagePath{} };
    app::MainWindow window(&document, &settings, false);
    window.show();
    if (!window.openFile(QStringLiteral(GW_RESOURCES "/samples/pen_grasp.gwworld.xml")))
        return 1;

    test::PolhemusEmulator tracker(true, 240.0, 1);
    // The supervisor's hand circles 5 cm about where it started.
    QTimer motion;
    QElapsedTimer clock;
    clock.start();
    QObject::connect(&motion, &QTimer::timeout, [&] {
        const double t = clock.elapsed() / 1000.0;
        tracker.setPose(1, { float(5 * std::cos(t)), float(5 * std::sin(t)), 0.f }, { 1.f, 0.f, 0.f, 0.f });
    });
    motion.start(2);

    // Graspwright: each sample queued to the GUI thread, applied as it arrives.
    app::DeviceManager &devices = *window.devices();
    const QString spec = QString::fromStdString("polhemus:" + tracker.path());
    QString error;
    if (!devices.connectDevice(spec, &error)) {
        std::fprintf(stderr, "%s\n", qPrintable(error));
        return 1;
    }
    while (devices.device(spec)->status != devices::DeviceStatus::Connected)
        QApplication::processEvents(QEventLoop::AllEvents, 10);
    devices.setClutch(spec, true);
    const long sentBefore = tracker.records();
    const std::vector<std::size_t> backlog = run(seconds, [&] { return devices.backlog(); });
    const long sent = tracker.records() - sentBefore;
    const Stats queued = stats(devices.latencies());
    const long received = devices.device(spec)->samples;
    const int steps = document.undoStack()->count();
    devices.disconnectDevice(spec);

    // The baseline: the newest sample polled by a 60 Hz timer on the GUI thread.
    std::mutex m;
    devices::DeviceSample newest;
    Clock::time_point arrived;
    bool fresh = false;
    std::string why;
    auto device = devices::makeDevice("polhemus:" + tracker.path(), why);
    device->open(
        [&](const devices::DeviceSample &s) {
            const std::lock_guard lock(m);
            newest = s;
            if (!fresh) // the oldest sample the scene has not shown yet
                arrived = Clock::now();
            fresh = true;
        },
        {});
    std::vector<double> polled;
    devices::TrackerClutch clutch;
    QTimer poll;
    QObject::connect(&poll, &QTimer::timeout, [&] {
        devices::DeviceSample s;
        Clock::time_point at;
        {
            const std::lock_guard lock(m);
            if (!fresh)
                return;
            s = newest;
            at = arrived;
            fresh = false;
        }
        const Eigen::Isometry3d pose = devices::trackerPose(s);
        if (!clutch.engaged())
            clutch.engage(pose, document.wristPose());
        document.setWristPose(clutch.wrist(pose), 77);
        polled.push_back(std::chrono::duration<double>(Clock::now() - at).count());
    });
    poll.start(16);
    run(seconds, [] { return std::size_t(0); });
    device->close();
    const Stats baseline = stats(polled);

    std::printf(
        "Polhemus LIBERTY emulated at 240 Hz, %.0f s, the clutch held, the wrist driven (pen sample)\n", seconds);
    std::printf("records sent %ld, received %ld (%.1f Hz), undo steps %d (one clutch press)\n", sent, received,
        received / seconds, steps);
    std::printf("backlog once a second (samples waiting for the GUI thread):");
    for (std::size_t b : backlog)
        std::printf(" %zu", b);
    std::printf("\n  max %zu, last %zu: %s\n", backlog.empty() ? 0 : *std::max_element(backlog.begin(), backlog.end()),
        backlog.empty() ? 0 : backlog.back(),
        !backlog.empty() && backlog.back() <= 2 * *std::min_element(backlog.begin(), backlog.end()) + 4 ? "not growing"
                                                                                                        : "GROWING");
    std::printf("latency, arrival to scene updated: queued (Graspwright) median %.2f ms, p95 %.2f ms, max %.2f ms "
                "(%zu samples)\n",
        queued.median * 1e3, queued.p95 * 1e3, queued.max * 1e3, devices.latencies().size());
    std::printf(
        "                                   polled at 60 Hz (baseline) median %.2f ms, p95 %.2f ms, max %.2f ms "
        "(%zu samples)\n",
        baseline.median * 1e3, baseline.p95 * 1e3, baseline.max * 1e3, polled.size());
    if (queued.median > 0)
        std::printf("the baseline's median latency is %.1fx Graspwright's\n", baseline.median / queued.median);
    return 0;
}
