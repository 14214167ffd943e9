// Grasp editing in the main window, driven as a user drives it: fingertip handles dragged with the
// mouse, numbers typed into the wrist and fingertip panels, preshapes and alignment from the grasp panel.
#include "editing/document.h"
#include "widget_helpers.h"
#include "window/main_window.h"

#include "model/kinematics/kinematics.h"
#include "model/kinematics/pose.h"
#include "scene/scene_view.h"
#include "widgets/panels/object_panel.h"
#include "widgets/panels/pose_panels.h"
#include "widgets/viewport/viewport.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QListWidget>
#include <QPushButton>
#include <QSettings>
#include <QStatusBar>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

using namespace gw;

class TestGraspEditing : public QObject {
    Q_OBJECT

private:
    const QString m_sample = QStringLiteral(GW_RESOURCES "/samples/pen_grasp.gwworld.xml");
    QTemporaryDir m_dir;
    std::unique_ptr<QSettings> m_settings;
    std::unique_ptr<app::Document> m_document;
    std::unique_ptr<app::MainWindow> m_window;

    QWidget *surface() { return m_window->viewport()->findChild<QWidget *>("ViewportSurface"); }

private slots:
    void init()
    {
        m_settings = std::make_unique<QSettings>(m_dir.filePath("settings.ini"), QSettings::IniFormat);
        m_settings->clear();
        m_document = std::make_unique<app::Document>(model::PackagePath{});
        m_window = std::make_unique<app::MainWindow>(m_document.get(), m_settings.get(), false);
        m_window->resize(1200, 760);
        m_window->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
        QVERIFY(m_window->openFile(m_sample));
        m_window->viewport()->renderImage(); // a frame, so that the camera matrices are current
    }

    void cleanup()
    {
        m_window.reset();
        m_document.reset();
    }

    void dragOfHundredMovesOnAHandleIsOneUndoStep()
    {
        const Eigen::Vector3d thumb = m_document->fingertip(2);
        const Eigen::Vector3d pixel = m_window->viewport()->view().projectToWindow(thumb);
        QWidget *s = surface();
        QVERIFY(s);
        const qreal ratio = s->devicePixelRatioF();
        const QPoint start(qRound(pixel.x() / ratio), qRound(pixel.y() / ratio));
        QCOMPARE(m_window->viewport()->view().handleAt(pixel.x(), pixel.y()), 2);
        Eigen::Vector3d eye0, centre0, up0;
        m_window->viewport()->view().cameraLookAt(eye0, centre0, up0);

        QTest::mousePress(s, Qt::LeftButton, {}, start);
        for (int i = 1; i <= 100; ++i)
            QTest::mouseMove(s, start + QPoint(i / 10, -(i / 20)));
        QTest::mouseRelease(s, Qt::LeftButton, {}, start + QPoint(10, -5));
        QCOMPARE(m_document->undoStack()->count(), 1);
        QVERIFY((m_document->fingertip(2) - thumb).norm() > 1e-4); // the thumb followed the mouse
        m_window->viewport()->renderImage();
        Eigen::Vector3d eye1, centre1, up1;
        m_window->viewport()->view().cameraLookAt(eye1, centre1, up1);
        QVERIFY((eye1 - eye0).norm() < 1e-12); // the drag took the mouse from the camera
        m_document->undoStack()->undo();
        QVERIFY((m_document->fingertip(2) - thumb).norm() < 1e-12);
    }

    void clickingALinkNamesItAndItsJoint()
    {
        const model::Body *hand = m_document->hand();
        const int distal = hand->model->linkIndex("thumb_distal");
        const Eigen::Vector3d middle = model::linkWorldPose(hand->state, distal) * Eigen::Vector3d(0, 0, 0.025);
        const Eigen::Vector3d pixel = m_window->viewport()->view().projectToWindow(middle);
        QWidget *s = surface();
        const qreal ratio = s->devicePixelRatioF();
        QTest::mouseClick(s, Qt::LeftButton, {}, QPoint(qRound(pixel.x() / ratio), qRound(pixel.y() / ratio)));
        QCOMPARE(m_window->statusBar()->currentMessage(),
            QStringLiteral("trident: link thumb_distal, joint thumb_distal_joint (revolute, 63.5°)"));
        QCOMPARE(m_document->undoStack()->count(), 0);
    }

    void typingTheWristMovesTheHand()
    {
        widgets::WristPosePanel *panel = m_window->wristPanel();
        test::typeInto(panel->spinBox(2), "250");
        QCOMPARE(m_document->undoStack()->count(), 1);
        QVERIFY(qAbs(m_document->wristPose().translation().z() - 0.25) < 1e-12);
        test::typeInto(panel->spinBox(5), "30"); // yaw
        const Eigen::Vector3d rpy = model::rpyFromRotation(m_document->wristPose().linear());
        QVERIFY(qAbs(rpy.z() - M_PI / 6) < 1e-9);
        QCOMPARE(m_document->undoStack()->count(), 2);
    }

    void unreachableFingertipShowsItsResidual()
    {
        widgets::FingertipPanel *panel = m_window->fingertipPanel();
        test::typeInto(panel->spinBox(2, 2), "900"); // thumb z, world frame: 0.9 m up
        QVERIFY2(panel->residualText(2).startsWith("out of reach by "), qPrintable(panel->residualText(2)));
        QCOMPARE(m_document->undoStack()->count(), 1);
        // the panel shows where the fingertip could go, not the target
        QVERIFY(panel->spinBox(2, 2)->value() < 500.0);
    }

    void objectSurfaceAndMassAreUndoableAndSaved()
    {
        widgets::ObjectPanel *panel = m_window->objectPanel();
        QCOMPARE(panel->frictionBox()->value(), 0.4); // from pen.gwobject.xml
        QCOMPARE(panel->massBox()->value(), 15.0);
        test::typeInto(panel->frictionBox(), "0.8");
        test::typeInto(panel->massBox(), "20");
        QCOMPARE(m_document->object()->surface.friction, 0.8);
        QCOMPARE(m_document->object()->mass.mass, 0.02);
        QCOMPARE(m_document->undoStack()->count(), 2);
        const QString out = m_dir.filePath("object.gwworld.xml");
        QVERIFY(m_window->saveFile(out));
        app::Document reloaded{ model::PackagePath{} };
        QString error;
        QVERIFY2(reloaded.open(out, &error), qPrintable(error));
        QCOMPARE(reloaded.object()->surface.friction, 0.8);
        QCOMPARE(reloaded.object()->mass.mass, 0.02);
        m_document->undoStack()->undo();
        m_document->undoStack()->undo();
        QCOMPARE(m_document->object()->surface.friction, 0.4);
        QCOMPARE(panel->massBox()->value(), 15.0);
    }

    void recordAndPlayTheFingerPath()
    {
        widgets::GraspPanel *panel = m_window->graspPanel();
        QPushButton *record = nullptr, *play = nullptr;
        for (QPushButton *b : panel->findChildren<QPushButton *>()) {
            if (b->text() == "Record")
                record = b;
            if (b->text() == "Play")
                play = b;
        }
        QVERIFY(record && play);
        const Eigen::VectorXd start = m_document->hand()->state.q;
        panel->phaseBox()->setCurrentText("approach");
        QTest::mouseClick(record, Qt::LeftButton);
        m_document->applyPreshape("open");
        panel->phaseBox()->setCurrentText("preshape");
        QTest::mouseClick(record, Qt::LeftButton);
        QCOMPARE(panel->pathList()->count(), 2);
        QCOMPARE(panel->pathList()->item(1)->text(), QStringLiteral("preshape at 1.0 s"));
        const Eigen::VectorXd open = m_document->hand()->state.q;
        const int steps = m_document->undoStack()->count();
        QTest::mouseClick(play, Qt::LeftButton);
        QTest::qWait(300); // part way: the hand moves between the waypoints
        const Eigen::VectorXd during = m_document->hand()->state.q;
        QVERIFY((during - start).norm() > 1e-6 && (during - open).norm() > 1e-6);
        QTRY_VERIFY_WITH_TIMEOUT(m_document->hand()->state.q == open, 4000); // back where it was
        QCOMPARE(m_document->undoStack()->count(), steps);                   // playing edits nothing
        // the contacts table edits the grasp's contacts
        auto *force = qobject_cast<QDoubleSpinBox *>(panel->contactTable()->cellWidget(2, 1));
        QVERIFY(force);
        test::typeInto(force, "3.5");
        QCOMPARE(m_document->contacts().at(2).force, 3.5);
        QCOMPARE(m_document->undoStack()->count(), steps + 1);
    }

    void preshapeAndAlignFromTheGraspPanel()
    {
        widgets::GraspPanel *panel = m_window->graspPanel();
        panel->preshapeBox()->setCurrentText("spherical");
        QPushButton *apply = nullptr, *cylindrical = nullptr;
        for (QPushButton *b : panel->findChildren<QPushButton *>()) {
            if (b->text() == "Apply")
                apply = b;
            if (b->text() == "Align cylindrical")
                cylindrical = b;
        }
        QVERIFY(apply && cylindrical);
        QTest::mouseClick(apply, Qt::LeftButton);
        QCOMPARE(m_document->hand()->state.q[0], M_PI / 3); // the knuckle of the spherical preshape
        QTest::mouseClick(cylindrical, Qt::LeftButton);
        QCOMPARE(m_document->undoStack()->count(), 2);
        QCOMPARE(m_document->undoStack()->text(1), QStringLiteral("Align (cylindrical)"));
    }
};

QTEST_MAIN(TestGraspEditing)
#include "test_grasp_editing.moc"
