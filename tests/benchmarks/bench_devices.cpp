// Input devices in the application: latency from a sample arriving on its device's thread to the
// document (and so the 3D scene) showing it or a newer one (from the oldest sample waiting), and an emulated Polhemus
// LIBERTY streaming at 240 Hz for a minute with the clutch held, watching the queue for a growing backlog. The
// baseline, run in the same process on the same stream, is a GUI that polls the newest sample on a 60 Hz timer.
//
//   QT_QPA_PLATFORM=offscreen build/tests/benchmarks/bench_devices            (60 s each)
//   QT_QPA_PLATFORM=offscreen build/tests/benchmarks/bench_devices --quick    (3 s: what ctest runs)
#include "editing/document.h"
#include "input/device_manager.h"
#include "widgets/viewport/viewport.h"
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

struct Run {
    long sent = 0, received = 0;
    int steps = 0;
    std::vector<std::size_t> backlog;
    Stats queued, polled;
    std::size_t applied = 0, polls = 0;
    int frames = 0;
};

/// Graspwright's queue, then the polling baseline, on the same tracker for `seconds` each.
Run measure(app::MainWindow &window, test::PolhemusEmulator &tracker, double seconds)
{
    Run out;
    app::Document &document = *window.document();
    app::DeviceManager devices(&document);
    const QString spec = QString::fromStdString("polhemus:" + tracker.path());
    QString error;
    if (!devices.connectDevice(spec, &error)) {
        std::fprintf(stderr, "%s\n", qPrintable(error));
        std::exit(1);
    }
    while (devices.device(spec)->status != devices::DeviceStatus::Connected)
        QApplication::processEvents(QEventLoop::AllEvents, 10);
    devices.setClutch(spec, true);
    const int steps = document.undoStack()->count();
    const int frames = window.viewport()->frameCount();
    const long sentBefore = tracker.records();
    out.backlog = run(seconds, [&] { return devices.backlog(); });
    out.sent = tracker.records() - sentBefore;
    out.frames = window.viewport()->frameCount() - frames;
    out.queued = stats(devices.latencies());
    out.applied = devices.latencies().size();
    out.received = devices.device(spec)->samples;
    out.steps = document.undoStack()->count() - steps;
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
    out.polled = stats(polled);
    out.polls = polled.size();
    return out;
}

void report(const char *what, const Run &r, double seconds)
{
    std::printf("\n%s: records sent %ld, received %ld (%.1f Hz), applied %zu times, %d frames drawn, undo steps %d "
                "(one clutch press)\n",
        what, r.sent, r.received, r.received / seconds, r.applied, r.frames, r.steps);
    std::printf("  backlog once a second:");
    for (std::size_t b : r.backlog)
        std::printf(" %zu", b);
    const std::size_t most = r.backlog.empty() ? 0 : *std::max_element(r.backlog.begin(), r.backlog.end());
    const bool growing
        = r.backlog.size() >= 4 && r.backlog.back() > 2 * *std::min_element(r.backlog.begin(), r.backlog.end()) + 4;
    std::printf("\n  max %zu, last %zu: %s\n", most, r.backlog.empty() ? 0 : r.backlog.back(),
        growing ? "GROWING" : "not growing");
    std::printf("  latency, queued (Graspwright):     median %6.2f ms, p95 %6.2f ms, max %6.2f ms\n",
        r.queued.median * 1e3, r.queued.p95 * 1e3, r.queued.max * 1e3);
    std::printf("  latency, polled at 60 Hz (baseline): median %6.2f ms, p95 %6.2f ms, max %6.2f ms (%zu polls)\n",
        r.polled.median * 1e3, r.polled.p95 * 1e3, r.polled.max * 1e3, r.polls);
    if (r.queued.median > 0)
        std::printf("  the baseline's median is %.1fx Graspwright's\n", r.polled.median / r.queued.median);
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

    std::printf("Polhemus LIBERTY emulated at 240 Hz, %.0f s a run, the clutch held, the wrist of the pen sample "
                "driven\n",
        seconds);
    const Run drawn = measure(window, tracker, seconds);
    report("the 3D view drawn (1280x800, Mesa llvmpipe)", drawn, seconds);
    window.viewport()->hide();
    const Run hidden = measure(window, tracker, seconds);
    report("the 3D view hidden (the scene graph updated, not drawn)", hidden, seconds);
    return 0;
}
