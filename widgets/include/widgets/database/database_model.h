#pragma once

#include "model/database/database.h"

#include <QAbstractItemModel>
#include <QIcon>
#include <QStringList>

#include <array>

#include <memory>

namespace gw::widgets {

/// A grasp database as a tree for views: branches and leaves of the metric tree, the objects (entries)
/// of a leaf and their grasps. Nodes load as they are expanded (canFetchMore/fetchMore through
/// Database::children and Database::entries), so a large database is read only where it is looked at.
/// The model shows; it never edits the database (a rename typed into the view is reported).
class DatabaseModel : public QAbstractItemModel {
    Q_OBJECT

public:
    enum Column { NameColumn, FamilyColumn, CountColumn, TypeColumn, ColumnCount };
    enum Kind { BranchKind, LeafKind, EntryKind, GraspKind };
    enum Role {
        KindRole = Qt::UserRole + 1, ///< a Kind
        EntryNameRole,               ///< the entry of an entry or grasp row
        GraspTypesRole,              ///< QStringList: the grasp types of an entry, the type of a grasp
    };

    explicit DatabaseModel(QObject *parent = nullptr);
    ~DatabaseModel() override;

    /// Shows a database (nullptr: none); the model does not own it.
    void setDatabase(const model::Database *database);
    const model::Database *database() const { return m_database; }
    /// Forgets what was loaded and starts again from the root: after an edit of the tree.
    void reload();

    Kind kind(const QModelIndex &index) const;
    /// The node of a branch or leaf row, nullptr for others.
    const model::NodeInfo *node(const QModelIndex &index) const;
    /// The entry of an entry row or of a grasp row's entry, nullptr for others.
    const model::DatabaseEntry *entry(const QModelIndex &index) const;
    /// The grasp of a grasp row, nullptr for others; `graspIndex` its index in the entry.
    const model::Grasp *grasp(const QModelIndex &index, int *graspIndex = nullptr) const;

    /// The row of the node at `path`, loading the nodes on the way; invalid when there is none.
    QModelIndex indexForPath(const model::NodePath &path);
    /// The row of the entry of that name, loading what leads to it; invalid when there is none.
    QModelIndex indexOfEntry(const QString &name);
    /// Loads every node (what a filter over the whole database needs).
    void fetchAll();
    /// The families of the loaded entries and labelled branches, sorted.
    QStringList families() const;

    QModelIndex index(int row, int column, const QModelIndex &parent = {}) const override;
    QModelIndex parent(const QModelIndex &child) const override;
    int rowCount(const QModelIndex &parent = {}) const override;
    int columnCount(const QModelIndex &parent = {}) const override;
    bool hasChildren(const QModelIndex &parent = {}) const override;
    QVariant data(const QModelIndex &index, int role = Qt::DisplayRole) const override;
    bool setData(const QModelIndex &index, const QVariant &value, int role = Qt::EditRole) override;
    Qt::ItemFlags flags(const QModelIndex &index) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;
    bool canFetchMore(const QModelIndex &parent) const override;
    void fetchMore(const QModelIndex &parent) override;

signals:
    /// A subtree file did not load ("FILE:LINE:COLUMN: sentence").
    void loadFailed(const QString &message);
    /// The user typed a new name for an entry.
    void renameRequested(const QString &from, const QString &to);

private:
    struct Item;
    static std::unique_ptr<Item> nodeItem(const model::NodeInfo &info);
    Item *item(const QModelIndex &index) const;
    QModelIndex indexOf(const Item *item) const;
    void fetch(Item *item);
    void fetchTree(Item *item);

    const model::Database *m_database = nullptr;
    std::unique_ptr<Item> m_root;
    /// The style's icons of a branch, a leaf, an entry and a grasp, made once: a new QIcon for
    /// every row painted filled Qt's pixmap cache with copies (the soak's memory grew with it).
    mutable std::array<QIcon, 4> m_icons;
};

} // namespace gw::widgets
