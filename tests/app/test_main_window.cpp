// The main window with the bundled sample: slider edits are undoable, a drag is one step, saves are
// real, bad files leave the document alone, and settings persist.
#include "database/database_controller.h"
#include "editing/document.h"
#include "editing/document_history.h"
#include "widget_helpers.h"
#include "window/main_window.h"

#include "widgets/database/database_browser.h"
#include "widgets/panels/joint_panel.h"
#include "widgets/viewport/viewport.h"

#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QSettings>
#include <QSlider>
#include <QStyle>
#include <QStyleOptionSlider>
#include <QTemporaryDir>
#include <QTest>
#include <QTreeView>
#include <QUndoStack>
#include <QUndoView>

using namespace gw;

class TestMainWindow : public QObject {
    Q_OBJECT

private:
    const QString m_sample = QStringLiteral(GW_RESOURCES "/samples/pen_grasp.gwworld.xml");
    QTemporaryDir m_dir;
    std::unique_ptr<QSettings> m_settings;
    std::unique_ptr<app::Document> m_document;
    std::unique_ptr<app::MainWindow> m_window;

    int qIndex(const char *joint) { return m_document->jointIndex(joint); }
    double value(const char *joint) { return m_document->hand()->state.q[qIndex(joint)]; }

    /// A drag of `moves` mouse moves along a slider, `dx` pixels each, then back by `back` pixels.
    void drag(QSlider *slider, int moves, int dx, int back = 0)
    {
        const QPoint start = test::sliderHandleCentre(slider);
        QTest::mousePress(slider, Qt::LeftButton, {}, start);
        QPoint p = start;
        for (int i = 0; i < moves; ++i) {
            p += QPoint(i < moves / 2 || back == 0 ? dx : -dx, 0);
            QTest::mouseMove(slider, p);
        }
        QTest::mouseRelease(slider, Qt::LeftButton, {}, p);
    }

private slots:
    void init()
    {
        QVERIFY(m_dir.isValid());
        QFile::remove(m_dir.filePath("settings.ini"));
        m_settings = std::make_unique<QSettings>(m_dir.filePath("settings.ini"), QSettings::IniFormat);
        m_document = std::make_unique<app::Document>(model::PackagePath{});
        m_window = std::make_unique<app::MainWindow>(m_document.get(), m_settings.get(), false);
        m_window->resize(1100, 700);
        m_window->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
        QVERIFY(m_window->openFile(m_sample));
    }

    void cleanup()
    {
        m_window.reset();
        m_document.reset();
        m_settings.reset();
    }

    void sampleShowsHandAndSliders()
    {
        QCOMPARE(m_window->jointPanel()->rowCount(), 7);
        QCOMPARE(m_window->windowTitle(), QStringLiteral("pen_grasp.gwworld.xml[*] — Graspwright"));
        QVERIFY(!m_window->isWindowModified());
        QCOMPARE(value("finger_1_distal_joint"), 1.1944);
        QSlider *s = m_window->jointPanel()->slider(qIndex("finger_1_distal_joint"));
        QCOMPARE(s->value(), 684); // 1.1944 rad = 68.4 degrees
    }

    void editUndoActsOnTheDocumentInFocus()
    {
        // The sample database, saved as a copy to edit; a rename of it and a joint edit of the world.
        auto *database = m_window->findChild<app::DatabaseController *>();
        QString error;
        QVERIFY2(database->open(QStringLiteral(GW_RESOURCES "/databases/sample"), &error), qPrintable(error));
        QVERIFY2(database->saveAs(m_dir.filePath("copy"), &error), qPrintable(error));
        const std::string name = database->database()->name();
        QVERIFY2(database->renameEntry("capsule", "pill", &error), qPrintable(error));
        const double knuckle = value("knuckle");
        m_document->setJointValue(qIndex("knuckle"), knuckle + 0.2);
        QCOMPARE(database->undoStack()->count(), 1);
        QCOMPARE(m_document->undoStack()->count(), 1);
        // Each document's own mark in the title.
        QCOMPARE(m_window->windowTitle(),
            QString("pen_grasp.gwworld.xml[*] · %1* — Graspwright").arg(QString::fromStdString(name)));
        QVERIFY(m_window->isWindowModified());

        m_window->activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(m_window.get()));
        app::DocumentHistory *history = m_window->history();
        QAction *undo = m_window->findChild<QAction *>("actionUndo");
        QVERIFY(undo);
        QCOMPARE(history->active(), app::DocumentHistory::Document::World);
        QCOMPARE(history->label()->text(), QString("History of the world: pen_grasp.gwworld.xml"));
        QCOMPARE(undo->text(), QString("&Undo Set knuckle"));

        // The Database dock in focus: Edit > Undo undoes the rename, and the world keeps its edit.
        database->browser()->findChild<QTreeView *>()->setFocus();
        QTRY_COMPARE(history->active(), app::DocumentHistory::Document::Database);
        QCOMPARE(history->label()->text(), QString("History of the database: %1").arg(QString::fromStdString(name)));
        QCOMPARE(undo->text(), QString("&Undo Rename capsule to pill"));
        // Clicking in the History panel keeps the document it shows.
        history->panel()->findChild<QUndoView *>()->setFocus();
        QTest::qWait(10);
        QCOMPARE(history->active(), app::DocumentHistory::Document::Database);
        undo->trigger();
        QVERIFY(database->database()->find("capsule"));
        QVERIFY(!database->isModified());
        QCOMPARE(value("knuckle"), knuckle + 0.2);
        QCOMPARE(m_window->windowTitle(),
            QString("pen_grasp.gwworld.xml[*] · %1 — Graspwright").arg(QString::fromStdString(name)));

        // The joints in focus: the world's step, and the database stays as it is.
        m_window->jointPanel()->slider(qIndex("knuckle"))->setFocus();
        QTRY_COMPARE(history->active(), app::DocumentHistory::Document::World);
        undo->trigger();
        QCOMPARE(value("knuckle"), knuckle);
        QVERIFY(database->database()->find("capsule"));
        QVERIFY(!m_window->isWindowModified());
    }

    void dragOfHundredMovesIsOneUndoStep()
    {
        QSlider *slider = m_window->jointPanel()->slider(qIndex("thumb_proximal_joint"));
        const Eigen::VectorXd start = m_document->hand()->state.q;
        drag(slider, 100, 1);
        QCOMPARE(m_document->undoStack()->count(), 1);
        QVERIFY(value("thumb_proximal_joint") > start[qIndex("thumb_proximal_joint")]);
        QVERIFY(m_window->isWindowModified());
        m_document->undoStack()->undo();
        QCOMPARE(m_document->hand()->state.q, start); // exactly
        QVERIFY(!m_window->isWindowModified());
        m_document->undoStack()->redo();
        QVERIFY(value("thumb_proximal_joint") > start[qIndex("thumb_proximal_joint")]);
    }

    void twoDragsAreTwoSteps()
    {
        QSlider *slider = m_window->jointPanel()->slider(qIndex("knuckle"));
        drag(slider, 10, 2);
        drag(slider, 10, 2);
        QCOMPARE(m_document->undoStack()->count(), 2);
    }

    void dragBackToTheStartLeavesNoStep()
    {
        QSlider *slider = m_window->jointPanel()->slider(qIndex("finger_2_proximal_joint"));
        const double before = value("finger_2_proximal_joint");
        const int start = slider->sliderPosition();
        slider->setSliderDown(true); // what a press on the handle does
        for (int p : { start + 50, start + 120, start + 60, start })
            slider->setSliderPosition(p);
        slider->setSliderDown(false);
        QCOMPARE(value("finger_2_proximal_joint"), before); // exactly, not the slider's rounding of it
        QCOMPARE(m_document->undoStack()->count(), 0);
    }

    void documentEditsMergeOnlyWithinOneDrag()
    {
        const int q = qIndex("thumb_distal_joint");
        const double start = value("thumb_distal_joint");
        m_document->setJointValue(q, 0.7, 42);
        m_document->setJointValue(q, 0.8, 42);
        QCOMPARE(m_document->undoStack()->count(), 1);
        m_document->setJointValue(q, start, 42);
        QCOMPARE(m_document->undoStack()->count(), 0); // back to the start: obsolete
        m_document->setJointValue(q, 0.7, 0);
        m_document->setJointValue(q, 0.8, 0);
        QCOMPARE(m_document->undoStack()->count(), 2);
        m_document->setJointValue(q, 99.0, 0); // clamped to the 90 degree limit
        QCOMPARE(value("thumb_distal_joint"), M_PI / 2);
    }

    void spinBoxEditIsOneStepAndSaves()
    {
        QDoubleSpinBox *spin = m_window->jointPanel()->spinBox(qIndex("finger_1_proximal_joint"));
        test::typeInto(spin, "30");
        QCOMPARE(m_document->undoStack()->count(), 1);
        QVERIFY(qAbs(value("finger_1_proximal_joint") - 30 * M_PI / 180) < 1e-12);

        const QString out = m_dir.filePath("edited.gwworld.xml");
        QVERIFY(m_window->saveFile(out));
        QVERIFY(!m_window->isWindowModified());
        QCOMPARE(m_window->windowTitle(), QStringLiteral("edited.gwworld.xml[*] — Graspwright"));

        app::Document reloaded{ model::PackagePath{} };
        QString error;
        QVERIFY2(reloaded.open(out, &error), qPrintable(error));
        QCOMPARE(reloaded.hand()->state.q, m_document->hand()->state.q);
    }

    void badFileKeepsTheDocument()
    {
        const QString bad = m_dir.filePath("bad.gwworld.xml");
        QVERIFY(test::writeFile(bad,
            "<?xml version=\"1.0\"?>\n<world xmlns=\"http://graspwright.org/xml/1\" "
            "version=\"1\">\n<hand/>\n</world>\n"));
        QVERIFY(!m_window->openFile(bad));
        QCOMPARE(m_document->filePath(), m_sample);
        QVERIFY(m_document->hand());
        QCOMPARE(m_window->jointPanel()->rowCount(), 7);
    }

    void recentFilesAndGeometryPersist()
    {
        QCOMPARE(m_window->recentFiles(), QStringList{ QFileInfo(m_sample).absoluteFilePath() });
        m_window->resize(1150, 820);
        m_window->close();
        m_settings->sync();
        QVERIFY(m_settings->contains("mainWindow/geometry"));

        app::Document other{ model::PackagePath{} };
        app::MainWindow again(&other, m_settings.get(), false);
        QCOMPARE(again.recentFiles(), QStringList{ QFileInfo(m_sample).absoluteFilePath() });
        QCOMPARE(again.size(), QSize(1150, 820));
        auto *recent = again.menuBar()->findChild<QMenu *>("RecentMenu");
        QVERIFY(recent);
        QCOMPARE(recent->actions().first()->text(), QStringLiteral("pen_grasp.gwworld.xml"));
    }

    void screenshotHasTheWindowSize()
    {
        const QImage shot = m_window->screenshot();
        QCOMPARE(shot.size(), m_window->size() * m_window->devicePixelRatio());
        // The viewport part is the 3D view, not a blank widget.
        const QRect area = m_window->viewport()->geometry();
        const QImage view = shot.copy(area);
        QVERIFY(view.pixelColor(view.width() / 2, view.height() / 2) != view.pixelColor(2, 2));
    }
};

QTEST_MAIN(TestMainWindow)
#include "test_main_window.moc"
