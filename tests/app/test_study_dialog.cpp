// Grasp > Parametric Study on the sample pen grasp: the study runs off the GUI thread, its table
// shows each cell's verdict in the paper's colours, the revision with a palm offset fills table
// (b) beside it, and both export as CSV and PNG.
#include "editing/document.h"
#include "refinement/refinement_controller.h"
#include "study/study_dialog.h"
#include "widgets/refinement/study_grid_view.h"
#include "window/main_window.h"

#include "model/grasp/grasp_xml.h"

#include "sample_window.h"

#include <QAction>
#include <QDoubleSpinBox>
#include <QFile>
#include <QImage>
#include <QLabel>
#include <QSlider>
#include <QStatusBar>
#include <QTest>
#include <QUndoStack>

using namespace gw;

namespace {

const QString kWorld = QStringLiteral(GW_RESOURCES "/samples/pen_grasp.gwworld.xml");

QColor cellColour(const widgets::StudyGridView *t, int row, int column)
{
    return t->item(row, column)->background().color();
}

} // namespace

class TestStudyDialog : public QObject {
    Q_OBJECT

private:
    test::SampleWindow m_app;

private slots:
    void init() { QVERIFY(m_app.open(kWorld)); }
    void cleanup() { m_app.close(); }

    void theTableShowsEachCellsVerdictAndTheRevisionBesideIt()
    {
        auto *action = m_app.window->findChild<QAction *>("actionParametricStudy");
        QVERIFY(action);
        action->trigger();
        auto *dialog = m_app.window->findChild<app::StudyDialog *>();
        QVERIFY(dialog && dialog->isVisible());
        // The pen where the grasp was made, and 5 cm along x and y.
        const sim::StudyDefinition d = sim::gridStudy("t", { 0.0, 0.05 }, { 0.0, 0.05 }, { 0.0 });
        QString error;
        QVERIFY2(dialog->start(d, false, &error), qPrintable(error));
        QVERIFY(!dialog->start(d, false, &error));
        QCOMPARE(error, QString("a study is running already"));
        QTRY_VERIFY_WITH_TIMEOUT(!dialog->isRunning(), 120000);
        const sim::StudyResult &a = *dialog->result(false);
        QCOMPARE(a.ran(), 4);
        const widgets::StudyGridView *table = dialog->table(false);
        QCOMPARE(table->rowCount(), 2);
        QCOMPARE(table->columnCount(), 2);
        QCOMPARE(table->verticalHeaderItem(0)->text(), QString("y 5 cm"));
        QCOMPARE(table->horizontalHeaderItem(1)->text(), QString("x 5 cm"));
        // trials: y 0 (x 0, x 5), y 5 (x 0, x 5); rows: y 5, y 0
        const int trialAt[2][2] = { { 2, 3 }, { 0, 1 } };
        for (int row = 0; row < 2; ++row)
            for (int column = 0; column < 2; ++column) {
                const bool passed = a.trials[std::size_t(trialAt[row][column])].passed;
                QCOMPARE(table->item(row, column)->text(), passed ? QString("P") : QString("F [0]"));
                QCOMPARE(cellColour(table, row, column),
                    passed ? widgets::StudyGridView::green() : widgets::StudyGridView::yellow());
            }
        QVERIFY2(a.trials[0].passed, a.trials[0].reason.c_str()); // the grasp as it is holds where it was made
        QVERIFY(!dialog->storeInGrasp(&error));                   // the sample pen grasp was never refined
        QCOMPARE(error, QString("refine the grasp first: a study is kept with the grasp's validation"));

        // A click on a cell replays its trial in the 3D view; hiding the dialog ends the replay.
        // y 0, x 5: 5 cm from where it was planned; a trial in which nothing touched has no replay
        QCOMPARE(dialog->chooseCell(false, 1, 1), a.trials[1].validation != nullptr);
        QVERIFY(dialog->chooseCell(false, 1, 0)); // y 0, x 0: where it was made
        QCOMPARE(dialog->replayTrial(), &a.trials[0]);
        QVERIFY(m_app.window->isReplaying());
        QVERIFY(dialog->replaySlider()->maximum() > 0);
        dialog->replaySlider()->setValue(dialog->replaySlider()->maximum());
        QVERIFY2(
            m_app.window->statusBar()->currentMessage().startsWith("Replaying the grasp's trial x 0 cm, y 0 cm, 0°: "),
            qPrintable(m_app.window->statusBar()->currentMessage()));
        dialog->hide();
        QVERIFY(!m_app.window->isReplaying());
        dialog->show();

        dialog->palmOffset()->setValue(3.0);
        QVERIFY2(dialog->start(d, true, &error), qPrintable(error));
        QTRY_VERIFY_WITH_TIMEOUT(!dialog->isRunning(), 120000);
        QCOMPARE(dialog->result(true)->ran(), 4);
        QCOMPARE(dialog->table(true)->rowCount(), 2);
        const auto labels = dialog->findChildren<QLabel *>();
        QVERIFY(std::any_of(labels.begin(), labels.end(),
            [](const QLabel *l) { return l->text().startsWith("(b) palm 3 mm back: "); }));

        const QString csv = m_app.dir.filePath("study.csv"), png = m_app.dir.filePath("study.png");
        QVERIFY2(dialog->exportCsv(csv, &error), qPrintable(error));
        QFile f(csv);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QStringList lines = QString::fromUtf8(f.readAll()).split('\n', Qt::SkipEmptyParts);
        QCOMPARE(lines.size(), 9);
        QVERIFY(lines[0].startsWith("grasp,trial,x_m,y_m,z_m,angle_deg,"));
        QVERIFY(lines[1].startsWith("a,0,0,0,0,0,"));
        QVERIFY(lines[5].startsWith("b,0,0,0,0,0,"));
        QVERIFY2(dialog->exportPng(png, &error), qPrintable(error));
        QVERIFY(QImage(png).width() > 400);
        if (const QByteArray dir = qgetenv("GW_SCREENSHOT_DIR"); !dir.isEmpty())
            dialog->grab().save(QString::fromUtf8(dir) + "/study_dialog.png");
    }

    // Refine keeps where its closing started and what it closed toward as the path's preshape and
    // close waypoints (one undo step with the rest), and a study of the refined grasp closes from
    // there: in place it holds as the refinement's validation did.
    void aRefinedGraspIsStudiedFromWhereItsClosingStarted()
    {
        QString error;
        const std::vector<app::Waypoint> before = m_app.document->fingerPath();
        QVERIFY2(m_app.window->refinement()->runNow(&error), qPrintable(error));
        const auto &record = m_app.document->refinement();
        QVERIFY(record.validation && record.validation->passed);
        QStringList phases;
        for (const app::Waypoint &w : m_app.document->fingerPath())
            phases << w.phase;
        QVERIFY2(phases.contains("preshape") && phases.contains("close"), qPrintable(phases.join(' ')));
        QCOMPARE(m_app.document->undoStack()->undoText(), QString("Refine the grasp"));
        app::StudyDialog dialog(m_app.document.get());
        QVERIFY2(dialog.start(sim::gridStudy("here", { 0.0 }, { 0.0 }, { 0.0 }), false, &error), qPrintable(error));
        QTRY_VERIFY_WITH_TIMEOUT(!dialog.isRunning(), 60000);
        QVERIFY2(dialog.result(false)->trials[0].passed, dialog.result(false)->trials[0].reason.c_str());

        // Kept with the grasp's validation as one undo step: the grasp takes it to the database.
        QVERIFY2(dialog.storeInGrasp(&error), qPrintable(error));
        QCOMPARE(m_app.document->undoStack()->undoText(), QString("Store the Study"));
        const model::Grasp stored = m_app.document->grasp();
        QVERIFY(stored.validation);
        QCOMPARE(stored.validation->studies.size(), std::size_t(1));
        const model::StudyRecord &study = stored.validation->studies[0];
        QCOMPARE(study.name, std::string("here"));
        QCOMPARE(study.passed, 1);
        QCOMPARE(study.trials.size(), std::size_t(1));
        QVERIFY(model::readGrasp(model::parseXml(model::writeGraspFile(stored), "g.xml"), "g.xml") == stored);
        QVERIFY2(dialog.storeInGrasp(&error), qPrintable(error)); // again: in place of the first
        QCOMPARE(m_app.document->grasp().validation->studies.size(), std::size_t(1));
        m_app.document->undoStack()->undo();
        m_app.document->undoStack()->undo();
        QVERIFY(m_app.document->grasp().validation->studies.empty());
        QVERIFY(!dialog.storeInGrasp(&error));
        QCOMPARE(error, QString("the grasp changed since the study ran: run it again"));
        m_app.document->undoStack()->undo();
        QVERIFY(m_app.document->fingerPath() == before); // the undo takes the waypoints back too
    }

    // The paper's study from the GUI on the bundled Dexter (the humanoid hand) and capsule: the
    // hand's template refined, the 100 trials as (a), the palm 3 mm back as (b).
    void thePapersStudyOfTheDexterOnTheCapsule()
    {
        QString error;
        m_app.document->clear();
        QVERIFY2(m_app.document->loadHand(QStringLiteral(GW_RESOURCES "/hands/dexter/dexter.urdf"), &error),
            qPrintable(error));
        QVERIFY2(
            m_app.document->loadObject(QStringLiteral(GW_RESOURCES "/objects/capsule/capsule.gwobject.xml"), &error),
            qPrintable(error));
        QVERIFY2(m_app.document->seedFromTemplate(&error), qPrintable(error));
        QVERIFY2(m_app.window->refinement()->runNow(&error), qPrintable(error));
        QVERIFY(m_app.document->refinement().validation && m_app.document->refinement().validation->passed);
        m_app.window->findChild<QAction *>("actionParametricStudy")->trigger();
        app::StudyDialog &dialog = *m_app.window->findChild<app::StudyDialog *>();
        QVERIFY2(dialog.start(sim::paperStudy(), false, &error), qPrintable(error));
        QTRY_VERIFY_WITH_TIMEOUT(!dialog.isRunning(), 300000);
        QCOMPARE(dialog.result(false)->ran(), 100);
        QCOMPARE(dialog.table(false)->rowCount(), 5);
        QCOMPARE(cellColour(dialog.table(false), 2, 2), widgets::StudyGridView::green()); // where it was made
        QCOMPARE(dialog.table(false)->item(2, 2)->text(), QString("P"));
        dialog.palmOffset()->setValue(3.0);
        QVERIFY2(dialog.start(sim::paperStudy(), true, &error), qPrintable(error));
        QTRY_VERIFY_WITH_TIMEOUT(!dialog.isRunning(), 300000);
        QCOMPARE(dialog.result(true)->ran(), 100);
        QVERIFY2(dialog.storeInGrasp(&error), qPrintable(error)); // (a) and (b) with the grasp
        const model::Grasp stored = m_app.document->grasp();
        QCOMPARE(stored.validation->studies.size(), std::size_t(2));
        QCOMPARE(stored.validation->studies[0].passed, dialog.result(false)->passed());
        QCOMPARE(stored.validation->studies[1].palmOffset, 0.003);
        QCOMPARE(stored.validation->studies[1].trials.size(), std::size_t(100));
        // x 2.5 cm, y 0: the capsule 2.5 cm to the side slips out of the wrap; its replay in the 3D view
        QVERIFY(dialog.chooseCell(false, 2, 3));
        QVERIFY(!dialog.replayTrial()->passed);
        dialog.replaySlider()->setValue(dialog.replaySlider()->maximum());
        QVERIFY(m_app.window->isReplaying());
        if (const QByteArray dir = qgetenv("GW_SCREENSHOT_DIR"); !dir.isEmpty()) {
            dialog.grab().save(QString::fromUtf8(dir) + "/study_paper.png");
            m_app.window->screenshot().save(QString::fromUtf8(dir) + "/study_replay.png");
        }
    }

    void nothingToStudyIsSaid()
    {
        m_app.document->clear();
        app::StudyDialog dialog(m_app.document.get());
        QString error;
        QVERIFY(!dialog.start(sim::paperStudy(), false, &error));
        QCOMPARE(error, QString("there is no hand to refine"));
    }
};

QTEST_MAIN(TestStudyDialog)
#include "test_study_dialog.moc"
