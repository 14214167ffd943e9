#pragma once

#include "database/similar_grasps.h"

#include "model/database/database.h"
#include "model/database/database_journal.h"

#include <QObject>
#include <QStringList>

#include <memory>
#include <optional>

class QAction;
class QDockWidget;
class QLabel;
class QMainWindow;
class QMenu;
class QSettings;
class QUndoStack;

namespace gw::widgets {
class DatabaseBrowser;
struct DatabaseChange;
} // namespace gw::widgets

namespace gw::app {

class DatabaseCommand;
class Document;
class RefineAllController;
class RecentFiles;

/// The open grasp database of the editor, a document of its own beside the world: owns the
/// model::Database, its undo stack, its browser dock, the File > Database menu and the cache use in
/// the status bar. Every edit of the database (add, rename, move, delete, Refine All's results) is
/// one step of the database's undo stack, which outlives the worlds opened meanwhile; selecting a
/// grasp in the browser puts it on the hand (Document::setGrasp), a step of the world's. Methods return false with
/// `error` set ("FILE:LINE:COLUMN: sentence" for a file that does not load) and change nothing when they fail.
class DatabaseController : public QObject {
    Q_OBJECT

public:
    /// Adds the dock, the menu and the status label to `window`; `interactive` false: no dialogs.
    DatabaseController(Document *document, QSettings *settings, bool interactive, QMainWindow *window);
    ~DatabaseController() override;

    model::Database *database() const { return m_database.get(); }
    Document *document() const { return m_document; }
    widgets::DatabaseBrowser *browser() const { return m_browser; }
    QDockWidget *dock() const { return m_dock; }
    QLabel *cacheLabel() const { return m_cacheLabel; }
    /// The database's own history: cleared when another database is opened or this one closed,
    /// kept by Save As (the edits go on in the copy), clean where it was last saved.
    QUndoStack *undoStack() const { return m_undoStack; }
    /// Unsaved edits: a database is open and its undo stack is away from where it was saved.
    bool isModified() const;
    /// Before the database is closed or replaced: asks whether to save its unsaved edits, naming it
    /// (interactive only). False when the user cancels or the save fails.
    bool confirmDiscard();
    /// Changes whenever another database is opened or this one closed, so old undo steps know.
    quint64 generation() const { return m_generation; }

    /// Whether a path names a database (a folder, or a .gwdb.xml file) rather than a world or hand.
    static bool isDatabasePath(const QString &path);

    /// Opens a database (folder with index.xml, or .gwdb.xml); the previous one stays open on failure.
    bool open(const QString &path, QString *error);
    /// A new empty database for the hand being edited, written at once.
    bool create(const QString &path, QString *error);
    bool save(QString *error);
    /// Writes every entry to a new database at `path` and continues there.
    bool saveAs(const QString &path, QString *error);
    /// Reads the database again from its files, dropping unsaved edits.
    bool revert(QString *error);
    void close();
    QStringList recentDatabases() const;

    /// Adds the grasp being edited under the current object: to its entry when the database has one
    /// of that name, else to a new entry of `family` (descriptor by the database's method, href
    /// relative to its folder). One undo step. `entryName` gets the entry's name.
    bool addCurrentGrasp(const QString &family, QString *error, QString *entryName = nullptr);
    bool renameEntry(const QString &from, const QString &to, QString *error);
    bool moveEntry(const QString &name, const model::NodePath &leaf, QString *error);
    bool removeEntry(const QString &name, QString *error);
    /// Replaces the grasps of entries (entry name, all its grasps), as one undo step `text`: how
    /// Refine All writes its results. Fails, changing nothing, when an entry is not there.
    bool setEntryGrasps(const QString &text,
        const std::vector<std::pair<std::string, std::vector<model::Grasp>>> &grasps, QString *error);
    /// Database > Refine All.
    RefineAllController *refineAll() const { return m_refineAll; }

    // Export and import (database_exchange.cpp): the formats of docs/file-formats.md.
    /// Writes the grasps of `entry` (every entry's when empty) to `path` in `format` ("moveit",
    /// "simox", "dexgraspbench", "acronym"; empty: by the file's extension). `count` gets the grasps.
    bool exportGrasps(
        const QString &path, const QString &format, const QString &entry, QString *error, int *count = nullptr) const;
    /// Adds the grasps of `path` to the entries of their objects' names (to `entry` when given), as
    /// one undo step. Fails, changing nothing, when an object has no entry.
    bool importGrasps(
        const QString &path, const QString &format, const QString &entry, QString *error, int *count = nullptr);
    /// Puts a stored grasp on the hand (one undo step).
    bool loadGrasp(const QString &entryName, int graspIndex, QString *error);

    // The recovery of unsaved edits (database_recovery.cpp, recovery/recovery.h).
    /// The folder or file the open database was opened from; empty when none is.
    QString path() const;
    /// The open database's unsaved edits by name, in the order they were made since its last save:
    /// each edit, undo (as its inverse) and redo, so that they replayed on the database as saved
    /// give it as it is, however far back its history reaches (its undo limit drops old steps).
    /// Empty when it has none; nullopt when no database is open, or after a step of its history
    /// failed and the history was cleared with edits unsaved.
    std::optional<std::vector<model::DatabaseEdit>> unsavedEdits() const;
    /// For DatabaseCommand: an edit, undo or redo was made, by name.
    void noteEdits(const std::vector<model::DatabaseEdit> &edits);
    /// Opens the database at `path` and makes `edits` on it as one step "Restore Unsaved Edits",
    /// so that it has them unsaved and undo returns to it as saved. False, with the database as it
    /// was opened, when one is refused.
    bool restoreEdits(const QString &path, const std::vector<model::DatabaseEdit> &edits, QString *error);

    // Find Similar (database_similar.cpp): the paper's "grasp of the most similar object".
    /// The k entries most similar to the object being edited, by the database's metric, each with
    /// its distance per descriptor component. False when no database, hand or object is open, or
    /// the database is for another hand.
    bool findSimilar(int k, model::QueryResult *result, QString *error) const;
    /// The grasp of a hit (with the hits after it that are about as near, when asked) transferred
    /// to the object being edited, and refined and validated when `refine`. Touches neither the
    /// database nor the document, so it may run on another thread while both stay unchanged.
    std::optional<ProposedGrasp> propose(const std::vector<model::QueryHit> &hits, const TransferRequest &request,
        bool refine, QString *error, const sim::RefinementProgress &progress = {}) const;
    /// Makes a proposal the grasp in the editor: one undo step "Grasp from Similar 'ENTRY'".
    void useProposal(const ProposedGrasp &proposal, const QString &entry);
    /// Grasp > Find Similar… and the Database dock's button: the dialog of candidates.
    QAction *findSimilarAction() const { return m_findSimilar; }
    void findSimilarDialog();
    /// Every leaf with a label for a chooser ("Leaf 1.2: pen, marker").
    std::vector<std::pair<model::NodePath, QString>> leaves() const;
    /// Every entry, loading the whole tree.
    std::vector<model::DatabaseEntry> allEntries() const;

    /// The cache budget in megabytes (QSettings "database/cacheBudgetMB", 256 by default).
    int cacheBudgetMB() const;
    void setCacheBudgetMB(int megabytes);
    /// "Cache 12.3 of 256 MB", or empty without a database.
    QString cacheText() const;

    void reportEditFailure(const QString &what, const QString &message);
    /// For DatabaseCommand: an edit, its undo or its redo changed the database.
    void commandApplied(const widgets::DatabaseChange &change);
    /// For DatabaseCommand: an undo or redo failed and changed nothing; the history, which no
    /// longer matches the database, is cleared (after the stack is done with the command).
    void commandFailed(const QString &what, const QString &message);

protected:
    /// Closing the window asks before unsaved database edits are lost.
    bool eventFilter(QObject *watched, QEvent *event) override;

signals:
    /// Opened, created, reverted or closed.
    void databaseReplaced();
    /// An entry was added, renamed, moved or removed, or the database saved.
    void databaseChanged();
    /// What an edit, undo or redo changed, or that the database was saved or its history cleared
    /// (the browser follows it).
    void databaseEdited(const widgets::DatabaseChange &change);
    /// The database has come to have unsaved edits, or no longer has.
    void modifiedChanged(bool modified);

private:
    void createMenu();
    void addRecent(const QString &path);
    /// Puts `database` in the browser; `keepHistory` (Save As) keeps the undo steps, which go on
    /// in it, else the history starts anew.
    void replace(std::unique_ptr<model::Database> database, bool keepHistory = false);
    /// Opens the database at `path` in place of the one open (its history starts anew); the one open
    /// stays when it fails.
    bool load(const QString &path, QString *error);
    void updateStatus();
    void report(const QString &title, const QString &message);
    /// Makes the edit and puts it on the stack; false, with `error` and nothing pushed, when refused.
    bool push(std::unique_ptr<DatabaseCommand> command, QString *error);
    // The menu's dialogs.
    void newDialog();
    void openDialog();
    void saveAsDialog();
    void addDialog();
    void moveDialog(const QString &entry);
    void budgetDialog();
    void exportDialog();
    void importDialog();

    Document *m_document;
    QSettings *m_settings;
    bool m_interactive;
    QMainWindow *m_window;
    std::unique_ptr<model::Database> m_database;
    std::vector<model::DatabaseEdit> m_unsaved; ///< since the last save (unsavedEdits)
    bool m_unsavedKnown = true;
    QUndoStack *m_undoStack;
    quint64 m_generation = 1;
    widgets::DatabaseBrowser *m_browser;
    QDockWidget *m_dock;
    QLabel *m_cacheLabel;
    RecentFiles *m_recent = nullptr;
    QList<QAction *> m_needDatabase;
    RefineAllController *m_refineAll = nullptr;
    QAction *m_findSimilar = nullptr;
};

} // namespace gw::app
