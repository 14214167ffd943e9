#pragma once
// The recovery of unsaved edits: a run's unsaved world and database edits kept on disk as it goes,
// and offered back by the next start after a run that ended without closing (a crash, a kill).

#include <QDateTime>
#include <QObject>
#include <QPointer>
#include <QString>

#include <memory>
#include <vector>

class QLockFile;
class QTimer;

namespace gw::app {

class DatabaseController;
class Document;

/// What a run left unsaved when it ended without closing.
struct RecoverySession {
    QString folder;             ///< its recovery folder
    QDateTime written;          ///< when its edits were last kept
    QString state;              ///< the folder of its last whole state, inside `folder`
    bool worldModified = false; ///< the world had unsaved edits
    QString world;              ///< the world's file ("" for an untitled world)
    QString database;           ///< the database with unsaved edits, its folder or file ("" for none)
    int databaseEdits = 0;      ///< the edits by name its journal holds

    /// "the world pen_grasp.gwworld.xml and 3 edits of the database sample, kept at 12:04".
    QString describe() const;
};

/// Every `intervalSeconds` (a minute) and on every tenth edit of the world or of the database, and
/// at once when either is saved, the unsaved edits go to this run's folder under the application's
/// data folder (recovery/PID-MSECS-N): the world and grasp files a save would write
/// (Document::writeRecovery) and the database's journal of edits by name
/// (model::writeDatabaseJournal). Each state is a folder of its own; `session.json`, written last
/// and atomically, names it, so that a kill at any moment leaves the last whole state. The folder
/// is locked (QLockFile) while the run lives and removed when it ends normally; a folder whose lock
/// no live process holds is an abandoned session.
class Recovery : public QObject {
    Q_OBJECT

public:
    Recovery(Document *document, DatabaseController *database, QObject *parent = nullptr);
    ~Recovery() override;

    /// Where the runs' folders are: the application's data folder's `recovery`.
    static QString root();
    /// The sessions of runs that ended without closing and left edits, newest first. Folders of
    /// such runs that left none are removed.
    static std::vector<RecoverySession> abandoned();
    /// Puts a session's edits back: the world's on its file as saved, the database's on it as
    /// saved, each one step "Restore Unsaved Edits"; then keeps them as this run's and removes the
    /// session. False with `error` when they cannot be put back (what was put back stays).
    bool restore(const RecoverySession &session, QString *error);
    /// Removes an abandoned session's folder.
    static void discard(const RecoverySession &session);

    /// Keeps the unsaved edits now, or removes what was kept when there are none. False with
    /// `error` when they cannot be kept (a disk that is full; a database history that no longer
    /// reaches its last save).
    bool write(QString *error = nullptr);
    QString folder() const { return m_folder; }
    int intervalSeconds() const;
    void setIntervalSeconds(int seconds);
    /// States kept since the run began.
    int writes() const { return m_writes; }

signals:
    /// Edits could not be kept: `message` says why (shown in the status bar).
    void failed(const QString &message);

private:
    void edited();
    void clearStates(const QString &keep);

    // Guarded: the window's end destroys the controller, whose undo stack then says it is clean.
    QPointer<Document> m_document;
    QPointer<DatabaseController> m_database;
    QString m_folder;
    std::unique_ptr<QLockFile> m_lock;
    QTimer *m_timer;
    int m_editsSinceWrite = 0;
    int m_writes = 0;
    int m_state = 0;
};

} // namespace gw::app
