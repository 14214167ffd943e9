// The real main window with the Allegro hand and a YCB object at 1280x800: frames per second while
// orbiting with the mouse, and the time from a slider move and from a fingertip handle move (IK) to
// the finished frame. All viewport backends in one process: the native GL window (the default on X)
// and the QOpenGLWidget (both need X: run under xvfb-run), and the headless EGL renderer; the ratio
// is headless time over on-screen time.
#include "editing/document.h"
#include "sim/physics/allocator.h"
#include "window/main_window.h"

#include "scene/scene_view.h"
#include "widgets/panels/joint_panel.h"
#include "widgets/viewport/viewport.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QMouseEvent>
#include <QSettings>
#include <QSlider>
#include <QTemporaryDir>
#include <QTimer>
#include <QWindow>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>

using namespace gw;
namespace fs = std::filesystem;

namespace {

struct Figures {
    double orbitFps = 0, frameMs = 0, sliderMs = 0, handleMs = 0;
    double sliderEditMs = 0, handleEditMs = 0; // of those, the edit before the frame is asked for
};

double median(std::vector<double> v)
{
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
}

void send(QWidget *w, QEvent::Type type, QPointF p, Qt::MouseButton button, Qt::MouseButtons buttons)
{
    QMouseEvent e(type, p, w->mapToGlobal(p), button, buttons, Qt::NoModifier);
    QApplication::sendEvent(w, &e);
}

/// Lets the event loop run until the viewport has drawn one more frame than `before`.
void waitForFrame(widgets::Viewport *viewport, QWidget *surface, int before)
{
    surface->update();
    // Block in the event loop as the application does: a spinning wait would take a core from
    // llvmpipe's rasterising threads.
    QEventLoop loop;
    QObject::connect(viewport, &widgets::Viewport::frameRendered, &loop, &QEventLoop::quit);
    QTimer::singleShot(2000, &loop, &QEventLoop::quit);
    if (viewport->frameCount() <= before)
        loop.exec();
}

Figures measure(widgets::Viewport::Backend backend, const QString &hand, const QString &object, int frames)
{
    QTemporaryDir dir;
    QSettings settings(dir.filePath("s.ini"), QSettings::IniFormat);
    app::Document document{ model::PackagePath{} };
    app::MainWindow window(&document, &settings, false, nullptr, static_cast<int>(backend));
    window.resize(1280, 800);
    window.show();
    QString error;
    if (!document.open(hand, &error) || !document.addObject(object, &error)) {
        std::fprintf(stderr, "%s\n", qPrintable(error));
        std::exit(1);
    }
    widgets::Viewport *viewport = window.viewport();
    QWidget *surface = viewport->findChild<QWidget *>("ViewportSurface");
    QElapsedTimer wait;
    wait.start();
    while ((!window.windowHandle() || !window.windowHandle()->isExposed()) && wait.elapsed() < 5000)
        QApplication::processEvents(QEventLoop::AllEvents, 20);
    QApplication::processEvents();
    surface->repaint();

    // Orbit: a left drag across the view, one frame drawn per mouse move.
    Figures f;
    const QPointF centre(surface->width() / 2.0, surface->height() / 2.0);
    send(surface, QEvent::MouseButtonPress, centre, Qt::LeftButton, Qt::LeftButton);
    const int before = viewport->frameCount();
    QElapsedTimer timer;
    timer.start();
    for (int i = 1; i <= frames; ++i) {
        const int now = viewport->frameCount();
        send(surface, QEvent::MouseMove, centre + QPointF(3.0 * (i % 100) - 150, 0), Qt::NoButton, Qt::LeftButton);
        waitForFrame(viewport, surface, now);
    }
    const double seconds = timer.nsecsElapsed() / 1e9;
    send(surface, QEvent::MouseButtonRelease, centre, Qt::LeftButton, Qt::NoButton);
    const int drawn = viewport->frameCount() - before;
    f.orbitFps = drawn / seconds;
    f.frameMs = 1000.0 * seconds / std::max(1, drawn);

    // Slider: from the value change to the finished frame.
    QSlider *slider = window.jointPanel()->slider(1);
    std::vector<double> latencies, edits; // to the finished frame; in the edit itself (IK, panels)
    for (int i = 0; i < frames / 2; ++i) {
        timer.restart();
        const int now = viewport->frameCount();
        slider->setValue(slider->minimum() + (i * 37) % (slider->maximum() - slider->minimum()));
        edits.push_back(timer.nsecsElapsed() / 1e6);
        waitForFrame(viewport, surface, now);
        latencies.push_back(timer.nsecsElapsed() / 1e6);
    }
    f.sliderMs = median(latencies);
    f.sliderEditMs = median(edits);
    edits.clear();

    // Fingertip handle: a left drag on the first finger's handle, IK every move, to the finished
    // frame.
    window.jointPanel()->slider(1)->setValue(0);
    waitForFrame(viewport, surface, viewport->frameCount());
    const Eigen::Vector3d tip = document.fingertip(0);
    const Eigen::Vector3d pixel = viewport->view().projectToWindow(tip);
    const qreal ratio = surface->devicePixelRatioF();
    const QPointF start(pixel.x() / ratio, pixel.y() / ratio);
    if (viewport->view().handleAt(pixel.x(), pixel.y()) != 0) {
        std::fprintf(stderr, "no fingertip handle under (%.0f, %.0f)\n", start.x(), start.y());
        std::exit(1);
    }
    send(surface, QEvent::MouseButtonPress, start, Qt::LeftButton, Qt::LeftButton);
    latencies.clear();
    for (int i = 1; i <= frames / 2; ++i) {
        timer.restart();
        const int now = viewport->frameCount();
        // back and forth over 20 pixels, so that the target stays near the reachable set
        const double step = (i % 40) < 20 ? i % 20 : 20 - i % 20;
        send(surface, QEvent::MouseMove, start + QPointF(step, -0.5 * step), Qt::NoButton, Qt::LeftButton);
        edits.push_back(timer.nsecsElapsed() / 1e6);
        waitForFrame(viewport, surface, now);
        latencies.push_back(timer.nsecsElapsed() / 1e6);
    }
    send(surface, QEvent::MouseButtonRelease, start, Qt::LeftButton, Qt::NoButton);
    f.handleMs = median(latencies);
    f.handleEditMs = median(edits);
    if ((document.fingertip(0) - tip).norm() < 1e-4) {
        std::fprintf(stderr, "the fingertip did not follow its handle\n");
        std::exit(1);
    }
    return f;
}

void report(const char *backend, const Figures &f)
{
    std::printf("%s orbit %6.1f fps (%5.2f ms a frame), slider to frame %5.2f ms (edit %4.2f), "
                "handle drag to "
                "frame %5.2f ms (edit %4.2f)\n",
        backend, f.orbitFps, f.frameMs, f.sliderMs, f.sliderEditMs, f.handleMs, f.handleEditMs);
}

} // namespace

int main(int argc, char **argv)
{
    gw::sim::tuneAllocatorForSolvers(); // as the application does at start (sim/physics/allocator.h)
    bool quick = false;
    std::string only; // --only headless|widget|window: one backend, for a profiler
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--quick") == 0)
            quick = true;
        else if (std::strcmp(argv[i], "--only") == 0 && i + 1 < argc)
            only = argv[++i];
    }
    QSurfaceFormat::setDefaultFormat(widgets::Viewport::requiredSurfaceFormat());
    QApplication application(argc, argv);
    const bool onScreen = QGuiApplication::platformName() == "xcb";
    const fs::path shared = fs::path(GW_SHARED_DATA);
    fs::path hand = shared / "hands/allegro_hand/allegro_hand_description/allegro_hand_description_right.urdf";
    fs::path object = shared / "objects/tomato_soup_can_ycb005/model.urdf";
    if (!fs::exists(hand) || !fs::exists(object)) {
        hand = fs::path(GW_RESOURCES) / "hands/dexter/dexter.urdf";
        object = fs::path(GW_RESOURCES) / "objects/golf_ball/golf_ball.gwobject.xml";
    }
    const int frames = quick ? 10 : 300;
    std::printf("%s + %s at 1280x800, %d orbit frames\n", hand.filename().c_str(),
        object.parent_path().filename().c_str(), frames);
    const QString handPath = QString::fromStdString(hand.string());
    const QString objectPath = QString::fromStdString(object.string());
    auto wanted = [&](const char *name) { return only.empty() || only == name; };
    Figures headless, screen, window;
    if (wanted("headless")) {
        headless = measure(widgets::Viewport::Backend::Headless, handPath, objectPath, frames);
        report("headless (EGL, llvmpipe):  ", headless);
    }
    if (!onScreen) {
        std::printf("on-screen: skipped (no X server; run under xvfb-run)\n");
        return 0;
    }
    if (wanted("widget")) {
        screen = measure(widgets::Viewport::Backend::OpenGLWidget, handPath, objectPath, frames);
        report("on screen (QOpenGLWidget): ", screen);
    }
    if (wanted("window")) {
        window = measure(widgets::Viewport::Backend::OpenGLWindow, handPath, objectPath, frames);
        report("on screen (native window): ", window);
    }
    if (only.empty())
        std::printf("ratio headless / on-screen frame time: %.2f (widget), %.2f (window)\n",
            headless.frameMs / screen.frameMs, headless.frameMs / window.frameMs);
    return 0;
}
