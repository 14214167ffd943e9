// Grasp > Find Similar on the bundled sample database: an unseen marker is matched to the pen, the
// dialog shows the candidates with thumbnails and why each matched, and Use Grasp puts the
// transferred, refined grasp in the editor as one undo step; a hand the database was not made for
// is refused with a sentence saying so.
#include "database/database_controller.h"
#include "database/find_similar_dialog.h"
#include "editing/document.h"
#include "window/main_window.h"

#include "sample_window.h"

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QMenu>
#include <QPushButton>
#include <QStatusBar>
#include <QTableWidget>
#include <QTest>
#include <QTextBrowser>
#include <QTimer>
#include <QToolButton>
#include <QUndoStack>

#include <filesystem>

using namespace gw;
namespace fs = std::filesystem;

namespace {

const QString kWorld = QStringLiteral(GW_RESOURCES "/samples/pen_grasp.gwworld.xml");
const QString kSample = QStringLiteral(GW_RESOURCES "/databases/sample");
const QString kMarker = QStringLiteral(GW_SHARED_DATA "/objects/large_marker_ycb040/model.urdf");

} // namespace

class TestFindSimilar : public QObject {
    Q_OBJECT

private:
    test::SampleWindow m_app;
    app::Document *m_document = nullptr;
    app::MainWindow *m_window = nullptr;
    app::DatabaseController *m_controller = nullptr;

private slots:
    void init()
    {
        if (!fs::exists(kMarker.toStdString()))
            QSKIP("the shared YCB marker is not there");
        QVERIFY(m_app.open(kWorld));
        m_document = m_app.document.get();
        m_window = m_app.window.get();
        m_controller = m_app.controller;
        QString error;
        QVERIFY2(m_document->replaceObject(kMarker, &error), qPrintable(error));
        QVERIFY2(m_controller->open(kSample, &error), qPrintable(error));
    }

    void cleanup() { m_app.close(); }

    void theMarkerMatchesThePenAndSaysWhy()
    {
        model::QueryResult r;
        QString error;
        QVERIFY2(m_controller->findSimilar(3, &r, &error), qPrintable(error));
        QCOMPARE(r.hits.size(), std::size_t(3));
        QCOMPARE(QString::fromStdString(r.hits[0].entry.family), QString("pen"));
        const auto &components = m_controller->database()->components();
        QCOMPARE(r.hits[0].components.size(), components.size());
        double sum = 0;
        for (double c : r.hits[0].components)
            sum += c;
        QVERIFY(std::abs(sum - r.hits[0].distance) < 1e-9);
        for (std::size_t i = 1; i < r.hits.size(); ++i)
            QVERIFY(r.hits[i].distance >= r.hits[i - 1].distance);
    }

    void useGraspPutsTheTransferredRefinedGraspInTheEditorAsOneUndoStep()
    {
        QAction *action = m_window->findChild<QAction *>("actionFindSimilar");
        QVERIFY(action && action->isEnabled());
        QVERIFY(m_window->findChild<QMenu *>("GraspMenu")->actions().contains(action));
        const int steps = m_document->undoStack()->count();
        const int databaseSteps = m_controller->undoStack()->count();
        bool seen = false;
        QTimer::singleShot(0, this, [&] {
            auto *dialog = qobject_cast<app::FindSimilarDialog *>(QApplication::activeModalWidget());
            QVERIFY(dialog);
            seen = true;
            QTableWidget *table = dialog->table();
            QCOMPARE(table->rowCount(), 5);
            QCOMPARE(table->item(0, 0)->text(), QString("pen"));
            QCOMPARE(table->item(0, 1)->text(), QString("pen"));
            QVERIFY(!table->item(0, 0)->icon().isNull()); // the thumbnail
            const QString breakdown = dialog->breakdown()->toPlainText();
            for (const char *part :
                { "size", "proportions", "d2", "angle", "distance-angle", "surface", "articulation" })
                QVERIFY2(breakdown.contains(part), part);
            if (const QByteArray dir = qgetenv("GW_SCREENSHOT_DIR"); !dir.isEmpty())
                dialog->grab().save(QString::fromUtf8(dir) + "/find_similar.png");
            QVERIFY(dialog->refineBox()->isChecked());
            dialog->findChild<QPushButton *>("FindSimilarUse")->click();
        });
        action->trigger();
        QVERIFY(seen);
        QCOMPARE(m_document->undoStack()->count(), steps + 1);
        QCOMPARE(m_document->undoStack()->undoText(), QString("Grasp from Similar 'pen'"));
        QCOMPARE(m_controller->undoStack()->count(), databaseSteps); // the database is not edited
        const QString message = m_window->statusBar()->currentMessage();
        QVERIFY2(message.startsWith("Grasp from 'pen'") && message.endsWith("refined, it holds"), qPrintable(message));
        const model::Grasp g = m_document->grasp();
        QVERIFY(g.validation && g.validation->passed);
        m_document->undoStack()->undo();
        QCOMPARE(m_document->undoStack()->count(), steps + 1);
        QCOMPARE(m_document->undoStack()->index(), steps);
    }

    void theDocksButtonOpensTheSameDialog()
    {
        auto *button = m_window->findChild<QToolButton *>("DatabaseFindSimilarButton");
        QVERIFY(button && button->isEnabled());
        bool seen = false;
        QTimer::singleShot(0, this, [&] {
            auto *dialog = qobject_cast<app::FindSimilarDialog *>(QApplication::activeModalWidget());
            QVERIFY(dialog);
            seen = true;
            dialog->reject();
        });
        const int steps = m_document->undoStack()->count();
        button->click();
        QVERIFY(seen);
        QCOMPARE(m_document->undoStack()->count(), steps); // cancelled: nothing changed
    }

    void anotherHandIsRefused()
    {
        QString error;
        QVERIFY2(m_document->loadHand(GW_RESOURCES "/hands/parallel_gripper/parallel_gripper.urdf", &error),
            qPrintable(error));
        model::QueryResult r;
        QVERIFY(!m_controller->findSimilar(3, &r, &error));
        QCOMPARE(error, QString("the database holds grasps of the hand 'trident', the editor has 'parallel_gripper'"));
    }
};

QTEST_MAIN(TestFindSimilar)
#include "test_find_similar.moc"
