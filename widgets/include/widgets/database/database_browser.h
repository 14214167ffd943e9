#pragma once

#include "model/database/database.h"
#include "model/grasp/grasp.h"

#include <QWidget>

class QComboBox;
class QLabel;
class QLineEdit;
class QModelIndex;
class QSortFilterProxyModel;
class QTextBrowser;
class QToolButton;
class QTreeView;

namespace gw::widgets {

class DatabaseModel;

/// What an edit of the database changed, for the browser to follow: the database's controller
/// emits one after each edit, undo and redo.
struct DatabaseChange {
    enum class Kind { Added, GraspsChanged, Renamed, Moved, Removed, Saved, HistoryCleared };
    Kind kind = Kind::Added;
    QString entry;    ///< the entry it touched, by its name now (Removed: the one that went; Saved and
                      ///< HistoryCleared: none)
    QString previous; ///< Renamed: the name it had
};

/// The database browser: the tree of branches, objects and grasps, loaded as it is expanded, with
/// counts; a filter by name (or family) and by grasp type; a preview of what is selected. It shows a
/// database it is given and reports what the user asked for; the owner of the database edits it and
/// calls reload().
class DatabaseBrowser : public QWidget {
    Q_OBJECT

public:
    explicit DatabaseBrowser(QWidget *parent = nullptr);

    /// Shows a database (nullptr: none); not owned.
    void setDatabase(const model::Database *database);
    /// After an edit of the database: reloads, keeping expanded the branches that are still there.
    void reload();
    /// Follows an edit: reloads, and shows and selects the entry it touched (none after a removal).
    void follow(const DatabaseChange &change);
    /// Expands the tree down to an entry (and its grasp `grasp`, when >= 0) and selects it without
    /// emitting graspActivated. False when there is no such entry.
    bool reveal(const QString &entryName, int grasp = -1);

    /// The entry of the selected row (an entry or one of its grasps), empty when none.
    QString selectedEntry() const;
    /// The index of the selected grasp in its entry, -1 when no grasp is selected.
    int selectedGrasp() const;
    /// Families known from what has been loaded, sorted.
    QStringList families() const;

    QTreeView *view() const { return m_view; }
    QLineEdit *filterEdit() const { return m_filter; }
    QToolButton *findSimilarButton() const { return m_findSimilar; }
    QComboBox *typeBox() const { return m_type; }
    QTextBrowser *preview() const { return m_preview; }
    DatabaseModel *model() const { return m_model; }
    QSortFilterProxyModel *proxy() const { return m_proxy; }
    /// The source index of a view index and back.
    QModelIndex toSource(const QModelIndex &viewIndex) const;
    QModelIndex fromSource(const QModelIndex &sourceIndex) const;

signals:
    /// The user selected a grasp (or activated it again).
    void graspActivated(const model::Grasp &grasp, const QString &entryName);
    void addRequested();
    /// Refine and validate every grasp of the database (the dock's Refine All button).
    void refineAllRequested();
    /// Propose grasps from the entries most like the object being edited (the dock's Find Similar button).
    void findSimilarRequested();
    void renameRequested(const QString &from, const QString &to);
    void moveRequested(const QString &entryName);
    void deleteRequested(const QString &entryName);
    /// Something did not load ("FILE:LINE:COLUMN: sentence").
    void loadFailed(const QString &message);

private:
    void applyFilter();
    void showPreview(const QModelIndex &viewIndex);
    void onCurrentChanged(const QModelIndex &current);
    void showContextMenu(const QPoint &at);
    void updateTitle();

    const model::Database *m_database = nullptr;
    DatabaseModel *m_model;
    QSortFilterProxyModel *m_proxy;
    QLabel *m_title;
    QLineEdit *m_filter;
    QComboBox *m_type;
    QToolButton *m_add;
    QToolButton *m_refineAll;
    QToolButton *m_findSimilar;
    QTreeView *m_view;
    QTextBrowser *m_preview;
    bool m_revealing = false;
};

} // namespace gw::widgets
