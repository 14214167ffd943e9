#include "database_controller.h"

#include "attempt.h"
#include "database_commands.h"
#include "database_refinement.h"
#include "document.h"
#include "refine_all_controller.h"

#include "model/descriptor.h"
#include "widgets/database_browser.h"
#include "widgets/database_model.h"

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
#include <QLineEdit>
#include <QLabel>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QStatusBar>
#include <QTimer>
#include <QUndoStack>

#include <filesystem>
#include <iostream>

namespace fs = std::filesystem;

namespace gw::app {

namespace {
constexpr int kMaxRecent = 10;
const char *kRecentKey = "recentDatabases";
const char *kBudgetKey = "database/cacheBudgetMB";
constexpr int kDefaultBudgetMB = 256;
constexpr double kMiB = 1024.0 * 1024.0;


bool fail(QString *error, const QString &message)
{
    if (error)
        *error = message;
    return false;
}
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
    m_dock->setObjectName("DatabaseDock");
    m_dock->setWidget(m_browser);
    m_dock->setMinimumWidth(340);
    window->addDockWidget(Qt::LeftDockWidgetArea, m_dock);
    m_dock->hide(); // until a database is opened (or View > Database, or the window's saved state)
    m_cacheLabel->setObjectName("DatabaseCacheLabel");
    window->statusBar()->addPermanentWidget(m_cacheLabel);
    m_refineAll = new RefineAllController(this, interactive);
    createMenu();

    connect(m_browser, &widgets::DatabaseBrowser::graspActivated, this,
        [this](const model::Grasp &, const QString &entry) {
            QString error;
            if (!loadGrasp(entry, m_browser->selectedGrasp(), &error))
                report(tr("Cannot load the grasp"), error);
        });
    connect(m_browser, &widgets::DatabaseBrowser::addRequested, this, &DatabaseController::addDialog);
    connect(m_browser, &widgets::DatabaseBrowser::refineAllRequested, m_refineAll->action(), &QAction::trigger);
    connect(m_browser, &widgets::DatabaseBrowser::renameRequested, this, [this](const QString &from, const QString &to) {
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
    m_recentMenu = menu->addMenu(tr("&Recent Databases"));
    m_recentMenu->setObjectName("RecentDatabasesMenu");
    menu->addSeparator();
    add(tr("&Save Database"), "actionDatabaseSave", [this] {
        QString error;
        if (!save(&error))
            report(tr("Cannot save the database"), error);
    }, true);
    add(tr("Save Database &As…"), "actionDatabaseSaveAs", &DatabaseController::saveAsDialog, true);
    add(tr("Re&vert Database"), "actionDatabaseRevert", [this] {
        if (!confirmDiscard())
            return;
        QString error;
        if (!revert(&error))
            report(tr("Cannot revert the database"), error);
    }, true);
    add(tr("&Close Database"), "actionDatabaseClose", [this] {
        if (confirmDiscard())
            close();
    }, true);
    menu->addSeparator();
    add(tr("&Add Grasp to Database…"), "actionDatabaseAddGrasp", &DatabaseController::addDialog, true)
        ->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_D));
    menu->addAction(m_refineAll->action());
    m_needDatabase << m_refineAll->action();
    menu->addSeparator();
    add(tr("Cache &Budget…"), "actionDatabaseCacheBudget", &DatabaseController::budgetDialog, false);
    updateRecentMenu();
    for (QAction *a : m_needDatabase)
        a->setEnabled(false);
}

QStringList DatabaseController::recentDatabases() const
{
    return m_settings->value(kRecentKey).toStringList();
}

void DatabaseController::addRecent(const QString &path)
{
    QStringList list = recentDatabases();
    const QString absolute = QFileInfo(path).absoluteFilePath();
    list.removeAll(absolute);
    list.prepend(absolute);
    while (list.size() > kMaxRecent)
        list.removeLast();
    m_settings->setValue(kRecentKey, list);
    updateRecentMenu();
}

void DatabaseController::updateRecentMenu()
{
    m_recentMenu->clear();
    const QStringList list = recentDatabases();
    for (const QString &path : list)
        m_recentMenu
            ->addAction(QFileInfo(path).fileName(), this,
                [this, path] {
                    if (!confirmDiscard())
                        return;
                    QString error;
                    if (!open(path, &error))
                        report(tr("Cannot open the database"), error);
                })
            ->setToolTip(path);
    if (!list.isEmpty()) {
        m_recentMenu->addSeparator();
        m_recentMenu->addAction(tr("Clear Menu"), this, [this] {
            m_settings->remove(kRecentKey);
            updateRecentMenu();
        });
    }
    m_recentMenu->setEnabled(!list.isEmpty());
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
        m_window->resizeDocks({m_dock}, {400}, Qt::Horizontal); // room for names three levels deep
    }
    for (QAction *a : m_needDatabase)
        a->setEnabled(m_database != nullptr);
    updateStatus();
    if (keepHistory)
        m_undoStack->setClean();
    emit databaseReplaced();
}

bool DatabaseController::open(const QString &path, QString *error)
{
    std::unique_ptr<model::Database> opened;
    if (!attempt([&] {
            opened = std::make_unique<model::Database>(
                model::Database::open(path.toStdString(), static_cast<std::size_t>(cacheBudgetMB()) << 20));
        }, error))
        return false;
    replace(std::move(opened));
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
    const fs::path handFile = hand->hand && !hand->hand->descriptionFile.empty() ? hand->hand->descriptionFile : hand->file;
    if (!attempt([&] {
            model::DatabaseOptions options;
            options.name = QFileInfo(path).completeBaseName().section('.', 0, 0).toStdString();
            created = std::make_unique<model::Database>(model::Database::create(path.toStdString(), handFile,
                hand->hand ? hand->hand->name : hand->name, options));
            created->save();
        }, error))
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
    m_browser->reload();
    updateStatus();
    m_window->statusBar()->showMessage(tr("Saved the database %1")
        .arg(QString::fromStdString(m_database->rootFile().filename().string())), 5000);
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
    if (!attempt([&] {
            model::DatabaseOptions options = m_database->options();
            options.name = m_database->name();
            copy = std::make_unique<model::Database>(model::Database::create(
                path.toStdString(), m_database->handFile(), m_database->handName(), options));
            for (const auto &[key, value] : m_database->metadata())
                copy->setMetadata(key, value);
            const fs::path from = fs::absolute(m_database->folder()), to = fs::absolute(copy->folder());
            for (model::DatabaseEntry &e : allEntries()) {
                if (!e.href.empty()) // hrefs are relative to the database's folder
                    e.href = (from / e.href).lexically_normal().lexically_relative(to.lexically_normal()).generic_string();
                copy->add(std::move(e));
            }
            copy->save();
        }, error))
        return false;
    replace(std::move(copy), true);
    addRecent(path);
    return true;
}

bool DatabaseController::revert(QString *error)
{
    if (!m_database)
        return fail(error, tr("no database is open"));
    const QString path = QString::fromStdString(m_database->isFolder() ? m_database->folder().string()
                                                                        : m_database->rootFile().string());
    std::unique_ptr<model::Database> opened;
    if (!attempt([&] {
            opened = std::make_unique<model::Database>(
                model::Database::open(path.toStdString(), static_cast<std::size_t>(cacheBudgetMB()) << 20));
        }, error))
        return false;
    replace(std::move(opened));
    return true;
}

void DatabaseController::close()
{
    replace(nullptr);
}

bool DatabaseController::push(const QString &text, const std::function<void(model::Database &)> &redo,
    const std::function<void(model::Database &)> &undo, const QString &redoEntry, const QString &undoEntry,
    QString *error)
{
    if (!m_database)
        return fail(error, tr("no database is open"));
    if (!attempt([&] { redo(*m_database); }, error))
        return false;
    m_undoStack->push(new DatabaseCommand(this, text, redo, undo, redoEntry, undoEntry));
    databaseEdited(redoEntry);
    return true;
}

void DatabaseController::databaseEdited(const QString &entry)
{
    m_browser->reload();
    if (!entry.isEmpty())
        m_browser->reveal(entry);
    updateStatus();
    emit databaseChanged();
}

void DatabaseController::reportEditFailure(const QString &what, const QString &message)
{
    report(tr("Cannot %1").arg(what), message);
}

bool DatabaseController::addCurrentGrasp(const QString &family, QString *error, QString *entryName)
{
    if (!m_database)
        return fail(error, tr("no database is open"));
    const model::GraspObject *object = m_document->object();
    if (!m_document->hand() || !object)
        return fail(error, tr("a grasp needs a hand and an object: load both first"));
    model::Grasp grasp = m_document->grasp();
    if (!m_database->handName().empty() && grasp.hand != m_database->handName())
        return fail(error, tr("the database is for the hand %1, the grasp is made with %2")
                               .arg(QString::fromStdString(m_database->handName()), QString::fromStdString(grasp.hand)));
    const std::string name = object->name;
    if (entryName)
        *entryName = QString::fromStdString(name);
    std::optional<model::DatabaseEntry> before;
    if (!attempt([&] { before = m_database->find(name); }, error))
        return false;
    grasp.name = "grasp " + std::to_string((before ? before->grasps.size() : 0) + 1);
    const QString text = tr("Add %1 to %2").arg(QString::fromStdString(grasp.name), QString::fromStdString(name));
    if (before) {
        const model::DatabaseEntry old = *before;
        return push(text, [name, grasp](model::Database &db) { db.addGrasp(name, grasp); },
            [old](model::Database &db) {
                db.remove(old.name);
                db.add(old);
            },
            QString::fromStdString(name), QString::fromStdString(name), error);
    }
    model::DatabaseEntry entry;
    entry.name = name;
    entry.family = family.trimmed().toStdString();
    entry.surface = object->surface;
    if (object->mass.mass > 0)
        entry.mass = object->mass.mass;
    const fs::path file = object->descriptionFile.empty() ? object->file : object->descriptionFile;
    entry.href = fs::absolute(file).lexically_normal().lexically_relative(fs::absolute(m_database->folder()).lexically_normal()).generic_string();
    entry.grasps.push_back(grasp);
    if (!attempt([&] { entry.descriptor = model::describeObject(*object, model::descriptorMethod(m_database->options().descriptor)); }, error))
        return false;
    return push(text, [entry](model::Database &db) { db.add(entry); },
        [name](model::Database &db) { db.remove(name); }, QString::fromStdString(name), QString(), error);
}

bool DatabaseController::renameEntry(const QString &from, const QString &to, QString *error)
{
    const std::string a = from.toStdString(), b = to.trimmed().toStdString();
    return push(tr("Rename %1 to %2").arg(from, to.trimmed()), [a, b](model::Database &db) { db.rename(a, b); },
        [a, b](model::Database &db) { db.rename(b, a); }, to.trimmed(), from, error);
}

bool DatabaseController::removeEntry(const QString &name, QString *error)
{
    if (!m_database)
        return fail(error, tr("no database is open"));
    std::optional<model::DatabaseEntry> before;
    if (!attempt([&] { before = m_database->find(name.toStdString()); }, error))
        return false;
    if (!before)
        return fail(error, tr("the database has no entry %1").arg(name));
    const model::DatabaseEntry old = *before;
    return push(tr("Delete %1").arg(name), [n = old.name](model::Database &db) { db.remove(n); },
        [old](model::Database &db) { db.add(old); }, QString(), name, error);
}

bool DatabaseController::moveEntry(const QString &name, const model::NodePath &leaf, QString *error)
{
    if (!m_database)
        return fail(error, tr("no database is open"));
    const std::string n = name.toStdString();
    // Undo moves it back to the leaf of an entry that shared its leaf (paths change as leaves empty).
    std::string sibling;
    std::optional<model::DatabaseEntry> old;
    if (!attempt([&] {
            old = m_database->find(n);
            if (const std::optional<model::NodePath> from = leafOf(*m_database, n))
                for (const model::DatabaseEntry &e : m_database->entries(*from))
                    if (e.name != n)
                        sibling = e.name;
        }, error))
        return false;
    if (!old)
        return fail(error, tr("the database has no entry %1").arg(name));
    return push(tr("Move %1").arg(name), [n, leaf](model::Database &db) { db.move(n, leaf); },
        [n, sibling, entry = *old](model::Database &db) {
            if (!sibling.empty())
                if (const std::optional<model::NodePath> back = leafOf(db, sibling)) {
                    db.move(n, *back);
                    return;
                }
            db.remove(n); // it was alone in its leaf: insert it again where the tree puts it
            db.add(entry);
        },
        name, name, error);
}

bool DatabaseController::setEntryGrasps(const QString &text,
    const std::vector<std::pair<std::string, std::vector<model::Grasp>>> &grasps, QString *error)
{
    if (!m_database)
        return fail(error, tr("no database is open"));
    using Grasps = std::vector<std::pair<std::string, std::vector<model::Grasp>>>;
    Grasps before;
    for (const auto &[name, list] : grasps) {
        std::optional<model::DatabaseEntry> entry;
        if (!attempt([&] { entry = m_database->find(name); }, error))
            return false;
        if (!entry)
            return fail(error, tr("the database has no entry %1").arg(QString::fromStdString(name)));
        before.emplace_back(name, entry->grasps);
    }
    auto set = [](Grasps g) {
        return [g = std::move(g)](model::Database &db) {
            for (const auto &[name, list] : g)
                db.setGrasps(name, list);
        };
    };
    const QString shown = grasps.size() == 1 ? QString::fromStdString(grasps.front().first) : QString();
    return push(text, set(grasps), set(std::move(before)), shown, shown, error);
}

bool DatabaseController::loadGrasp(const QString &entryName, int graspIndex, QString *error)
{
    if (!m_database)
        return fail(error, tr("no database is open"));
    std::optional<model::DatabaseEntry> entry;
    if (!attempt([&] { entry = m_database->find(entryName.toStdString()); }, error))
        return false;
    if (!entry)
        return fail(error, tr("the database has no entry %1").arg(entryName));
    if (graspIndex < 0 || graspIndex >= static_cast<int>(entry->grasps.size()))
        return fail(error, tr("%1 has no grasp %2").arg(entryName).arg(graspIndex + 1));
    if (!m_document->hand())
        return fail(error, tr("load the hand %1 to put a grasp on it").arg(QString::fromStdString(m_database->handName())));
    const model::Grasp &grasp = entry->grasps[static_cast<std::size_t>(graspIndex)];
    const QString graspName = grasp.name.empty() ? tr("grasp %1").arg(graspIndex + 1) : QString::fromStdString(grasp.name);
    const QString text = tr("Load %1 of %2").arg(graspName, entryName);
    QUndoStack *stack = m_document->undoStack();
    stack->beginMacro(text);
    // The grasp comes with its object: the entry's object file replaces the editor's object (at its
    // pose) unless it is that one already.
    QString objectError;
    if (!entry->href.empty()) {
        const fs::path file = fs::absolute(m_database->folder() / entry->href).lexically_normal();
        const model::GraspObject *object = m_document->object();
        auto same = [&](const fs::path &p) { return !p.empty() && fs::absolute(p).lexically_normal() == file; };
        if (!object || !(same(object->descriptionFile) || same(object->file))) {
            std::error_code ec;
            if (!fs::is_regular_file(file, ec))
                objectError = tr("%1: no such file; the grasp is put on the object in the editor")
                                  .arg(QString::fromStdString(file.string()));
            else
                m_document->replaceObject(QString::fromStdString(file.string()), &objectError);
        }
    }
    m_document->setGrasp(grasp, text);
    stack->endMacro();
    if (!objectError.isEmpty())
        m_window->statusBar()->showMessage(objectError, 10000);
    return true;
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
        out.emplace_back(node.path, tr("Leaf %1: %2").arg(path.isEmpty() ? tr("(root)") : path.join('.'), names.join(", ")));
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
    return tr("Cache %1 of %2 MB").arg(s.bytesUsed / kMiB, 0, 'f', 1).arg(static_cast<double>(s.budget) / kMiB, 0, 'f', 0);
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
                                 .arg(s.loadedSubtrees).arg(s.dirtySubtrees).arg(s.filesLoaded).arg(s.evictions));
}

void DatabaseController::report(const QString &title, const QString &message)
{
    m_window->statusBar()->showMessage(message, 10000);
    if (m_interactive)
        QMessageBox::warning(m_window, title, message);
    else
        std::cerr << "graspwright: " << message.toStdString() << std::endl;
}

bool DatabaseController::confirmDiscard()
{
    if (!isModified() || !m_interactive)
        return true;
    const auto answer = QMessageBox::warning(m_window, tr("Unsaved database changes"),
        tr("The database %1 has unsaved changes. Save them?").arg(QString::fromStdString(m_database->name())),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Save) {
        QString error;
        if (save(&error))
            return true;
        report(tr("Cannot save the database"), error);
        return false;
    }
    return answer == QMessageBox::Discard;
}

void DatabaseController::newDialog()
{
    if (!confirmDiscard())
        return;
    const QString path = QFileDialog::getSaveFileName(m_window, tr("New Database"), QString(),
        tr("Grasp databases (*.gwdb.xml);;Database folders (*)"));
    if (path.isEmpty())
        return;
    QString error;
    if (!create(path, &error))
        report(tr("Cannot create the database"), error);
}

void DatabaseController::openDialog()
{
    if (!confirmDiscard())
        return;
    const QString path = QFileDialog::getOpenFileName(m_window, tr("Open Database"), QString(),
        tr("Grasp databases (*.gwdb.xml index.xml);;All files (*)"));
    if (path.isEmpty())
        return;
    QString error;
    // index.xml stands for its folder.
    const QString target = QFileInfo(path).fileName() == "index.xml" ? QFileInfo(path).absolutePath() : path;
    if (!open(target, &error))
        report(tr("Cannot open the database"), error);
}

void DatabaseController::saveAsDialog()
{
    const QString path = QFileDialog::getSaveFileName(m_window, tr("Save Database As"), QString(),
        tr("Grasp databases (*.gwdb.xml);;Database folders (*)"));
    if (path.isEmpty())
        return;
    QString error;
    if (!saveAs(path, &error))
        report(tr("Cannot save the database"), error);
}

void DatabaseController::addDialog()
{
    if (!m_database)
        return;
    const model::GraspObject *object = m_document->object();
    if (!object) {
        report(tr("Cannot add the grasp"), tr("a grasp needs a hand and an object: load both first"));
        return;
    }
    const std::optional<model::DatabaseEntry> existing = m_database->find(object->name);
    QString family;
    if (!existing && m_interactive) {
        QDialog dialog(m_window);
        dialog.setWindowTitle(tr("Add Grasp to Database"));
        auto *families = new QComboBox(&dialog);
        families->setEditable(true);
        families->addItems(m_browser->families());
        families->setCurrentText(QString());
        families->lineEdit()->setPlaceholderText(tr("choose a family or type a new one"));
        auto *form = new QFormLayout(&dialog);
        form->addRow(tr("Object"), new QLabel(QString::fromStdString(object->name), &dialog));
        form->addRow(tr("Family"), families);
        auto *buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
        form->addRow(buttons);
        connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
        connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
        if (dialog.exec() != QDialog::Accepted)
            return;
        family = families->currentText();
    }
    QString error, entry;
    if (!addCurrentGrasp(family, &error, &entry))
        report(tr("Cannot add the grasp"), error);
    else
        m_window->statusBar()->showMessage(m_undoStack->undoText(), 5000);
}

void DatabaseController::moveDialog(const QString &entry)
{
    if (!m_interactive)
        return;
    const auto choices = leaves();
    QStringList labels;
    for (const auto &c : choices)
        labels << c.second;
    bool ok = false;
    const QString chosen = QInputDialog::getItem(m_window, tr("Move %1").arg(entry), tr("Into the leaf"), labels, 0, false, &ok);
    if (!ok)
        return;
    QString error;
    if (!moveEntry(entry, choices[static_cast<std::size_t>(labels.indexOf(chosen))].first, &error))
        report(tr("Cannot move %1").arg(entry), error);
}

void DatabaseController::budgetDialog()
{
    bool ok = false;
    const int mb = QInputDialog::getInt(m_window, tr("Database Cache Budget"),
        tr("Memory for subtrees read from a folder database (MB):"), cacheBudgetMB(), 1, 65536, 16, &ok);
    if (ok)
        setCacheBudgetMB(mb);
}

} // namespace gw::app
