#include "recovery/recovery.h"

#include "database/database_controller.h"
#include "editing/document.h"

#include "model/database/database_journal.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLockFile>
#include <QSaveFile>
#include <QStandardPaths>
#include <QTimer>
#include <QUndoStack>

#include <unistd.h>

#include <algorithm>
#include <exception>

namespace gw::app {

namespace {

constexpr int kEditsPerWrite = 10;
const char *kSession = "session.json";
const char *kJournal = "database.gwdb.xml";

std::unique_ptr<QLockFile> lockOf(const QString &folder)
{
    auto lock = std::make_unique<QLockFile>(QDir(folder).filePath("lock"));
    lock->setStaleLockTime(0); // stale only when its process is gone, however long it has run
    return lock;
}

std::optional<RecoverySession> readSession(const QString &folder)
{
    QFile file(QDir(folder).filePath(kSession));
    if (!file.open(QIODevice::ReadOnly))
        return std::nullopt;
    const QJsonObject o = QJsonDocument::fromJson(file.readAll()).object();
    RecoverySession s;
    s.folder = folder;
    s.state = o.value("state").toString();
    s.written = QDateTime::fromString(o.value("written").toString(), Qt::ISODateWithMs);
    s.worldModified = o.value("worldModified").toBool();
    s.world = o.value("world").toString();
    s.database = o.value("database").toString();
    s.databaseEdits = o.value("databaseEdits").toInt();
    if (s.state.isEmpty() || s.state.contains('/') || (!s.worldModified && s.database.isEmpty()))
        return std::nullopt;
    return s;
}

} // namespace

QString RecoverySession::describe() const
{
    QStringList parts;
    if (worldModified)
        parts << QCoreApplication::translate("Recovery", "the world %1")
                     .arg(world.isEmpty() ? QCoreApplication::translate("Recovery", "untitled")
                                          : QFileInfo(world).fileName());
    if (!database.isEmpty()) {
        const QString edits = databaseEdits == 1
            ? QCoreApplication::translate("Recovery", "1 edit")
            : QCoreApplication::translate("Recovery", "%1 edits").arg(databaseEdits);
        parts << QCoreApplication::translate("Recovery", "%1 of the database %2")
                     .arg(edits, QFileInfo(database).fileName());
    }
    return QCoreApplication::translate("Recovery", "%1, kept at %2")
        .arg(parts.join(QCoreApplication::translate("Recovery", " and ")),
            written.toLocalTime().toString("yyyy-MM-dd hh:mm:ss"));
}

Recovery::Recovery(Document *document, DatabaseController *database, QObject *parent)
    : QObject(parent)
    , m_document(document)
    , m_database(database)
    , m_timer(new QTimer(this))
{
    static int runs = 0; // windows of one process (tests make several) each get a folder
    m_folder = QDir(root()).filePath(
        QString("%1-%2-%3").arg(::getpid()).arg(QDateTime::currentMSecsSinceEpoch()).arg(++runs));
    QDir().mkpath(m_folder);
    m_lock = lockOf(m_folder);
    m_lock->tryLock(0);
    m_timer->setInterval(60 * 1000);
    connect(m_timer, &QTimer::timeout, this, [this] {
        if (m_editsSinceWrite > 0)
            write();
    });
    m_timer->start();
    for (QUndoStack *stack : { m_document->undoStack(), m_database->undoStack() }) {
        connect(stack, &QUndoStack::indexChanged, this, &Recovery::edited);
        // A save makes what was kept stale: keep the state as it now is at once.
        connect(stack, &QUndoStack::cleanChanged, this, [this](bool clean) {
            if (clean)
                write();
        });
    }
}

Recovery::~Recovery()
{
    m_lock->unlock();
    QDir(m_folder).removeRecursively(); // a run that ends normally leaves nothing to recover
}

QString Recovery::root()
{
    return QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation)).filePath("recovery");
}

int Recovery::intervalSeconds() const
{
    return m_timer->interval() / 1000;
}

void Recovery::setIntervalSeconds(int seconds)
{
    m_timer->setInterval(std::max(1, seconds) * 1000);
}

void Recovery::edited()
{
    if (++m_editsSinceWrite >= kEditsPerWrite)
        write();
}

bool Recovery::write(QString *error)
{
    auto fail = [&](const QString &message) {
        if (error)
            *error = message;
        emit failed(message);
        return false;
    };
    m_editsSinceWrite = 0;
    if (!m_document || !m_database)
        return true; // the window is closing
    const bool world = m_document->isModified();
    const std::optional<std::vector<model::DatabaseEdit>> edits = m_database->unsavedEdits();
    const bool database = edits && !edits->empty();
    if (!world && !database) {
        QFile::remove(QDir(m_folder).filePath(kSession));
        clearStates({});
        if (m_database->isModified() && !edits)
            return fail(tr("the database's unsaved edits cannot be kept for recovery: its history no longer "
                           "reaches its last save"));
        return true;
    }
    const QString state = QString("state-%1").arg(++m_state);
    const QString stateFolder = QDir(m_folder).filePath(state);
    QDir(stateFolder).removeRecursively();
    QDir().mkpath(stateFolder);
    try {
        if (world)
            m_document->writeRecovery(stateFolder);
        if (database)
            model::writeDatabaseJournal(
                QDir(stateFolder).filePath(kJournal).toStdString(), *m_database->database(), *edits);
    } catch (const std::exception &e) {
        QDir(stateFolder).removeRecursively();
        return fail(tr("the unsaved edits cannot be kept for recovery: %1").arg(QString::fromStdString(e.what())));
    }
    QJsonObject o;
    o["state"] = state;
    o["written"] = QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs);
    o["worldModified"] = world;
    o["world"] = m_document->filePath();
    o["database"] = database ? m_database->path() : QString();
    o["databaseEdits"] = database ? static_cast<int>(edits->size()) : 0;
    QSaveFile session(QDir(m_folder).filePath(kSession)); // the commit point: renamed over the last
    if (!session.open(QIODevice::WriteOnly) || session.write(QJsonDocument(o).toJson()) < 0 || !session.commit()) {
        QDir(stateFolder).removeRecursively();
        return fail(
            tr("the unsaved edits cannot be kept for recovery: %1: %2").arg(session.fileName(), session.errorString()));
    }
    clearStates(state);
    ++m_writes;
    return true;
}

void Recovery::clearStates(const QString &keep)
{
    for (const QString &name : QDir(m_folder).entryList({ "state-*" }, QDir::Dirs | QDir::NoDotAndDotDot))
        if (name != keep)
            QDir(QDir(m_folder).filePath(name)).removeRecursively();
}

std::vector<RecoverySession> Recovery::abandoned()
{
    std::vector<RecoverySession> out;
    const QDir dir(root());
    for (const QString &name : dir.entryList(QDir::Dirs | QDir::NoDotAndDotDot)) {
        const QString folder = dir.filePath(name);
        std::unique_ptr<QLockFile> lock = lockOf(folder);
        if (!lock->tryLock(0))
            continue; // a run that lives (this one too)
        lock->unlock();
        if (std::optional<RecoverySession> s = readSession(folder))
            out.push_back(std::move(*s));
        else
            QDir(folder).removeRecursively(); // ended with nothing unsaved
    }
    std::sort(out.begin(), out.end(),
        [](const RecoverySession &a, const RecoverySession &b) { return a.written > b.written; });
    return out;
}

bool Recovery::restore(const RecoverySession &session, QString *error)
{
    const QString state = QDir(session.folder).filePath(session.state);
    if (session.worldModified && !m_document->restoreRecovery(state, session.world, error))
        return false;
    if (!session.database.isEmpty()) {
        model::DatabaseJournal journal;
        try {
            journal = model::readDatabaseJournal(QDir(state).filePath(kJournal).toStdString());
        } catch (const std::exception &e) {
            if (error)
                *error = QString::fromStdString(e.what());
            return false;
        }
        if (!m_database->restoreEdits(session.database, journal.edits, error))
            return false;
    }
    // Kept as this run's before the session goes, so that no moment holds them nowhere.
    if (!write(error))
        return false;
    discard(session);
    return true;
}

void Recovery::discard(const RecoverySession &session)
{
    QDir(session.folder).removeRecursively();
}

} // namespace gw::app
