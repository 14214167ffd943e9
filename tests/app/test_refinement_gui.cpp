// The Refine action as a supervisor uses it: it runs off the GUI thread with progress, can be
// cancelled, shows quality before and after, forces and the validation in its panel, draws the
// forces in the viewport, and is one undo step. On the paper's hand and the YCB golf ball.
#include "document.h"
#include "main_window.h"
#include "refinement_controller.h"

#include "widgets/refinement_panel.h"
#include "widgets/viewport.h"

#include <QAction>
#include <QPushButton>
#include <QRegularExpression>
#include <QSettings>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include <filesystem>

using namespace gw;

class TestRefinementGui : public QObject {
    Q_OBJECT

private:
    const QString m_world
        = QStringLiteral(GW_SOURCE_DIR "/tests/scripts/worlds/sdh_golf_ball.gwworld.xml");
    QTemporaryDir m_dir;
    std::unique_ptr<QSettings> m_settings;
    std::unique_ptr<app::Document> m_document;
    std::unique_ptr<app::MainWindow> m_window;

private slots:
    void init()
    {
        if (!std::filesystem::exists(GW_SHARED_DATA "/hands/schunk_sdh"))
            QSKIP("the shared hands and objects are not beside the project");
        m_settings
            = std::make_unique<QSettings>(m_dir.filePath("settings.ini"), QSettings::IniFormat);
        m_settings->clear();
        m_document = std::make_unique<app::Document>(model::PackagePath{});
        m_window = std::make_unique<app::MainWindow>(m_document.get(), m_settings.get(), false);
        m_window->resize(1200, 760);
        m_window->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
        QVERIFY(m_window->openFile(m_world));
    }

    void cleanup()
    {
        m_window.reset();
        m_document.reset();
    }

    void refineRunsInTheBackgroundAndIsOneUndoStep()
    {
        widgets::RefinementPanel *panel = m_window->refinementPanel();
        QSignalSpy finished(m_window->refinement(), &app::RefinementController::finished);
        const Eigen::VectorXd q0 = m_document->hand()->state.q;
        const Eigen::Isometry3d wrist0 = m_document->wristPose();
        const int steps = m_document->undoStack()->count();
        m_window->findChild<QAction *>("actionRefine")->trigger();
        QVERIFY(m_window->refinement()->isRunning());
        QVERIFY(panel->isRunning());
        QVERIFY(!panel->findChild<QPushButton *>("RefineButton")->isEnabled());
        QVERIFY(finished.wait(60000));
        QCOMPARE(finished.first().at(0).toBool(), true);
        QVERIFY(!panel->isRunning());

        QCOMPARE(m_document->undoStack()->count(), steps + 1);
        QCOMPARE(m_document->undoStack()->undoText(), QStringLiteral("Refine the grasp"));
        QCOMPARE(panel->qualityText(0, 1), QStringLiteral("3")); // contacts after
        QCOMPARE(panel->qualityText(1, 1), QStringLiteral("yes")); // force closure after
        QCOMPARE(panel->qualityText(5, 1), QStringLiteral("6")); // rank
        QVERIFY(panel->qualityText(2, 1).toDouble() >= panel->qualityText(2, 0).toDouble());
        QCOMPARE(panel->forceRows(), 3);
        QVERIFY2(panel->validationText().startsWith("Validation passed: the object drifted "),
            qPrintable(panel->validationText()));
        const app::RefinementRecord &r = m_document->refinement();
        QVERIFY(r.quality && r.quality->forceClosure);
        QVERIFY(r.validation && r.validation->passed);
        QCOMPARE(int(r.contacts.size()), 3);
        for (const model::GraspContact &c : r.contacts)
            QVERIFY(c.appliedForce.has_value());

        // The viewport draws the forces and cones; one undo gives back the grasp and clears them.
        const QImage refined = m_window->viewport()->renderImage();
        m_document->undoStack()->undo();
        QVERIFY(m_document->hand()->state.q == q0);
        QVERIFY(m_document->wristPose().isApprox(wrist0, 0.0));
        QVERIFY(!m_document->refinement().quality);
        QCOMPARE(panel->forceRows(), 0);
        const QImage plain = m_window->viewport()->renderImage();
        QVERIFY(refined != plain);
        m_document->undoStack()->redo();
        QVERIFY(m_document->refinement().quality);

        // The grasp the database would store carries the refinement while the hand stays put ...
        const model::Grasp refinedGrasp = m_document->grasp();
        QCOMPARE(refinedGrasp.provenance.method, std::string("refined"));
        QVERIFY(refinedGrasp.quality && refinedGrasp.quality->forceClosure);
        QVERIFY(refinedGrasp.validation && refinedGrasp.validation->passed);
        QCOMPARE(int(refinedGrasp.contacts.size()), 3);
        QVERIFY(refinedGrasp.contacts[0].appliedForce.has_value());
        // ... and not once a joint moves; putting the stored grasp back brings its record back.
        m_document->setJointValue(0, m_document->hand()->state.q[0] + 0.1);
        QVERIFY(!m_document->grasp().quality);
        QCOMPARE(m_document->grasp().provenance.method, std::string("supervised"));
        m_document->setGrasp(refinedGrasp, QStringLiteral("Load grasp"));
        QVERIFY(m_document->refinementIsCurrent());
        QCOMPARE(m_document->grasp().quality->epsilonL1, refinedGrasp.quality->epsilonL1);
        QCOMPARE(panel->forceRows(), 3);
    }

    void aWholeHandGraspIsHeldByTheThumbsForceControl()
    {
        m_document->setGraspType(QStringLiteral("whole-hand"));
        QVERIFY(m_window->refinement()->runNow());
        const QString text = m_window->refinementPanel()->validationText();
        const QRegularExpression holds("^Whole-hand force control holds: sdh_thumb\\S* pushes "
                                       "(\\d+\\.\\d\\d) N of (\\d+\\.\\d\\d) N, "
                                       "the object is at rest\\.\nValidation passed: ");
        const QRegularExpressionMatch m = holds.match(text);
        QVERIFY2(m.hasMatch(), qPrintable(text));
        QVERIFY(std::abs(m.captured(1).toDouble() - m.captured(2).toDouble())
            <= 0.05 * m.captured(2).toDouble());
        QVERIFY(m_document->refinement().log.join("\n").contains("whole-hand force control: "));
        // A fingertip grasp has no force control to report.
        m_document->setGraspType(QStringLiteral("fingertip"));
        QVERIFY(m_window->refinement()->runNow());
        QVERIFY(m_window->refinementPanel()->validationText().startsWith("Validation passed: "));
    }

    void cancelLeavesTheGraspAsItWas()
    {
        QSignalSpy finished(m_window->refinement(), &app::RefinementController::finished);
        const int steps = m_document->undoStack()->count();
        QVERIFY(m_window->refinement()->start());
        m_window->refinementPanel()->findChild<QPushButton *>("CancelRefineButton")->click();
        QVERIFY(finished.wait(60000));
        QCOMPARE(finished.first().at(0).toBool(), false);
        QCOMPARE(finished.first().at(1).toString(), QStringLiteral("Refinement cancelled"));
        QCOMPARE(m_document->undoStack()->count(), steps);
        QVERIFY(!m_document->refinement().quality);
    }

    void closingTheWindowWhileRefiningWaitsForItAndLosesNothing()
    {
        const int steps = m_document->undoStack()->count();
        QVERIFY(m_window->refinement()->start());
        QTest::qWait(50); // the work is under way, progress queued
        m_window.reset(); // cancels, waits for the thread, and drops what it would have applied
        QCOMPARE(m_document->undoStack()->count(), steps);
        QVERIFY(m_document->hand());
    }

    void openingAWorldStartsAFreshGrasp()
    {
        QVERIFY(m_window->refinement()->runNow());
        m_document->setGraspType(QStringLiteral("whole-hand"));
        QVERIFY(m_document->refinement().quality);
        QVERIFY(m_window->openFile(m_world));
        QCOMPARE(m_document->graspType(), QStringLiteral("fingertip"));
        QVERIFY(!m_document->refinement().quality);
        QCOMPARE(m_window->refinementPanel()->forceRows(), 0);
    }

    void refineWithoutAnObjectSaysWhy()
    {
        m_document->clear();
        QString error;
        QVERIFY(!m_window->refinement()->start(&error));
        QCOMPARE(error, QStringLiteral("there is no hand to refine"));
    }
};

QTEST_MAIN(TestRefinementGui)
#include "test_refinement_gui.moc"
