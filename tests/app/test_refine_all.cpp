// Database > Refine All on a copy of the bundled sample database: every grasp refined and validated
// in the background with a progress dialog while the window goes on painting, the results one undo
// step of the open database, the verdicts those of `graspwright db refine`; cancel keeps what was
// refined; a grasp edited while the batch runs is not overwritten.
#include "database/database_controller.h"
#include "database/refine_all_controller.h"
#include "editing/document.h"
#include "window/main_window.h"

#include "sample_window.h"

#include "model/database/database.h"

#include <QAction>
#include <QApplication>
#include <QElapsedTimer>
#include <QFile>
#include <QLabel>
#include <QMenu>
#include <QPainter>
#include <QProgressDialog>
#include <QPushButton>
#include <QRegularExpression>
#include <QSettings>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QUndoStack>

#include <filesystem>
#include <map>

using namespace gw;
namespace fs = std::filesystem;

namespace {

const QString kWorld = QStringLiteral(GW_RESOURCES "/samples/pen_grasp.gwworld.xml");

/// The verdicts of the sample's template grasps, as `graspwright db refine` gives them.
const std::map<std::string, std::string> kReasons = {
    { "pen", "" },
    { "golf_ball", "" },
    { "tennis_ball", "" },
    { "capsule", "" },
    { "barbell", "" },
    { "scissors", "" },
    { "hinged_box", "" },
    { "mug", "" },
    { "can", "" },
    { "box", "" },
};

/// The sample's entries in the tree's order.
const QStringList kOrder
    = { "pen", "golf_ball", "tennis_ball", "capsule", "barbell", "scissors", "hinged_box", "mug", "can", "box" };

/// How many of the first n entries in the tree's order pass.
int passingAmongFirst(int n)
{
    int passing = 0;
    for (int i = 0; i < n && i < kOrder.size(); ++i)
        passing += kReasons.at(kOrder[i].toStdString()).empty();
    return passing;
}

} // namespace

class TestRefineAll : public QObject {
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QString m_database;
    test::SampleWindow m_app;
    app::Document *m_document = nullptr;
    app::MainWindow *m_window = nullptr;
    app::DatabaseController *m_controller = nullptr;
    app::RefineAllController *m_refineAll = nullptr;
    std::vector<model::DatabaseEntry> m_original;

    model::DatabaseEntry entry(const QString &name) { return *m_controller->database()->find(name.toStdString()); }

private slots:
    void initTestCase()
    {
        // The sample names its hand and objects relative to its folder: the copy gets the same
        // neighbours.
        const fs::path root = m_dir.path().toStdString();
        fs::create_directories(root / "databases/sample");
        fs::copy_file(GW_RESOURCES "/databases/sample/index.xml", root / "databases/sample/index.xml");
        fs::create_directory_symlink(GW_RESOURCES "/hands", root / "hands");
        fs::create_directory_symlink(GW_RESOURCES "/objects", root / "objects");
        m_database = QString::fromStdString((root / "databases/sample").string());
    }

    void init()
    {
        fs::copy_file(GW_RESOURCES "/databases/sample/index.xml", fs::path(m_database.toStdString()) / "index.xml",
            fs::copy_options::overwrite_existing);
        QVERIFY(m_app.open(kWorld));
        m_document = m_app.document.get();
        m_window = m_app.window.get();
        m_controller = m_app.controller;
        m_refineAll = m_controller->refineAll();
        QString error;
        QVERIFY2(m_controller->open(m_database, &error), qPrintable(error));
        m_original = m_controller->allEntries();
        QCOMPARE(qsizetype(m_original.size()), kOrder.size());
    }

    void cleanup() { m_app.close(); }

    void refinesEveryGraspInTheBackgroundAsOneUndoStep()
    {
        QAction *action = m_window->findChild<QAction *>("actionDatabaseRefineAll");
        QVERIFY(action);
        QVERIFY(m_window->findChild<QMenu *>("DatabaseMenu")->actions().contains(action));
        QVERIFY(action->isEnabled());
        m_refineAll->setJobs(2);
        QSignalSpy progress(m_refineAll, &app::RefineAllController::progress);
        QSignalSpy finished(m_refineAll, &app::RefineAllController::finished);
        const int steps = m_controller->undoStack()->count();

        QElapsedTimer clock;
        clock.start();
        action->trigger();
        QVERIFY(clock.elapsed() < 1000); // it runs in the background
        QVERIFY(m_refineAll->isRunning());
        QVERIFY(!action->isEnabled());
        QProgressDialog *dialog = m_refineAll->progressDialog();
        QVERIFY(dialog && dialog->isVisible());
        QCOMPARE(dialog->windowTitle(), QString("Refine All"));
        QCOMPARE(dialog->labelText(), QString("Grasp 1 of 10"));
        QCOMPARE(dialog->maximum(), 10);
        // The GUI thread stays free: a timer of 50 ms fires many times while the batch runs.
        int ticks = 0;
        QTimer timer;
        connect(&timer, &QTimer::timeout, this, [&] { ++ticks; });
        timer.start(50);
        QVERIFY(progress.wait(60000));
        QVERIFY(QRegularExpression("^Grasp ([2-9]|10) of 10\n[a-z_]+ / template: .* \\([0-9]+\\.[0-9]{2} s\\)$")
                    .match(dialog->labelText())
                    .hasMatch());
        if (qEnvironmentVariableIsSet("GW_REFINE_ALL_SCREENSHOT")) { // the picture for the docs
            QImage picture = m_window->screenshot();
            QPainter painter(&picture);
            const QPixmap d = dialog->grab();
            painter.drawPixmap((picture.width() - d.width()) / 2, (picture.height() - d.height()) / 2, d);
            painter.end();
            QVERIFY(picture.save(qEnvironmentVariable("GW_REFINE_ALL_SCREENSHOT")));
        }
        QVERIFY(finished.wait(240000));
        QVERIFY2(ticks > 20, qPrintable(QString("%1 ticks").arg(ticks)));

        QCOMPARE(progress.count(), 10);
        QCOMPARE(progress.last().at(0).toInt(), 10);
        const QList<QVariant> end = finished.takeFirst();
        QCOMPARE(end.at(0).toInt(), 10); // refined
        QCOMPARE(end.at(1).toInt(), 10); // of
        QCOMPARE(end.at(2).toInt(), 10); // pass: every sample grasp
        QCOMPARE(end.at(3).toBool(), false);
        QCOMPARE(end.at(4).toString(), QString("Refined 10 of 10 grasps: 10 pass validation"));
        QCOMPARE(m_window->statusBar()->currentMessage(), QString("Refined 10 of 10 grasps: 10 pass validation"));
        QVERIFY(!m_refineAll->isRunning());
        QVERIFY(action->isEnabled());
        QTRY_VERIFY(!m_refineAll->progressDialog());

        for (const QString &name : kOrder) {
            const model::Grasp g = entry(name).grasps.at(0);
            QCOMPARE(g.provenance.method, std::string("refined"));
            QVERIFY2(g.validation.has_value(), qPrintable(name));
            QCOMPARE(g.validation->reason, kReasons.at(name.toStdString()));
            QCOMPARE(g.validation->passed, kReasons.at(name.toStdString()).empty());
            QVERIFY(g.quality.has_value());
            QCOMPARE(g.name, std::string("template"));
        }
        // One undo step, not saved until Save Database.
        QCOMPARE(m_controller->undoStack()->count(), steps + 1);
        QCOMPARE(m_controller->undoStack()->undoText(), QString("Refine 10 grasps"));
        QCOMPARE(m_document->undoStack()->count(), 0); // the database's step, not the world's
        QVERIFY(m_controller->database()->isDirty());
        const model::DatabaseEntry refinedPen = entry("pen");
        m_controller->undoStack()->undo();
        for (const model::DatabaseEntry &e : m_original)
            QVERIFY2(entry(QString::fromStdString(e.name)).grasps == e.grasps, e.name.c_str());
        m_controller->undoStack()->redo();
        QVERIFY(entry("pen").grasps == refinedPen.grasps);
        QString error;
        QVERIFY2(m_controller->save(&error), qPrintable(error));
        const model::Database reopened = model::Database::open(m_database.toStdString());
        QCOMPARE(reopened.find("scissors")->grasps.at(0).provenance.method, std::string("refined"));
        QVERIFY(reopened.find("scissors")->grasps.at(0).validation->passed);
    }

    void cancelStopsAfterTheGraspInProgressAndKeepsIt()
    {
        m_refineAll->setJobs(1);
        QSignalSpy progress(m_refineAll, &app::RefineAllController::progress);
        QSignalSpy finished(m_refineAll, &app::RefineAllController::finished);
        const int steps = m_controller->undoStack()->count();
        QVERIFY(m_refineAll->start());
        QVERIFY(progress.wait(60000)); // the first grasp ended; the second is under way
        QPushButton *cancel = m_refineAll->progressDialog()->findChild<QPushButton *>();
        QVERIFY(cancel);
        QCOMPARE(cancel->text(), QString("Cancel"));
        QTest::mouseClick(cancel, Qt::LeftButton);
        QVERIFY(!cancel->isEnabled());
        QCOMPARE(m_refineAll->progressDialog()->labelText(),
            QString("Cancelling: the grasps in progress finish and are kept…"));
        QVERIFY(finished.wait(60000));
        const QList<QVariant> end = finished.takeFirst();
        const int refined = end.at(0).toInt();
        QVERIFY2(refined >= 1 && refined <= 2, qPrintable(QString::number(refined))); // one worker
        QCOMPARE(progress.count(), refined);
        QCOMPARE(end.at(3).toBool(), true);
        QCOMPARE(end.at(4).toString(),
            QString("Refine All cancelled: refined %1 of 10 grasps, %2 pass validation")
                .arg(refined)
                .arg(passingAmongFirst(refined)));
        // The first grasps in the tree's order are refined, the others are as they were.
        for (int i = 0; i < kOrder.size(); ++i) {
            const model::Grasp g = entry(kOrder[i]).grasps.at(0);
            if (i < refined) {
                QCOMPARE(g.provenance.method, std::string("refined"));
                QCOMPARE(g.validation->reason, kReasons.at(kOrder[i].toStdString()));
            } else {
                QVERIFY2(g == m_original[std::size_t(i)].grasps.at(0), qPrintable(kOrder[i]));
            }
        }
        QCOMPARE(m_controller->undoStack()->count(), steps + 1);
        QCOMPARE(m_controller->undoStack()->undoText(), QString("Refine %1 grasps").arg(refined));
        m_controller->undoStack()->undo();
        QVERIFY(entry("pen").grasps == m_original[0].grasps);
    }

    void aGraspEditedWhileItRunsIsNotOverwritten()
    {
        m_refineAll->setJobs(2);
        QSignalSpy finished(m_refineAll, &app::RefineAllController::finished);
        QVERIFY(m_refineAll->start());
        QString error;
        QVERIFY2(m_controller->removeEntry("hinged_box", &error), qPrintable(error)); // the editor stays usable
        QVERIFY(finished.wait(240000));
        const QList<QVariant> end = finished.takeFirst();
        QCOMPARE(end.at(0).toInt(), 9);
        QCOMPARE(end.at(4).toString(),
            QString("Refined 9 of 10 grasps: 9 pass validation; 1 edited while it ran kept as they were"));
        QVERIFY(!m_controller->database()->find("hinged_box"));
        QCOMPARE(entry("capsule").grasps.at(0).provenance.method, std::string("refined"));
        // Undo takes back the refinement, then the deletion.
        m_controller->undoStack()->undo();
        QVERIFY(entry("capsule").grasps == m_original[3].grasps);
        m_controller->undoStack()->undo();
        QVERIFY(m_controller->database()->find("hinged_box"));
    }

    void refusesASecondBatchAndNeedsADatabase()
    {
        QVERIFY(m_refineAll->start());
        QString error;
        QVERIFY(!m_refineAll->start(&error));
        QCOMPARE(error, QString("a Refine All is running already"));
        QSignalSpy finished(m_refineAll, &app::RefineAllController::finished);
        m_refineAll->cancel();
        QVERIFY(finished.wait(60000));
        m_controller->undoStack()->clear();
        m_controller->close();
        QVERIFY(!m_window->findChild<QAction *>("actionDatabaseRefineAll")->isEnabled());
        QVERIFY(!m_refineAll->start(&error));
        QCOMPARE(error, QString("no database is open"));
    }
};

QTEST_MAIN(TestRefineAll)
#include "test_refine_all.moc"
