// The 3D viewport with the bundled scene: it draws the hand, and the mouse moves the camera. Built
// twice: on Qt's offscreen platform (headless EGL backend) and under X (QOpenGLWidget backend).
#include "widgets/viewport/viewport.h"

#include "model/bodies/world.h"
#include "scene/scene_view.h"

#include <QApplication>
#include <QSurfaceFormat>
#include <QTest>
#include <QWindow>
#include <cstdio>

using gw::scene::SceneView;
using gw::widgets::Viewport;

class TestViewport : public QObject {
    Q_OBJECT

private:
    gw::model::World m_world;

    /// Pixels that differ clearly from the top-left corner (the background).
    static double foregroundFraction(const QImage &image)
    {
        const QColor background = image.pixelColor(0, 0);
        int count = 0;
        for (int y = 0; y < image.height(); y += 2)
            for (int x = 0; x < image.width(); x += 2) {
                const QColor c = image.pixelColor(x, y);
                if (qAbs(c.red() - background.red()) + qAbs(c.green() - background.green())
                        + qAbs(c.blue() - background.blue())
                    > 60)
                    ++count;
            }
        return double(count) / ((image.width() / 2) * (image.height() / 2));
    }

    void populate(Viewport &viewport, bool withHand)
    {
        if (withHand)
            viewport.view().addBody(m_world.hand->model, m_world.hand->state, SceneView::Role::Hand);
        for (const auto &o : m_world.objects)
            viewport.view().addBody(o.model, o.state, SceneView::Role::Object);
        viewport.view().viewAll();
    }

private slots:
    void initTestCase()
    {
        const std::string file = std::string(GW_RESOURCES) + "/samples/pen_grasp.gwworld.xml";
        m_world = gw::model::instantiateWorld(gw::model::readWorld(file), file);
    }

    void backendFitsThePlatform()
    {
        Viewport viewport;
        const bool offscreen = QGuiApplication::platformName() == "offscreen";
        QCOMPARE(viewport.backend(), offscreen ? Viewport::Backend::Headless : Viewport::Backend::OpenGLWindow);
        QCOMPARE(viewport.renderError(), QString());
    }

    void drawsTheHand()
    {
        Viewport viewport;
        viewport.resize(400, 300);
        populate(viewport, true);
        viewport.show();
        QVERIFY(QTest::qWaitForWindowExposed(&viewport));
        const QImage withHand = viewport.renderImage();
        QCOMPARE(withHand.size(), QSize(400, 300) * viewport.devicePixelRatio());
        QVERIFY(viewport.frameCount() >= 1);

        Viewport empty;
        empty.resize(400, 300);
        populate(empty, false);
        Eigen::Vector3d eye, centre, up;
        viewport.view().cameraLookAt(eye, centre, up);
        empty.view().lookAt(eye, centre, up);
        empty.show();
        QVERIFY(QTest::qWaitForWindowExposed(&empty));
        const QImage without = empty.renderImage();
        // The hand fills a good part of the view framed on it; the pen alone is a thin line.
        QVERIFY2(foregroundFraction(withHand) > 0.15, qPrintable(QString::number(foregroundFraction(withHand))));
        QVERIFY(foregroundFraction(withHand) > foregroundFraction(without) + 0.1);
    }

    void redrawsCoalesceIntoOneFrame()
    {
        Viewport viewport;
        viewport.resize(320, 240);
        populate(viewport, true);
        viewport.show();
        QVERIFY(QTest::qWaitForWindowExposed(&viewport));
        QTRY_VERIFY(viewport.frameCount() >= 1); // the first exposure draws
        QTest::qWait(100);
        const int before = viewport.frameCount();
        // Five scene changes before the event loop runs again (a slider and its mimic joints, the
        // overlays...) make one frame, not five.
        for (int i = 0; i < 5; ++i)
            viewport.redraw();
        QTRY_COMPARE(viewport.frameCount(), before + 1);
        QTest::qWait(100);
        QCOMPARE(viewport.frameCount(), before + 1);
    }

    void mouseOrbitsAndWheelZooms()
    {
        Viewport viewport;
        viewport.resize(400, 300);
        populate(viewport, true);
        viewport.show();
        QVERIFY(QTest::qWaitForWindowExposed(&viewport));
        viewport.renderImage();
        Eigen::Vector3d eye0, centre0, up0;
        viewport.view().cameraLookAt(eye0, centre0, up0);

        // Input goes to the surface widget, or to the native GL window when there is one.
        QObject *surface = viewport.findChild<QWidget *>("ViewportSurface");
        if (QWindow *window = viewport.nativeWindow())
            surface = window;
        QVERIFY(surface);
        auto press = [&](QPoint p) {
            if (auto *w = qobject_cast<QWindow *>(surface))
                QTest::mousePress(w, Qt::LeftButton, {}, p);
            else
                QTest::mousePress(static_cast<QWidget *>(surface), Qt::LeftButton, {}, p);
        };
        auto move = [&](QPoint p) {
            if (auto *w = qobject_cast<QWindow *>(surface))
                QTest::mouseMove(w, p);
            else
                QTest::mouseMove(static_cast<QWidget *>(surface), p);
        };
        auto release = [&](QPoint p) {
            if (auto *w = qobject_cast<QWindow *>(surface))
                QTest::mouseRelease(w, Qt::LeftButton, {}, p);
            else
                QTest::mouseRelease(static_cast<QWidget *>(surface), Qt::LeftButton, {}, p);
        };
        press(QPoint(200, 150));
        for (int i = 1; i <= 10; ++i) {
            move(QPoint(200 + 8 * i, 150));
            viewport.renderImage(); // each frame takes the events queued since the last
        }
        release(QPoint(280, 150));
        viewport.renderImage();
        Eigen::Vector3d eye1, centre1, up1;
        viewport.view().cameraLookAt(eye1, centre1, up1);
        QVERIFY2((eye1 - eye0).norm() > 0.01, "a left drag orbits the camera");
        QVERIFY(((eye1 - centre1).norm() - (eye0 - centre0).norm()) < 1e-6); // orbiting keeps the distance

        QWheelEvent wheel(QPointF(200, 150), QPointF(200, 150), QPoint(), QPoint(0, 120), Qt::NoButton, Qt::NoModifier,
            Qt::NoScrollPhase, false);
        QApplication::sendEvent(surface, &wheel);
        viewport.renderImage();
        Eigen::Vector3d eye2, centre2, up2;
        viewport.view().cameraLookAt(eye2, centre2, up2);
        QVERIFY2((eye2 - centre2).norm() < (eye1 - centre1).norm(), "the wheel zooms in");
    }
};

int main(int argc, char **argv)
{
    if (qgetenv("QT_QPA_PLATFORM") == "xcb" && qEnvironmentVariableIsEmpty("DISPLAY")) {
        std::fprintf(stderr, "SKIP: no X server for the on-screen viewport; run the tests under xvfb-run\n");
        return 77;
    }
    QSurfaceFormat::setDefaultFormat(Viewport::requiredSurfaceFormat());
    QApplication app(argc, argv);
    TestViewport test;
    return QTest::qExec(&test, argc, argv);
}

#include "test_viewport.moc"
