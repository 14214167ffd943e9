// The database browser in the main window, as a supervisor uses it: a database of real objects is
// browsed as it loads, filtered, a stored grasp goes onto the hand, the grasp being edited goes into a
// new family, rename and delete are undone and redone, and what is saved reopens entry for entry.
#include "database/database_controller.h"
#include "editing/document.h"
#include "widget_helpers.h"
#include "window/main_window.h"

#include "model/bodies/object.h"
#include "model/database/database.h"
#include "model/matching/descriptor.h"
#include "widgets/database/database_browser.h"
#include "widgets/database/database_model.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDialog>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QRegularExpression>
#include <QSettings>
#include <QSortFilterProxyModel>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QTextBrowser>
#include <QTimer>
#include <QTreeView>
#include <QUndoStack>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>

using namespace gw;
namespace fs = std::filesystem;

namespace {

const QString kWorld = QStringLiteral(GW_RESOURCES "/samples/pen_grasp.gwworld.xml");

/// A stored grasp of the trident hand for an object (fingertip or whole hand).
model::Grasp storedGrasp(const std::string &hand, const std::string &type, double lift)
{
    model::Grasp g;
    g.name = "grasp 1";
    g.type = type;
    g.hand = hand;
    g.wrist = Eigen::Translation3d(0.01, -0.02, 0.12 + lift) * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ());
    g.joints = { { "knuckle", 0.25 }, { "finger_1_proximal_joint", 0.4 + lift } };
    g.contacts.push_back({ "finger_1", "", Eigen::Vector3d(0.01, 0, 0.02), Eigen::Vector3d(-1, 0, 0), 1.5, true, {} });
    g.provenance = { "tester", "2026-12-13T12:00:00Z", "supervised", "" };
    return g;
}

/// Field by field, so that a difference says where it is.
bool sameEntry(const model::DatabaseEntry &a, const model::DatabaseEntry &b)
{
    return a.name == b.name && a.family == b.family && a.descriptor == b.descriptor && a.href == b.href
        && a.shape.has_value() == b.shape.has_value() && a.surface.friction == b.surface.friction
        && a.surface.soft == b.surface.soft && a.surface.stiffness == b.surface.stiffness
        && a.surface.fragile == b.surface.fragile && a.mass == b.mass && a.grasps == b.grasps;
}

std::vector<model::DatabaseEntry> sortedEntries(std::vector<model::DatabaseEntry> entries)
{
    std::sort(entries.begin(), entries.end(), [](const auto &a, const auto &b) { return a.name < b.name; });
    return entries;
}

} // namespace

class TestDatabaseBrowser : public QObject {
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    std::unique_ptr<QSettings> m_settings;
    std::unique_ptr<app::Document> m_document;
    std::unique_ptr<app::MainWindow> m_window;
    app::DatabaseController *m_controller = nullptr;
    QString m_database;
    std::string m_hand;

    widgets::DatabaseBrowser *browser() { return m_controller->browser(); }
    QAbstractItemModel *view() { return browser()->view()->model(); }

    /// Every entry row the view shows, by name, expanding as a user would.
    QStringList visibleEntries()
    {
        QStringList names;
        std::vector<QModelIndex> stack{ QModelIndex() };
        while (!stack.empty()) {
            const QModelIndex parent = stack.back();
            stack.pop_back();
            if (view()->canFetchMore(parent))
                view()->fetchMore(parent);
            for (int r = 0; r < view()->rowCount(parent); ++r) {
                const QModelIndex i = view()->index(r, 0, parent);
                if (i.data(widgets::DatabaseModel::KindRole).toInt() == widgets::DatabaseModel::EntryKind)
                    names << i.data().toString();
                else
                    stack.push_back(i);
            }
        }
        names.sort();
        return names;
    }

private slots:
    void initTestCase()
    {
        // A folder database of five bundled objects, two to a leaf, a file per subtree: the browser
        // has branches to expand and files to read.
        app::Document probe{ model::PackagePath{} };
        QString error;
        QVERIFY2(probe.open(kWorld, &error), qPrintable(error));
        m_hand = probe.grasp().hand;
        m_database = m_dir.filePath("objects");
        model::DatabaseOptions options;
        options.name = "objects";
        options.leafCapacity = 2;
        options.nodeCapacity = 2;
        options.splitEntries = 2;
        model::Database db = model::Database::create(
            m_database.toStdString(), GW_RESOURCES "/hands/trident/trident.gwhand.xml", m_hand, options);
        const struct {
            const char *name, *file, *family, *type;
        } objects[] = { { "golf_ball", "golf_ball/golf_ball.gwobject.xml", "ball", "fingertip" },
            { "tennis_ball", "tennis_ball/tennis_ball.gwobject.xml", "ball", "whole-hand" },
            { "capsule", "capsule/capsule.gwobject.xml", "capsule", "fingertip" },
            { "barbell", "barbell/barbell.gwobject.xml", "dumbbell", "whole-hand" },
            { "scissors", "scissors/scissors.urdf", "tool", "fingertip" } };
        double lift = 0.0;
        for (const auto &o : objects) {
            const model::GraspObject object = model::loadObject(std::string(GW_RESOURCES "/objects/") + o.file);
            model::DatabaseEntry e;
            e.name = o.name;
            e.family = o.family;
            e.href = (fs::path(GW_RESOURCES "/objects") / o.file)
                         .lexically_relative(fs::path(m_database.toStdString()))
                         .generic_string();
            e.descriptor = model::describeObject(object);
            e.surface = object.surface;
            e.grasps.push_back(storedGrasp(m_hand, o.type, lift += 0.01));
            db.add(std::move(e));
        }
        db.save();
    }

    void init()
    {
        m_settings = std::make_unique<QSettings>(m_dir.filePath("settings.ini"), QSettings::IniFormat);
        m_settings->clear();
        m_document = std::make_unique<app::Document>(model::PackagePath{});
        m_window = std::make_unique<app::MainWindow>(m_document.get(), m_settings.get(), false);
        m_window->resize(1400, 900);
        m_window->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
        QVERIFY(m_window->openFile(kWorld));
        m_controller = m_window->findChild<app::DatabaseController *>();
        QVERIFY(m_controller);
    }

    void cleanup()
    {
        m_window.reset();
        m_document.reset();
    }

    void treeLoadsAsItIsExpandedWithCounts()
    {
        QString error;
        QVERIFY2(m_controller->open(m_database, &error), qPrintable(error));
        const model::Database &db = *m_controller->database();
        QCOMPARE(db.size(), std::size_t(5));
        QCOMPARE(db.cacheStats().filesLoaded, std::size_t(0)); // only the index is read
        qulonglong top = 0;
        for (int r = 0; r < view()->rowCount(); ++r)
            top += view()->index(r, widgets::DatabaseModel::CountColumn).data().toULongLong();
        QCOMPARE(top, qulonglong(5));
        QVERIFY(view()->rowCount() >= 2);
        QVERIFY(view()->hasChildren(view()->index(0, 0)));
        QCOMPARE(view()->rowCount(view()->index(0, 0)), 0); // not read yet
        browser()->view()->expand(view()->index(0, 0));
        QTRY_VERIFY(view()->rowCount(view()->index(0, 0)) > 0); // read when the view lays it out
        QVERIFY(db.cacheStats().filesLoaded > 0);
        QCOMPARE(visibleEntries(), (QStringList{ "barbell", "capsule", "golf_ball", "scissors", "tennis_ball" }));
        // An entry counts its grasps; its type column says of which kind.
        QVERIFY(browser()->reveal("tennis_ball"));
        const QModelIndex entry = browser()->view()->currentIndex();
        QCOMPARE(entry.siblingAtColumn(widgets::DatabaseModel::CountColumn).data().toInt(), 1);
        QCOMPARE(entry.siblingAtColumn(widgets::DatabaseModel::TypeColumn).data().toString(), QString("whole-hand"));
        QCOMPARE(entry.siblingAtColumn(widgets::DatabaseModel::FamilyColumn).data().toString(), QString("ball"));
        QVERIFY(browser()->preview()->toPlainText().contains("tennis_ball"));
        QVERIFY(
            QRegularExpression("^Cache \\d+\\.\\d of 256 MB$").match(m_controller->cacheLabel()->text()).hasMatch());
    }

    void filtersByNameAndGraspType()
    {
        QString error;
        QVERIFY2(m_controller->open(m_database, &error), qPrintable(error));
        browser()->filterEdit()->setText("ball");
        QCOMPARE(visibleEntries(), (QStringList{ "golf_ball", "tennis_ball" }));
        browser()->typeBox()->setCurrentIndex(browser()->typeBox()->findData("whole-hand"));
        QCOMPARE(visibleEntries(), (QStringList{ "tennis_ball" }));
        browser()->filterEdit()->clear();
        QCOMPARE(visibleEntries(), (QStringList{ "barbell", "tennis_ball" }));
        browser()->filterEdit()->setText("TOOL"); // a family, any case
        browser()->typeBox()->setCurrentIndex(0);
        QCOMPARE(visibleEntries(), (QStringList{ "scissors" }));
    }

    void selectingAGraspPutsItOnTheHand()
    {
        QString error;
        QVERIFY2(m_controller->open(m_database, &error), qPrintable(error));
        const model::Grasp stored = m_controller->database()->find("capsule")->grasps[0];
        const int before = m_document->undoStack()->count();
        QVERIFY(browser()->reveal("capsule"));
        const QModelIndex grasp = view()->index(0, 0, browser()->view()->currentIndex());
        browser()->view()->setCurrentIndex(grasp);              // as a click does
        QCOMPARE(m_document->undoStack()->count(), before + 1); // one step
        const model::Grasp now = m_document->grasp();
        QVERIFY(now.wrist.isApprox(stored.wrist, 1e-12));
        QCOMPARE(now.joints.at("knuckle"), 0.25);
        QCOMPARE(now.type, std::string("fingertip"));
        QCOMPARE(m_document->contacts()[0].force, 1.5);
        QVERIFY(browser()->preview()->toPlainText().contains("supervised by tester"));
        QCOMPARE(m_document->object()->name, std::string("capsule")); // the grasp came with its object
        m_document->undoStack()->undo();
        QVERIFY(!m_document->grasp().wrist.isApprox(stored.wrist, 1e-6));
        QCOMPARE(m_document->object()->name, std::string("pen"));
    }

    void addRenameDeleteUndoSaveReopen()
    {
        const QString copy = m_dir.filePath("edited");
        QString error;
        QVERIFY2(m_controller->open(m_database, &error), qPrintable(error));
        QVERIFY2(m_controller->saveAs(copy, &error), qPrintable(error));
        const std::vector<model::DatabaseEntry> original = sortedEntries(m_controller->allEntries());
        QCOMPARE(original.size(), std::size_t(5));
        QUndoStack *undo = m_controller->undoStack(); // the database's own history
        const int base = undo->count();

        // The pen being edited goes into a family that is not there yet.
        const model::Grasp edited = m_document->grasp();
        QString entry;
        QVERIFY2(m_controller->addCurrentGrasp("writing", &error, &entry), qPrintable(error));
        QCOMPARE(entry, QString("pen"));
        QCOMPARE(undo->count(), base + 1);
        std::optional<model::DatabaseEntry> pen = m_controller->database()->find("pen");
        QVERIFY(pen);
        QCOMPARE(pen->family, std::string("writing"));
        QVERIFY(!pen->href.empty() && pen->href.find("pen.gwobject.xml") != std::string::npos);
        QCOMPARE(pen->descriptor.size(), std::size_t(m_controller->database()->dimensions()));
        QCOMPARE(pen->grasps.size(), std::size_t(1));
        QVERIFY(pen->grasps[0].wrist.isApprox(edited.wrist, 0));
        QCOMPARE(pen->grasps[0].joints, edited.joints);
        QCOMPARE(pen->grasps[0].contacts, edited.contacts);
        QCOMPARE(pen->grasps[0].provenance.method, std::string("supervised"));
        QCOMPARE(browser()->selectedEntry(), QString("pen")); // the browser shows what was added
        QVERIFY(browser()->families().contains("writing"));
        undo->undo();
        QVERIFY(!m_controller->database()->find("pen"));
        undo->redo();
        QCOMPARE(m_controller->database()->find("pen")->grasps, pen->grasps);

        // A second grasp of the same object goes to its entry.
        QVERIFY2(m_controller->addCurrentGrasp("ignored", &error), qPrintable(error));
        QCOMPARE(m_controller->database()->find("pen")->grasps.size(), std::size_t(2));
        undo->undo();
        QVERIFY(sameEntry(*m_controller->database()->find("pen"), *pen));

        QVERIFY2(m_controller->renameEntry("capsule", "pill", &error), qPrintable(error));
        QVERIFY(m_controller->database()->find("pill") && !m_controller->database()->find("capsule"));
        QCOMPARE(browser()->selectedEntry(), QString("pill"));
        undo->undo();
        QVERIFY(m_controller->database()->find("capsule") && !m_controller->database()->find("pill"));
        undo->redo();
        undo->undo();

        QVERIFY(!m_controller->renameEntry("capsule", "golf_ball", &error)); // a name in use
        QVERIFY(!error.isEmpty());
        QCOMPARE(undo->count(), base + 2);

        QVERIFY2(m_controller->removeEntry("scissors", &error), qPrintable(error));
        QVERIFY(!m_controller->database()->find("scissors"));
        QCOMPARE(m_controller->database()->size(), std::size_t(5));
        undo->undo();
        QVERIFY(sameEntry(*m_controller->database()->find("scissors"), original[3]));
        undo->redo();
        undo->undo();

        // Moving to another leaf and back.
        const auto leaves = m_controller->leaves();
        QVERIFY(leaves.size() >= 2);
        QVERIFY2(m_controller->moveEntry("barbell", leaves.back().first, &error), qPrintable(error));
        undo->undo();
        QVERIFY(sameEntry(*m_controller->database()->find("barbell"), original[0]));

        // Saved and read again: the original entries and the pen, each as it was.
        QVERIFY(m_controller->database()->isDirty());
        QVERIFY2(m_controller->save(&error), qPrintable(error));
        QVERIFY(!m_controller->database()->isDirty());
        std::vector<model::DatabaseEntry> expected = original;
        expected.push_back(*pen);
        expected = sortedEntries(expected);
        const std::vector<model::DatabaseEntry> saved = sortedEntries(m_controller->allEntries());
        QVERIFY2(m_controller->open(copy, &error), qPrintable(error));
        const std::vector<model::DatabaseEntry> reopened = sortedEntries(m_controller->allEntries());
        QCOMPARE(reopened.size(), expected.size());
        for (std::size_t i = 0; i < expected.size(); ++i) {
            QCOMPARE(reopened[i].name, expected[i].name);
            QVERIFY2(sameEntry(reopened[i], expected[i]), expected[i].name.c_str());
            QVERIFY2(sameEntry(saved[i], expected[i]), expected[i].name.c_str());
        }
        QVERIFY(m_controller->database()->check().empty());
    }

    void everyEditUndoneLeavesTheFilesByteForByte()
    {
        const QString copy = m_dir.filePath("exact");
        QString error;
        QVERIFY2(m_controller->open(m_database, &error), qPrintable(error));
        QVERIFY2(m_controller->saveAs(copy, &error), qPrintable(error));
        auto files = [&] {
            std::map<std::string, std::string> out;
            for (const auto &e : fs::recursive_directory_iterator(copy.toStdString()))
                if (e.is_regular_file()) {
                    std::ifstream in(e.path(), std::ios::binary);
                    out[e.path().filename().string()]
                        = std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
                }
            return out;
        };
        const auto before = files();
        QVERIFY(before.size() > 2); // the index, names.xml and subtree files
        QUndoStack *undo = m_controller->undoStack();
        const int base = undo->count();
        const auto leaves = m_controller->leaves();
        QVERIFY2(m_controller->moveEntry("barbell", leaves.back().first, &error), qPrintable(error));
        QVERIFY2(m_controller->renameEntry("capsule", "pill", &error), qPrintable(error));
        QVERIFY2(m_controller->moveEntry("golf_ball", m_controller->leaves().front().first, &error), qPrintable(error));
        QVERIFY2(m_controller->removeEntry("scissors", &error), qPrintable(error));
        QVERIFY2(m_controller->addCurrentGrasp("writing", &error), qPrintable(error));
        QVERIFY2(m_controller->removeEntry("tennis_ball", &error), qPrintable(error));
        QCOMPARE(undo->count(), base + 6);
        QVERIFY(!m_controller->removeEntry("tennis_ball", &error)); // refused: the stack stays
        QCOMPARE(error, QString("the database has no entry 'tennis_ball'"));
        QCOMPARE(undo->count(), base + 6);
        QVERIFY2(m_controller->save(&error), qPrintable(error));
        QVERIFY(files() != before);
        while (undo->index() > base) {
            undo->undo();
            QVERIFY(m_controller->database()->check().empty()); // names.xml's filters hold what came back
        }
        QCOMPARE(browser()->selectedEntry(), QString("barbell")); // the browser follows the undo
        QVERIFY2(m_controller->save(&error), qPrintable(error));
        QVERIFY(files() == before);
        QVERIFY(m_controller->database()->check().empty());
    }

    void afterSaveAsUndoIsTheInverseByName()
    {
        // The copy's tree is built anew: there the steps made before Save As undo by name.
        QString error;
        QVERIFY2(m_controller->open(m_database, &error), qPrintable(error));
        QVERIFY2(m_controller->saveAs(m_dir.filePath("before-copy"), &error), qPrintable(error));
        QVERIFY2(m_controller->removeEntry("scissors", &error), qPrintable(error));
        QVERIFY2(m_controller->renameEntry("capsule", "pill", &error), qPrintable(error));
        const auto leaves = m_controller->leaves();
        QVERIFY2(m_controller->moveEntry("barbell", leaves.back().first, &error), qPrintable(error));
        QVERIFY2(m_controller->saveAs(m_dir.filePath("after-copy"), &error), qPrintable(error));
        QUndoStack *undo = m_controller->undoStack();
        QCOMPARE(undo->count(), 3);
        undo->undo(); // the move: the entries stay as they are
        undo->undo();
        undo->undo();
        model::Database *db = m_controller->database();
        QVERIFY(db->find("capsule") && !db->find("pill"));
        QVERIFY(db->find("scissors") && db->find("barbell"));
        QCOMPARE(db->size(), std::size_t(5));
        QVERIFY(db->check().empty());
        undo->redo();
        undo->redo();
        QVERIFY(!db->find("scissors") && db->find("pill"));
        QCOMPARE(db->size(), std::size_t(4));
    }

    void renameTypedInTheTreeAndDeleteKey()
    {
        QString error;
        QVERIFY2(m_controller->open(m_database, &error), qPrintable(error));
        QVERIFY(browser()->reveal("capsule"));
        const QModelIndex at = browser()->view()->currentIndex();
        QVERIFY(view()->flags(at) & Qt::ItemIsEditable);
        view()->setData(at, "pill"); // what the in-place editor commits
        QVERIFY(m_controller->database()->find("pill"));
        QCOMPARE(browser()->selectedEntry(), QString("pill"));
        QCOMPARE(m_controller->undoStack()->undoText(), QString("Rename capsule to pill"));
        QCOMPARE(m_document->undoStack()->count(), 0); // not the world's
        browser()->view()->setFocus();
        QTest::keyClick(browser()->view(), Qt::Key_Delete);
        QVERIFY(!m_controller->database()->find("pill"));
        m_controller->undoStack()->undo();
        m_controller->undoStack()->undo();
        QVERIFY(m_controller->database()->find("capsule"));
        QCOMPARE(m_controller->database()->size(), std::size_t(5));
    }

    void revertingStartsTheDatabasesHistoryAnew()
    {
        QString error;
        QVERIFY2(m_controller->open(m_database, &error), qPrintable(error));
        QVERIFY2(m_controller->removeEntry("capsule", &error), qPrintable(error));
        QVERIFY(m_controller->isModified());
        QCOMPARE(m_controller->undoStack()->count(), 1);
        QVERIFY2(m_controller->revert(&error), qPrintable(error));
        QVERIFY(m_controller->database()->find("capsule")); // reverted
        QCOMPARE(m_controller->undoStack()->count(), 0);    // the delete belonged to the database before
        QVERIFY(!m_controller->isModified());
        m_controller->undoStack()->undo();
        QCOMPARE(m_controller->database()->size(), std::size_t(5));
        QVERIFY(!m_controller->database()->isDirty());
    }

    void malformedDatabaseKeepsThePreviousOpen()
    {
        QString error;
        QVERIFY2(m_controller->open(m_database, &error), qPrintable(error));
        const QString bad = m_dir.filePath("bad.gwdb.xml");
        QVERIFY(test::writeFile(bad,
            "<?xml version=\"1.0\"?>\n<database xmlns=\"http://graspwright.org/xml/1\" version=\"1\">\n  "
            "<leaf>\n</database>\n"));
        QVERIFY(!m_window->openFile(bad)); // File > Open takes databases too
        QVERIFY(!m_controller->open(bad, &error));
        QVERIFY2(
            QRegularExpression("^.*bad\\.gwdb\\.xml:\\d+:\\d+: \\S.*$").match(error).hasMatch(), qPrintable(error));
        QVERIFY(m_controller->database());
        QCOMPARE(QString::fromStdString(m_controller->database()->name()), QString("objects"));
        QCOMPARE(visibleEntries().size(), 5);
        QVERIFY(!m_controller->recentDatabases().contains(QFileInfo(bad).absoluteFilePath()));
        QVERIFY(m_controller->recentDatabases().contains(QFileInfo(m_database).absoluteFilePath()));
    }

    void cacheBudgetIsASetting()
    {
        QString error;
        QVERIFY2(m_controller->open(m_database, &error), qPrintable(error));
        m_controller->setCacheBudgetMB(64);
        QCOMPARE(m_settings->value("database/cacheBudgetMB").toInt(), 64);
        QCOMPARE(m_controller->database()->cacheStats().budget, std::size_t(64) << 20);
        QVERIFY(m_controller->cacheLabel()->text().endsWith("of 64 MB"));
        QVERIFY2(m_controller->open(m_database, &error), qPrintable(error)); // kept for the next one
        QCOMPARE(m_controller->database()->cacheStats().budget, std::size_t(64) << 20);
    }

    void newDatabaseForTheHandBeingEdited()
    {
        const QString path = m_dir.filePath("new.gwdb.xml");
        QString error;
        QVERIFY2(m_controller->create(path, &error), qPrintable(error));
        QVERIFY(QFileInfo(path).isFile()); // written at once
        QCOMPARE(m_controller->database()->size(), std::size_t(0));
        QCOMPARE(m_controller->database()->handName(), m_hand);
        QCOMPARE(view()->rowCount(), 0);
        QVERIFY2(m_controller->addCurrentGrasp("writing", &error), qPrintable(error));
        QCOMPARE(visibleEntries(), QStringList{ "pen" });
        QVERIFY2(m_controller->save(&error), qPrintable(error));
        QVERIFY2(m_controller->open(path, &error), qPrintable(error));
        QCOMPARE(m_controller->database()->find("pen")->family, std::string("writing"));
        // Both are in File > Database > Recent Databases, the last first.
        const QStringList recent = m_controller->recentDatabases();
        QCOMPARE(recent.first(), QFileInfo(path).absoluteFilePath());
        auto *menu = m_window->findChild<QMenu *>("RecentDatabasesMenu");
        QVERIFY(menu && menu->isEnabled());
        QCOMPARE(menu->actions().first()->text(), QString("new.gwdb.xml"));
    }

    void addDialogChoosesOrTypesAFamily()
    {
        // The window as a user has it: dialogs are shown.
        m_window.reset();
        m_window = std::make_unique<app::MainWindow>(m_document.get(), m_settings.get(), true);
        m_window->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
        m_controller = m_window->findChild<app::DatabaseController *>();
        const QString path = m_dir.filePath("dialog.gwdb.xml");
        QString error;
        QVERIFY2(m_controller->create(path, &error), qPrintable(error));
        QStringList offered;
        QTimer::singleShot(0, this, [&offered] {
            auto *dialog = qobject_cast<QDialog *>(QApplication::activeModalWidget());
            QVERIFY(dialog);
            auto *family = dialog->findChild<QComboBox *>();
            QVERIFY(family && family->isEditable());
            for (int i = 0; i < family->count(); ++i)
                offered << family->itemText(i);
            family->setCurrentText("writing");
            dialog->accept();
        });
        m_window->findChild<QAction *>("actionDatabaseAddGrasp")->trigger();
        QVERIFY(offered.isEmpty()); // a new database has no families yet
        QCOMPARE(m_controller->database()->find("pen")->family, std::string("writing"));
        // The pen has its entry now: another grasp goes there without asking.
        m_window->findChild<QAction *>("actionDatabaseAddGrasp")->trigger();
        QCOMPARE(m_controller->database()->find("pen")->grasps.size(), std::size_t(2));
        QCOMPARE(m_window->statusBar()->currentMessage(), QString("Add grasp 2 to pen"));
    }

    void bundledSampleOpens()
    {
        const QString sample = QStringLiteral(GW_RESOURCES "/databases/sample");
        if (!QFileInfo(sample).isDir())
            QSKIP("no bundled sample database yet");
        QString error;
        QVERIFY(m_window->openFile(sample));
        QVERIFY(m_controller->database()->size() > 0);
        QCOMPARE(m_document->object()->name, std::string("pen")); // the world stays
        QCOMPARE(qsizetype(visibleEntries().size()), qsizetype(m_controller->database()->size()));
    }
};

QTEST_MAIN(TestDatabaseBrowser)
#include "test_database_browser.moc"
