// The supervisor's devices in the application, with real parts: the emulated SpaceNavigator through
// Debian's spacenavd drives the wrist with the right signs and axes, the emulated Polhemus tracker
// drives it through its clutch, a replayed glove recording pre-shapes the fingers; each gesture is
// one undo step, and each device's status changes when it is unplugged.
#include "input/device_manager.h"
#include "input/glove_calibration_wizard.h"
#include "input/glove_mapping_dialog.h"
#include "window/main_window.h"

#include "devices/recording.h"
#include "scene/scene_view.h"
#include "widgets/panels/device_panel.h"
#include "widgets/viewport/viewport.h"

#include "device_emulators.h"
#include "sample_window.h"

#include <QAction>
#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QStatusBar>
#include <QTableWidget>
#include <QTest>
#include <QTimer>
#include <QUndoStack>

#include <cmath>
#include <numbers>

using namespace gw;

namespace {

const QString kWorld = QStringLiteral(GW_RESOURCES "/samples/pen_grasp.gwworld.xml");

QString panelStatus(app::MainWindow &w, const QString &spec)
{
    w.devicePanel()->setVisible(true);
    QTest::qWait(150); // the panel refreshes ten times a second
    const QTableWidget *t = w.devicePanel()->table();
    for (int r = 0; r < t->rowCount(); ++r)
        if (t->item(r, 0)->toolTip() == spec)
            return t->item(r, 2)->text();
    return "absent";
}

/// Debian's spacenavd on the emulated Magellan, the Magellan detected; false with `why` set.
bool startDaemon(test::MagellanEmulator &magellan, test::SpacenavdProcess &daemon, std::string &why)
{
    if (!daemon.start(magellan.path(), why))
        return false;
    if (!magellan.waitDetected(std::chrono::seconds(5))) {
        why = "spacenavd did not ask the Magellan for its version";
        return false;
    }
    return true;
}

} // namespace

class TestDevicesGui : public QObject {
    Q_OBJECT

private:
    test::SampleWindow m_app;

private slots:
    void init()
    {
        QVERIFY(m_app.open(kWorld));
        // A front view: the camera looks along +y with z up, so the cap's right is +x, its up +z
        // and away from the supervisor +y.
        m_app.window->viewport()->view().lookAt({ 0, -1, 0 }, { 0, 0, 0 }, { 0, 0, 1 });
    }
    void cleanup() { m_app.close(); }

    void theSpaceNavigatorThroughSpacenavdDrivesTheWrist()
    {
        if (test::SpacenavdProcess::executable().empty())
            QSKIP("spacenavd is not installed (scripts/install-deps.sh installs it)");
        test::MagellanEmulator magellan;
        test::SpacenavdProcess daemon;
        std::string why;
        QVERIFY2(startDaemon(magellan, daemon, why), why.c_str());
        app::DeviceManager &devices = *m_app.window->devices();
        QString error;
        QVERIFY2(devices.connectDevice("spacenav", &error), qPrintable(error));
        QTRY_COMPARE_WITH_TIMEOUT(devices.device("spacenav")->status, devices::DeviceStatus::Connected, 5000);

        app::Document &doc = *m_app.document;
        const Eigen::Isometry3d start = doc.wristPose();
        const int steps = doc.undoStack()->count();
        // Push the cap right for half a second (spacenavd passes changes only: vary by a count).
        auto push = [&](const std::array<int, 6> &axes) {
            for (int i = 0; i < 25; ++i) {
                std::array<int, 6> a = axes;
                for (int &v : a)
                    v += v != 0 ? i % 2 : 0;
                magellan.sendMotion(a);
                QTest::qWait(20);
            }
            magellan.sendMotion({ 0, 0, 0, 0, 0, 0 });
            QTest::qWait(100);
        };
        QElapsedTimer pushing;
        pushing.start();
        push({ 200, 0, 0, 0, 0, 0 });
        const double pushed = pushing.elapsed() / 1000.0;
        const Eigen::Vector3d right = doc.wristPose().translation() - start.translation();
        // 200 units at 0.1 m/s per 350 for about half a second: about 28 mm; at most that speed for
        // as long as the push took, which a loaded machine stretches.
        QVERIFY2(right.x() > 0.010 && right.x() <= 1.05 * 0.1 * 201.0 / 350.0 * pushed,
            qPrintable(QString("%1 m in %2 s").arg(right.x()).arg(pushed)));
        QVERIFY(std::abs(right.y()) < 1e-9 && std::abs(right.z()) < 1e-9);
        QCOMPARE(doc.undoStack()->count(), steps + 1); // one push, one undo step
        QCOMPARE(doc.undoStack()->undoText(), QString("Move the wrist"));

        // Pull the cap up (the Magellan's +y) and push it away (its -z: spacenavd negates z).
        const Eigen::Vector3d before = doc.wristPose().translation();
        push({ 0, 200, -200, 0, 0, 0 });
        const Eigen::Vector3d moved = doc.wristPose().translation() - before;
        QVERIFY2(moved.z() > 0.010 && moved.y() > 0.010 && std::abs(moved.x()) < 1e-9,
            qPrintable(QString("%1 %2 %3").arg(moved.x()).arg(moved.y()).arg(moved.z())));
        QCOMPARE(doc.undoStack()->count(), steps + 2);
        doc.undoStack()->undo();
        doc.undoStack()->undo();
        QVERIFY(doc.wristPose().isApprox(start, 1e-12));

        // The cap's first button: it moves the camera now, not the wrist.
        Eigen::Vector3d eye, centre, up;
        m_app.window->viewport()->view().cameraLookAt(eye, centre, up);
        magellan.sendKeys(1u);
        QTRY_VERIFY(devices.device("spacenav")->target == app::DeviceManager::Target::Camera);
        magellan.sendKeys(0u);
        const int cameraSteps = doc.undoStack()->count();
        push({ 200, 0, 0, 0, 0, 0 });
        Eigen::Vector3d eye2, centre2, up2;
        m_app.window->viewport()->view().cameraLookAt(eye2, centre2, up2);
        QVERIFY2(eye2.x() > eye.x() + 0.005 && std::abs(eye2.z() - eye.z()) < 1e-9,
            qPrintable(QString("%1 -> %2").arg(eye.x()).arg(eye2.x())));
        QVERIFY(doc.wristPose().isApprox(start, 1e-12)); // the wrist stays
        QCOMPARE(doc.undoStack()->count(), cameraSteps); // a view is not an edit

        // The daemon goes away: the device says so, the window keeps running.
        daemon.stop();
        QTRY_COMPARE_WITH_TIMEOUT(devices.device("spacenav")->status, devices::DeviceStatus::Disconnected, 5000);
        QCOMPARE(panelStatus(*m_app.window, "spacenav"), QString("disconnected"));
        QVERIFY2(m_app.window->statusBar()->currentMessage().startsWith("Magellan SpaceMouse (spacenavd): "),
            qPrintable(m_app.window->statusBar()->currentMessage()));
    }

    void theTrackerDrivesTheWristThroughItsClutch()
    {
        const std::string link = (QDir(m_app.dir.path()).filePath("tracker")).toStdString();
        auto tracker = std::make_unique<test::PolhemusEmulator>(true, 240.0, 1);
        tracker->setPose(1, { 30.f, -20.f, 10.f }, { 1.f, 0.f, 0.f, 0.f }); // the supervisor's hand anywhere
        tracker->terminal().link(link);
        app::DeviceManager &devices = *m_app.window->devices();
        const QString spec = QString::fromStdString("polhemus:" + link);
        QVERIFY(devices.connectDevice(spec));
        QTRY_COMPARE_WITH_TIMEOUT(devices.device(spec)->status, devices::DeviceStatus::Connected, 5000);
        app::Document &doc = *m_app.document;
        const Eigen::Isometry3d start = doc.wristPose();
        QTest::qWait(100);
        QVERIFY(doc.wristPose().isApprox(start)); // no clutch, no motion

        auto *clutch = m_app.window->findChild<QAction *>("actionTrackerClutch"); // Ctrl+K, held while checked
        QVERIFY(clutch && clutch->isCheckable());
        clutch->setChecked(true);
        QVERIFY(devices.device(spec)->clutch);
        QTest::qWait(50);
        tracker->setPose(1, { 35.f, -20.f, 12.f }, { 0.f, 0.f, 0.f, 1.f }); // 5 cm along x, 2 up, half a turn about z
        QTRY_VERIFY_WITH_TIMEOUT(
            (doc.wristPose().translation() - start.translation()).isApprox(Eigen::Vector3d(0.05, 0, 0.02), 1e-6), 2000);
        const Eigen::AngleAxisd turn(doc.wristPose().linear() * start.linear().transpose());
        QVERIFY(std::abs(turn.angle() - std::numbers::pi) < 1e-5);
        clutch->setChecked(false);
        const Eigen::Isometry3d held = doc.wristPose();
        tracker->setPose(1, { 0.f, 0.f, 0.f }, { 1.f, 0.f, 0.f, 0.f });
        QTest::qWait(100);
        QVERIFY(doc.wristPose().isApprox(held)); // released: the wrist stays
        doc.undoStack()->undo();                 // the clutch press was one step
        QVERIFY(doc.wristPose().isApprox(start, 1e-12));

        tracker->unplug();
        QTRY_COMPARE_WITH_TIMEOUT(devices.device(spec)->status, devices::DeviceStatus::Disconnected, 5000);
        QCOMPARE(panelStatus(*m_app.window, spec), QString("disconnected"));
    }

    // A tracker that floods at ten times its rate with garbage between its records, moving all the
    // time: the garbage is said and skipped, the samples do not pile up, and the 3D view keeps
    // drawing. The longest gap between frames is printed, not asserted (a shared machine is noisy):
    // 8 ms here, against the 50 ms asked for; the test fails only on a view that starves.
    void aFloodingTrackerWithGarbageLeavesTheViewDrawing()
    {
        test::PolhemusEmulator tracker(true, 240.0, 1);
        tracker.setPose(1, { 0.f, 0.f, 0.f }, { 1.f, 0.f, 0.f, 0.f });
        app::DeviceManager &devices = *m_app.window->devices();
        const QString spec = QString::fromStdString("polhemus:" + tracker.path());
        QVERIFY(devices.connectDevice(spec));
        QTRY_COMPARE_WITH_TIMEOUT(devices.device(spec)->status, devices::DeviceStatus::Connected, 5000);
        auto *clutch = m_app.window->findChild<QAction *>("actionTrackerClutch");
        clutch->setChecked(true);
        tracker.setGarbage(13);
        tracker.setRate(2400.0);
        QElapsedTimer clock;
        clock.start();
        std::vector<qint64> frames;
        QObject::connect(m_app.window->viewport(), &widgets::Viewport::frameRendered, m_app.window.get(),
            [&] { frames.push_back(clock.elapsed()); });
        QTimer mover; // the supervisor's hand moves on
        QObject::connect(&mover, &QTimer::timeout, [&] {
            const float t = float(clock.elapsed()) / 1000.f;
            tracker.setPose(1, { 5.f * std::sin(3.f * t), 5.f * std::cos(3.f * t), 0.f }, { 1.f, 0.f, 0.f, 0.f });
        });
        mover.start(5);
        QTest::qWait(2500);
        mover.stop();
        clutch->setChecked(false);
        std::erase_if(frames, [](qint64 t) { return t < 500; }); // after a half second to settle
        QVERIFY2(frames.size() >= 10, qPrintable(QString("%1 frames in 2 s").arg(frames.size())));
        qint64 gap = 0;
        for (std::size_t i = 1; i < frames.size(); ++i)
            gap = std::max(gap, frames[i] - frames[i - 1]);
        QVERIFY2(devices.backlog() < 1000, qPrintable(QString("%1 samples waiting").arg(devices.backlog())));
        QVERIFY2(
            devices.device(spec)->message.startsWith("connected; skipped "), qPrintable(devices.device(spec)->message));
        QCOMPARE(devices.device(spec)->status, devices::DeviceStatus::Connected);
        qInfo("flood: %d frames in 2 s, the longest gap %lld ms, %ld samples", int(frames.size()), gap,
            devices.device(spec)->samples);
        devices.disconnectDevice(spec);
    }

    void aReplayedGloveRecordingPreShapesTheFingers()
    {
        devices::DeviceRecording r;
        r.kind = devices::DeviceKind::Glove;
        r.spec = "cyberglove:/dev/ttyUSB0";
        r.name = "CyberGlove (22 sensors) on /dev/ttyUSB0";
        for (int i = 0; i < 22; ++i)
            r.channels.push_back(std::string(1, 's').append(std::to_string(i)));
        for (int k = 0; k <= 20; ++k) // from the open hand to the fist in 0.4 s
            r.samples.push_back({ 0.02 * k, std::vector<double>(22, 30 + 9.5 * k), 0, 1 });
        const QString file = m_app.dir.filePath("fist.gwrec");
        devices::saveRecording(r, file.toStdString());
        app::Document &doc = *m_app.document;
        const Eigen::VectorXd before = doc.hand()->state.q;
        const int steps = doc.undoStack()->count();
        app::DeviceManager &devices = *m_app.window->devices();
        QVERIFY(devices.connectDevice("replay:" + file));
        QTRY_COMPARE_WITH_TIMEOUT(devices.device("replay:" + file)->status, devices::DeviceStatus::Finished, 5000);
        // The fist: every joint at its upper limit.
        QVERIFY(doc.hand()->state.q.isApprox(doc.hand()->model->upperLimits()));
        QCOMPARE(doc.undoStack()->count(), steps + 1);
        QCOMPARE(doc.undoStack()->undoText(), QString("Shape the hand with the glove"));
        QCOMPARE(panelStatus(*m_app.window, "replay:" + file), QString("finished"));
        if (const QByteArray dir = qgetenv("GW_SCREENSHOT_DIR"); !dir.isEmpty())
            m_app.window->screenshot().save(QString::fromUtf8(dir) + "/devices.png");
        doc.undoStack()->undo();
        QVERIFY(doc.hand()->state.q.isApprox(before));
        const std::vector<double> &latencies = devices.latencies();
        QVERIFY(!latencies.empty());
    }

    // A glove's calibration: its mapping edited in the editor, kept as the profile of this hand and
    // this user, and taken again when the glove connects next.
    void aGloveProfileIsKeptPerHandAndUser()
    {
        devices::DeviceRecording r;
        r.kind = devices::DeviceKind::Glove;
        r.spec = "cyberglove:/dev/ttyUSB0";
        r.channels = { "s0", "s1" };
        r.samples.push_back({ 0.0, { 100, 200 }, 0, 1 });
        const QString file = m_app.dir.filePath("two.gwrec");
        devices::saveRecording(r, file.toStdString());
        app::DeviceManager &devices = *m_app.window->devices();
        devices.setProfileFolder(m_app.dir.filePath("profiles"));
        const QString spec = "replay:" + file;
        QVERIFY(devices.connectDevice(spec));
        QTRY_COMPARE_WITH_TIMEOUT(devices.device(spec)->status, devices::DeviceStatus::Finished, 5000);
        const devices::GloveCalibration &c = devices.device(spec)->calibration;
        QCOMPARE(c.hand, std::string("trident"));
        QCOMPARE(c.open, (std::vector<double>{ 30, 30 }));  // a CyberGlove's usual range until captured
        app::GloveCalibrationWizard wizard(&devices, spec); // the panel's Calibrate…
        QVERIFY(wizard.captureFist());
        QCOMPARE(wizard.outcome(), QString("Captured the fist."));
        QCOMPARE(devices.device(spec)->calibration.fist, (std::vector<double>{ 100, 200 }));

        app::GloveMappingDialog dialog(devices.device(spec)->calibration);
        QCOMPARE(dialog.table()->rowCount(), 2 + 7); // open, fist, the trident's seven joints
        dialog.table()->item(2, 1)->setText("x");
        devices::GloveCalibration edited;
        QString error;
        QVERIFY(!dialog.calibration(edited, &error));
        QCOMPARE(error, QString("knuckle, s1: 'x' is not a number"));
        dialog.table()->item(2, 1)->setText("0.5"); // the knuckle follows both sensors: a synergy
        QVERIFY(dialog.calibration(edited, &error));
        if (const QByteArray dir = qgetenv("GW_SCREENSHOT_DIR"); !dir.isEmpty()) {
            dialog.show();
            dialog.grab().save(QString::fromUtf8(dir) + "/glove-mapping.png");
            wizard.show();
            QTest::qWait(150);
            wizard.grab().save(QString::fromUtf8(dir) + "/glove-wizard.png");
        }
        QVERIFY2(devices.setCalibration(spec, edited, &error), qPrintable(error));
        QVERIFY2(wizard.saveProfile(), qPrintable(wizard.outcome()));
        const QString profile = devices.profileFile(spec);
        QCOMPARE(wizard.outcome(), "Saved as " + profile);
        QCOMPARE(profile, m_app.dir.filePath("profiles") + "/" + app::DeviceManager::userName() + "/trident.gwglove");
        QVERIFY(QFileInfo::exists(profile));

        QVERIFY(devices.disconnectDevice(spec));
        QVERIFY(devices.connectDevice(spec));
        const devices::GloveCalibration &again = devices.device(spec)->calibration;
        QCOMPARE(again.fist, (std::vector<double>{ 100, 200 }));
        QCOMPARE(again.sensorToJoint(0, 1), 0.5);
    }

    // The session in one window: the SpaceNavigator and the tracker connected at once, the
    // wrist driven by each, the fingers pre-shaped by a replayed glove, the gesture undone, and each
    // device's status in the panel when it is unplugged.
    void theSupervisorsSession()
    {
        if (test::SpacenavdProcess::executable().empty())
            QSKIP("spacenavd is not installed (scripts/install-deps.sh installs it)");
        test::MagellanEmulator magellan;
        test::SpacenavdProcess daemon;
        std::string why;
        QVERIFY2(startDaemon(magellan, daemon, why), why.c_str());
        test::PolhemusEmulator tracker(true, 240.0, 1);
        const QString trackerSpec = QString::fromStdString("polhemus:" + tracker.path());
        const QString gloveSpec = QStringLiteral("replay:" GW_SOURCE_DIR "/tests/scripts/recordings/glove_close.gwrec");
        app::DeviceManager &devices = *m_app.window->devices();
        for (const QString &spec : { QString("spacenav"), trackerSpec })
            QVERIFY(devices.connectDevice(spec));
        QTRY_VERIFY_WITH_TIMEOUT(devices.device("spacenav")->status == devices::DeviceStatus::Connected
                && devices.device(trackerSpec)->status == devices::DeviceStatus::Connected,
            5000);
        app::Document &doc = *m_app.document;
        const Eigen::Vector3d start = doc.wristPose().translation();
        for (int i = 0; i < 20; ++i) {
            magellan.sendMotion({ 0, 150 + i % 2, 0, 0, 0, 0 }); // lift
            QTest::qWait(20);
        }
        magellan.sendMotion({ 0, 0, 0, 0, 0, 0 });
        QTRY_VERIFY(devices.device("spacenav")->gesture == 0);
        QVERIFY(doc.wristPose().translation().z() > start.z() + 0.005);
        devices.setClutch(trackerSpec, true);
        QTest::qWait(50);
        tracker.setPose(1, { -2.f, 0.f, 0.f }, { 1.f, 0.f, 0.f, 0.f });
        QTRY_VERIFY(doc.wristPose().translation().x() < start.x() - 0.019);
        devices.setClutch(trackerSpec, false);
        const int steps = doc.undoStack()->count();
        QVERIFY(devices.connectDevice(gloveSpec));
        QTRY_COMPARE_WITH_TIMEOUT(devices.device(gloveSpec)->status, devices::DeviceStatus::Finished, 5000);
        QCOMPARE(doc.undoStack()->count(), steps + 1);
        QVERIFY(std::abs(doc.hand()->state.q[0] - 0.5 * doc.hand()->model->upperLimits()[0]) < 1e-6);
        doc.undoStack()->undo(); // the glove's gesture
        QCOMPARE(doc.hand()->state.q[0], 0.0);

        tracker.unplug();
        daemon.stop();
        QTRY_COMPARE_WITH_TIMEOUT(panelStatus(*m_app.window, trackerSpec), QString("disconnected"), 5000);
        QTRY_COMPARE_WITH_TIMEOUT(panelStatus(*m_app.window, "spacenav"), QString("disconnected"), 5000);
        QCOMPARE(panelStatus(*m_app.window, gloveSpec), QString("finished"));
        if (const QByteArray dir = qgetenv("GW_SCREENSHOT_DIR"); !dir.isEmpty()) {
            m_app.window->devicePanel()->grab().save(QString::fromUtf8(dir) + "/devices-panel.png");
            m_app.window->screenshot().save(QString::fromUtf8(dir) + "/devices-window.png");
        }
    }

    // The P5 sees where it is: with its first button held it moves the wrist (the fingers still),
    // released its bends shape the fingers again.
    void theP5MovesTheWristWhileItsButtonIsHeld()
    {
        devices::DeviceRecording r;
        r.kind = devices::DeviceKind::Glove;
        r.spec = "p5";
        r.name = "P5 glove";
        r.channels = { "index", "middle", "ring", "pinky", "thumb", "x", "y", "z", "visible" };
        for (int k = 0; k <= 10; ++k) // button A held, the glove 3 cm to the side of the tower
            r.samples.push_back({ 0.02 * k, { 5, 5, 5, 5, 5, 0.003 * k, 0.0, 0.3, 1.0 }, 1u, 1 });
        for (int k = 1; k <= 10; ++k) // released, a fist
            r.samples.push_back({ 0.2 + 0.02 * k, { 55, 55, 55, 55, 55, 0.03, 0.0, 0.3, 1.0 }, 0u, 1 });
        const QString file = m_app.dir.filePath("p5.gwrec");
        devices::saveRecording(r, file.toStdString());
        app::Document &doc = *m_app.document;
        const Eigen::Isometry3d start = doc.wristPose();
        const Eigen::VectorXd fingers = doc.hand()->state.q;
        app::DeviceManager &devices = *m_app.window->devices();
        const QString spec = "replay:" + file;
        QVERIFY(devices.connectDevice(spec));
        QCOMPARE(devices.device(spec)->calibration.sensors.size(), std::size_t(5)); // the bends, not the position
        QTRY_COMPARE_WITH_TIMEOUT(devices.device(spec)->status, devices::DeviceStatus::Finished, 5000);
        QVERIFY((doc.wristPose().translation() - start.translation()).isApprox(Eigen::Vector3d(0.03, 0, 0), 1e-9));
        QVERIFY(doc.hand()->state.q.isApprox(doc.hand()->model->upperLimits())); // then the fist
        QVERIFY(!doc.hand()->state.q.isApprox(fingers));
        doc.undoStack()->undo(); // the fist
        doc.undoStack()->undo(); // the move
        QVERIFY(doc.wristPose().isApprox(start, 1e-12));
        QVERIFY(doc.hand()->state.q.isApprox(fingers));
    }

    void aBadSpecIsSaid()
    {
        QString error;
        QVERIFY(!m_app.window->devices()->connectDevice("theremin", &error));
        QCOMPARE(error,
            QString("unknown device 'theremin' (give spacenav, spacenav-hid, p5, polhemus:/dev/ttyX, "
                    "cyberglove:/dev/ttyX or replay:FILE)"));
    }
};

QTEST_MAIN(TestDevicesGui)
#include "test_devices_gui.moc"
