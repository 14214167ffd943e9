#include "database/database_controller.h"

#include "window/recent_files.h"

#include "attempt.h"
#include "database/database_commands.h"
#include "database/database_refinement.h"
#include "database/refine_all_controller.h"
#include "editing/document.h"

#include "model/matching/descriptor.h"
#include "widgets/database/database_browser.h"
#include "widgets/database/database_model.h"

#include <QAction>
#include <QCloseEvent>
#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QStatusBar>
#include <QTimer>
#include <QUndoStack>

#include <algorithm>
#include <filesystem>
#include <iostream>

namespace fs = std::filesystem;

namespace gw::app {

namespace {
const char *kRecentKey = "recentDatabases";
const char *kBudgetKey = "database/cacheBudgetMB";
constexpr int kDefaultBudgetMB = 256;
constexpr double kMiB = 1024.0 * 1024.0;
} // namespace

DatabaseController::DatabaseController(Document *document, QSettings *settings, bool interactive, QMainWindow *window)
    : QObject(window)
    , m_document(document)
    , m_settings(settings)
    , m_interactive(interactive)
    , m_window(window)
    , m_undoStack(new QUndoStack(this))
    , m_browser(new widgets::DatabaseBrowser)
    , m_dock(new QDockWidget(tr("Database"), window))
    , m_cacheLabel(new QLabel(window))
{
    setObjectName("DatabaseController");
    // Each step keeps what it changed (a leaf's entries, grasps and all): the history keeps the
    // last steps only, so that a long session's memory stays flat (QSettings database/undoLimit).
    m_undoStack->setUndoLimit(std::max(1, m_settings->value("database/undoLimit", 100).toInt()));
    // Back where it was saved (a save, an undo to there, another database): nothing is unsaved.
    connect(m_undoStack, &QUndoStack::cleanChanged, this, [this](bool clean) {
        if (!clean)
            return;
        m_unsaved.clear();
        m_unsavedKnown = true;
    });
    m_dock->setObjectName("DatabaseDock");
    m_dock->setWidget(m_browser);
    m_dock->setMinimumWidth(340);
    window->addDockWidget(Qt::LeftDockWidgetArea, m_dock);
    m_dock->hide(); // until a database is opened (or View > Database, or the window's saved state)
    m_cacheLabel->setObjectName("DatabaseCacheLabel");
    window->statusBar()->addPermanentWidget(m_cacheLabel);
    m_refineAll = new RefineAllController(this, interactive);
    createMenu();

    connect(
        m_browser, &widgets::DatabaseBrowser::graspActivated, this, [this](const model::Grasp &, const QString &entry) {
            QString error;
            if (!loadGrasp(entry, m_browser->selectedGrasp(), &error))
                report(tr("Cannot load the grasp"), error);
        });
    connect(this, &DatabaseController::databaseEdited, m_browser, &widgets::DatabaseBrowser::follow);
    connect(m_browser, &widgets::DatabaseBrowser::addRequested, this, &DatabaseController::addDialog);
    connect(m_browser, &widgets::DatabaseBrowser::refineAllRequested, m_refineAll->action(), &QAction::trigger);
    connect(m_browser, &widgets::DatabaseBrowser::findSimilarRequested, this, [this] { m_findSimilar->trigger(); });
    connect(
        m_browser, &widgets::DatabaseBrowser::renameRequested, this, [this](const QString &from, const QString &to) {
            QString error;
            if (!renameEntry(from, to, &error))
                report(tr("Cannot rename %1").arg(from), error);
        });
    connect(m_browser, &widgets::DatabaseBrowser::moveRequested, this, &DatabaseController::moveDialog);
    connect(m_browser, &widgets::DatabaseBrowser::deleteRequested, this, [this](const QString &name) {
        QString error;
        if (!removeEntry(name, &error))
            report(tr("Cannot delete %1").arg(name), error);
    });
    connect(m_browser, &widgets::DatabaseBrowser::loadFailed, this,
        [this](const QString &message) { report(tr("Cannot read the database"), message); });
    // Expanding reads subtree files: the cache use follows.
    connect(m_browser->model(), &QAbstractItemModel::rowsInserted, this, &DatabaseController::updateStatus);
    auto *timer = new QTimer(this); // loads and evictions happen as the tree is browsed
    timer->setInterval(1000);
    connect(timer, &QTimer::timeout, this, &DatabaseController::updateStatus);
    timer->start();
    window->installEventFilter(this);
    connect(m_undoStack, &QUndoStack::cleanChanged, this, [this](bool clean) { emit modifiedChanged(!clean); });
    updateStatus();
}

bool DatabaseController::isModified() const
{
    return m_database && !m_undoStack->isClean();
}

bool DatabaseController::eventFilter(QObject *watched, QEvent *event)
{
    if (watched == m_window && event->type() == QEvent::Close && !confirmDiscard()) {
        event->ignore();
        return true;
    }
    return QObject::eventFilter(watched, event);
}

DatabaseController::~DatabaseController()
{
    delete m_refineAll; // waits for a batch that runs, while the database is still here
}

bool DatabaseController::isDatabasePath(const QString &path)
{
    if (path.endsWith(".gwdb.xml", Qt::CaseInsensitive))
        return true;
    const QFileInfo info(path);
    return info.isDir() || (info.fileName() == "index.xml" && QFileInfo(info.dir(), "index.xml").isFile());
}

void DatabaseController::createMenu()
{
    QMenu *file = m_window->menuBar()->findChild<QMenu *>("FileMenu");
    if (!file)
        file = m_window->menuBar()->addMenu(tr("&File"));
    auto *menu = new QMenu(tr("&Database"), file);
    menu->setObjectName("DatabaseMenu");
    QAction *quit = m_window->findChild<QAction *>("actionQuit");
    if (quit && file->actions().contains(quit)) {
        file->insertMenu(quit, menu);
        file->insertSeparator(quit);
    } else {
        file->addMenu(menu);
    }
    auto add = [&](const QString &text, const char *name, auto slot, bool needsDatabase) {
        QAction *a = menu->addAction(text, this, slot);
        a->setObjectName(name);
        if (needsDatabase)
            m_needDatabase << a;
        return a;
    };
    add(tr("&New Database…"), "actionDatabaseNew", &DatabaseController::newDialog, false);
    add(tr("&Open Database…"), "actionDatabaseOpen", &DatabaseController::openDialog, false);
    QMenu *recent = menu->addMenu(tr("&Recent Databases"));
    recent->setObjectName("RecentDatabasesMenu");
    m_recent = new RecentFiles(
        m_settings, kRecentKey, recent,
        [this](const QString &path) {
            if (!confirmDiscard())
                return;
            QString error;
            if (!open(path, &error))
                report(tr("Cannot open the database"), error);
        },
        this);
    menu->addSeparator();
    add(
        tr("&Save Database"), "actionDatabaseSave",
        [this] {
            QString error;
            if (!save(&error))
                report(tr("Cannot save the database"), error);
        },
        true);
    add(tr("Save Database &As…"), "actionDatabaseSaveAs", &DatabaseController::saveAsDialog, true);
    add(
        tr("Re&vert Database"), "actionDatabaseRevert",
        [this] {
            if (!confirmDiscard())
                return;
            QString error;
            if (!revert(&error))
                report(tr("Cannot revert the database"), error);
        },
        true);
    add(
        tr("&Close Database"), "actionDatabaseClose",
        [this] {
            if (confirmDiscard())
                close();
        },
        true);
    menu->addSeparator();
    add(tr("&Add Grasp to Database…"), "actionDatabaseAddGrasp", &DatabaseController::addDialog, true)
        ->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_D));
    m_findSimilar = add(tr("&Find Similar…"), "actionFindSimilar", &DatabaseController::findSimilarDialog, true);
    m_findSimilar->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_F));
    m_findSimilar->setToolTip(tr("Propose grasps from the objects of the database most like the one being edited"));
    menu->addAction(m_refineAll->action());
    m_needDatabase << m_refineAll->action();
    menu->addSeparator();
    add(tr("&Export Grasps…"), "actionDatabaseExport", &DatabaseController::exportDialog, true)
        ->setToolTip(tr("Write the database's grasps as MoveIt YAML, Simox XML, DexGraspBench arrays or ACRONYM HDF5"));
    add(tr("&Import Grasps…"), "actionDatabaseImport", &DatabaseController::importDialog, true)
        ->setToolTip(tr("Add grasps from those formats to the entries of their objects"));
    menu->addSeparator();
    add(tr("Cache &Budget…"), "actionDatabaseCacheBudget", &DatabaseController::budgetDialog, false);
    for (QAction *a : m_needDatabase)
        a->setEnabled(false);
}

QStringList DatabaseController::recentDatabases() const
{
    return m_recent->files();
}

void DatabaseController::addRecent(const QString &path)
{
    m_recent->add(path);
}

void DatabaseController::replace(std::unique_ptr<model::Database> database, bool keepHistory)
{
    if (!keepHistory) {
        ++m_generation; // undo steps of the database before no longer apply
        m_undoStack->clear();
    }
    m_browser->setDatabase(nullptr);
    m_database = std::move(database);
    if (m_database)
        m_database->setCacheBudget(static_cast<std::size_t>(cacheBudgetMB()) << 20);
    m_browser->setDatabase(m_database.get());
    if (m_database && m_dock->isHidden()) {
        m_dock->show();
        m_window->resizeDocks({ m_dock }, { 400 }, Qt::Horizontal); // room for names three levels deep
    }
    for (QAction *a : m_needDatabase)
        a->setEnabled(m_database != nullptr);
    updateStatus();
    if (keepHistory)
        m_undoStack->setClean();
    emit databaseReplaced();
}

bool DatabaseController::load(const QString &path, QString *error)
{
    std::unique_ptr<model::Database> opened;
    if (!attempt(
            [&] {
                opened = std::make_unique<model::Database>(
                    model::Database::open(path.toStdString(), static_cast<std::size_t>(cacheBudgetMB()) << 20));
            },
            error))
        return false;
    replace(std::move(opened));
    return true;
}

bool DatabaseController::open(const QString &path, QString *error)
{
    if (!load(path, error))
        return false;
    addRecent(path);
    // An editor with nothing in it gets the database's hand, so its grasps have a hand to go on.
    if (!m_document->hand() && !m_document->isModified()) {
        QString handError;
        const QString hand = QString::fromStdString(m_database->handFile().string());
        if (QFileInfo(hand).isFile() && !m_document->open(hand, &handError))
            m_window->statusBar()->showMessage(handError, 10000);
    }
    m_window->statusBar()->showMessage(tr("Opened the database %1").arg(QFileInfo(path).fileName()), 5000);
    return true;
}

bool DatabaseController::create(const QString &path, QString *error)
{
    const model::Body *hand = m_document->hand();
    if (!hand)
        return fail(error, tr("a new database is for the hand being edited: load a hand first"));
    std::unique_ptr<model::Database> created;
    const fs::path handFile
        = hand->hand && !hand->hand->descriptionFile.empty() ? hand->hand->descriptionFile : hand->file;
    if (!attempt(
            [&] {
                model::DatabaseOptions options;
                options.name = QFileInfo(path).completeBaseName().section('.', 0, 0).toStdString();
                created = std::make_unique<model::Database>(model::Database::create(
                    path.toStdString(), handFile, hand->hand ? hand->hand->name : hand->name, options));
                created->save();
            },
            error))
        return false;
    replace(std::move(created));
    addRecent(path);
    return true;
}

bool DatabaseController::save(QString *error)
{
    if (!m_database)
        return fail(error, tr("no database is open"));
    if (!attempt([&] { m_database->save(); }, error))
        return false;
    m_undoStack->setClean();
    emit databaseEdited({ widgets::DatabaseChange::Kind::Saved, {}, {} }); // its files and counts
    updateStatus();
    m_window->statusBar()->showMessage(
        tr("Saved the database %1").arg(QString::fromStdString(m_database->rootFile().filename().string())), 5000);
    emit databaseChanged();
    return true;
}

std::vector<model::DatabaseEntry> DatabaseController::allEntries() const
{
    return m_database ? app::allEntries(*m_database) : std::vector<model::DatabaseEntry>{};
}

bool DatabaseController::saveAs(const QString &path, QString *error)
{
    if (!m_database)
        return fail(error, tr("no database is open"));
    std::unique_ptr<model::Database> copy;
    if (!attempt(
            [&] {
                model::DatabaseOptions options = m_database->options();
                options.name = m_database->name();
                copy = std::make_unique<model::Database>(model::Database::create(
                    path.toStdString(), m_database->handFile(), m_database->handName(), options));
                for (const auto &[key, value] : m_database->metadata())
                    copy->setMetadata(key, value);
                const fs::path from = fs::absolute(m_database->folder()), to = fs::absolute(copy->folder());
                for (model::DatabaseEntry &e : allEntries()) {
                    if (!e.href.empty()) // hrefs are relative to the database's folder
                        e.href = (from / e.href)
                                     .lexically_normal()
                                     .lexically_relative(to.lexically_normal())
                                     .generic_string();
                    copy->add(std::move(e));
                }
                copy->save();
            },
            error))
        return false;
    replace(std::move(copy), true);
    addRecent(path);
    return true;
}

bool DatabaseController::revert(QString *error)
{
    if (!m_database)
        return fail(error, tr("no database is open"));
    const QString path = QString::fromStdString(
        m_database->isFolder() ? m_database->folder().string() : m_database->rootFile().string());
    return load(path, error);
}

void DatabaseController::close()
{
    replace(nullptr);
}

std::vector<std::pair<model::NodePath, QString>> DatabaseController::leaves() const
{
    std::vector<std::pair<model::NodePath, QString>> out;
    if (!m_database)
        return out;
    const std::optional<model::NodeInfo> root = m_database->root();
    std::vector<model::NodeInfo> stack;
    if (root)
        stack.push_back(*root);
    while (!stack.empty()) {
        const model::NodeInfo node = stack.back();
        stack.pop_back();
        if (!node.leaf) {
            std::vector<model::NodeInfo> kids = m_database->children(node.path);
            stack.insert(stack.end(), kids.rbegin(), kids.rend());
            continue;
        }
        QStringList path, names;
        for (int i : node.path)
            path << QString::number(i + 1);
        for (const model::DatabaseEntry &e : m_database->entries(node.path))
            names << QString::fromStdString(e.name);
        out.emplace_back(
            node.path, tr("Leaf %1: %2").arg(path.isEmpty() ? tr("(root)") : path.join('.'), names.join(", ")));
    }
    return out;
}

int DatabaseController::cacheBudgetMB() const
{
    return m_settings->value(kBudgetKey, kDefaultBudgetMB).toInt();
}

void DatabaseController::setCacheBudgetMB(int megabytes)
{
    megabytes = std::max(1, megabytes);
    m_settings->setValue(kBudgetKey, megabytes);
    if (m_database)
        m_database->setCacheBudget(static_cast<std::size_t>(megabytes) << 20);
    updateStatus();
}

QString DatabaseController::cacheText() const
{
    if (!m_database)
        return {};
    const model::CacheStats s = m_database->cacheStats();
    return tr("Cache %1 of %2 MB")
        .arg(s.bytesUsed / kMiB, 0, 'f', 1)
        .arg(static_cast<double>(s.budget) / kMiB, 0, 'f', 0);
}

void DatabaseController::updateStatus()
{
    m_cacheLabel->setVisible(m_database != nullptr);
    if (!m_database)
        return;
    m_cacheLabel->setText(cacheText());
    const model::CacheStats s = m_database->cacheStats();
    m_cacheLabel->setToolTip(tr("%1 subtree files in memory (%2 changed, kept until saved), %3 read since "
                                "opening, %4 dropped to stay in budget")
                                 .arg(s.loadedSubtrees)
                                 .arg(s.dirtySubtrees)
                                 .arg(s.filesLoaded)
                                 .arg(s.evictions));
}

} // namespace gw::app
