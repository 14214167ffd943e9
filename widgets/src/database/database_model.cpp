#include "widgets/database/database_model.h"

#include <QApplication>
#include <QStyle>

#include <set>

namespace gw::widgets {

struct DatabaseModel::Item {
    Kind kind = BranchKind;
    Item *parent = nullptr;
    int row = 0;
    model::NodeInfo node;                              ///< a branch or leaf
    std::shared_ptr<const model::DatabaseEntry> entry; ///< an entry, or a grasp's entry
    int grasp = -1;
    std::vector<std::unique_ptr<Item>> children;
    bool fetched = false;

    Item *add(std::unique_ptr<Item> child)
    {
        child->parent = this;
        child->row = static_cast<int>(children.size());
        children.push_back(std::move(child));
        return children.back().get();
    }
};

namespace {

QString pathText(const model::NodePath &path)
{
    QStringList parts;
    for (int i : path)
        parts << QString::number(i + 1);
    return parts.join('.');
}

QStringList graspTypes(const model::DatabaseEntry &entry)
{
    QStringList types;
    for (const model::Grasp &g : entry.grasps)
        if (!types.contains(QString::fromStdString(g.type)))
            types << QString::fromStdString(g.type);
    return types;
}

} // namespace

std::unique_ptr<DatabaseModel::Item> DatabaseModel::nodeItem(const model::NodeInfo &info)
{
    auto item = std::make_unique<DatabaseModel::Item>();
    item->kind = info.leaf ? DatabaseModel::LeafKind : DatabaseModel::BranchKind;
    item->node = info;
    return item;
}

DatabaseModel::DatabaseModel(QObject *parent)
    : QAbstractItemModel(parent)
{
}

DatabaseModel::~DatabaseModel() = default;

void DatabaseModel::setDatabase(const model::Database *database)
{
    m_database = database;
    reload();
}

void DatabaseModel::reload()
{
    beginResetModel();
    m_root.reset();
    if (m_database)
        if (const std::optional<model::NodeInfo> root = m_database->root())
            m_root = nodeItem(*root);
    endResetModel();
    if (m_root)
        fetch(m_root.get());
}

DatabaseModel::Item *DatabaseModel::item(const QModelIndex &index) const
{
    return index.isValid() ? static_cast<Item *>(index.internalPointer()) : m_root.get();
}

QModelIndex DatabaseModel::indexOf(const Item *it) const
{
    return !it || it == m_root.get() ? QModelIndex() : createIndex(it->row, 0, const_cast<Item *>(it));
}

DatabaseModel::Kind DatabaseModel::kind(const QModelIndex &index) const
{
    const Item *it = item(index);
    return it ? it->kind : BranchKind;
}

const model::NodeInfo *DatabaseModel::node(const QModelIndex &index) const
{
    const Item *it = index.isValid() ? item(index) : nullptr;
    return it && (it->kind == BranchKind || it->kind == LeafKind) ? &it->node : nullptr;
}

const model::DatabaseEntry *DatabaseModel::entry(const QModelIndex &index) const
{
    const Item *it = index.isValid() ? item(index) : nullptr;
    return it && it->entry ? it->entry.get() : nullptr;
}

const model::Grasp *DatabaseModel::grasp(const QModelIndex &index, int *graspIndex) const
{
    const Item *it = index.isValid() ? item(index) : nullptr;
    if (!it || it->kind != GraspKind)
        return nullptr;
    if (graspIndex)
        *graspIndex = it->grasp;
    return &it->entry->grasps[static_cast<std::size_t>(it->grasp)];
}

void DatabaseModel::fetch(Item *it)
{
    if (!it || it->fetched || !m_database)
        return;
    it->fetched = true;
    std::vector<std::unique_ptr<Item>> children;
    try {
        if (it->kind == LeafKind) {
            for (model::DatabaseEntry &e : m_database->entries(it->node.path)) {
                auto child = std::make_unique<Item>();
                child->kind = EntryKind;
                child->entry = std::make_shared<const model::DatabaseEntry>(std::move(e));
                for (std::size_t g = 0; g < child->entry->grasps.size(); ++g) {
                    auto graspItem = std::make_unique<Item>();
                    graspItem->kind = GraspKind;
                    graspItem->entry = child->entry;
                    graspItem->grasp = static_cast<int>(g);
                    graspItem->fetched = true;
                    child->add(std::move(graspItem));
                }
                child->fetched = true;
                children.push_back(std::move(child));
            }
        } else if (it->kind == BranchKind) {
            for (const model::NodeInfo &info : m_database->children(it->node.path))
                children.push_back(nodeItem(info));
        }
    } catch (const std::exception &e) {
        emit loadFailed(QString::fromStdString(e.what()));
        return;
    }
    if (children.empty())
        return;
    beginInsertRows(indexOf(it), 0, static_cast<int>(children.size()) - 1);
    for (auto &child : children)
        it->add(std::move(child));
    endInsertRows();
}

bool DatabaseModel::canFetchMore(const QModelIndex &parent) const
{
    const Item *it = item(parent);
    return it && !it->fetched && (it->kind == BranchKind || it->kind == LeafKind);
}

void DatabaseModel::fetchMore(const QModelIndex &parent)
{
    fetch(item(parent));
}

void DatabaseModel::fetchTree(Item *it)
{
    fetch(it);
    for (auto &child : it->children)
        if (child->kind == BranchKind || child->kind == LeafKind)
            fetchTree(child.get());
}

void DatabaseModel::fetchAll()
{
    if (m_root)
        fetchTree(m_root.get());
}

QModelIndex DatabaseModel::indexForPath(const model::NodePath &path)
{
    Item *it = m_root.get();
    for (int i : path) {
        if (!it || (it->kind != BranchKind))
            return {};
        fetch(it);
        if (i < 0 || i >= static_cast<int>(it->children.size()))
            return {};
        it = it->children[static_cast<std::size_t>(i)].get();
    }
    return indexOf(it);
}

QModelIndex DatabaseModel::indexOfEntry(const QString &name)
{
    if (!m_database || !m_root)
        return {};
    const std::string wanted = name.toStdString();
    auto inLeaf = [&](Item *leaf) -> QModelIndex {
        fetch(leaf);
        for (auto &child : leaf->children)
            if (child->kind == EntryKind && child->entry->name == wanted)
                return indexOf(child.get());
        return {};
    };
    try {
        // The search finds the leaf that holds it at distance 0, so only the way there is loaded.
        if (const std::optional<model::DatabaseEntry> found = m_database->find(wanted)) {
            model::QueryOptions options;
            options.k = 16;
            for (const model::QueryHit &hit : m_database->query(found->descriptor, options).hits) {
                if (hit.entry.name != wanted)
                    continue;
                const QModelIndex leaf = indexForPath(hit.leaf);
                Item *leafItem = leaf.isValid() ? item(leaf) : (hit.leaf.empty() ? m_root.get() : nullptr);
                if (leafItem && leafItem->kind == LeafKind)
                    if (const QModelIndex at = inLeaf(leafItem); at.isValid())
                        return at;
            }
        }
    } catch (const std::exception &e) {
        emit loadFailed(QString::fromStdString(e.what()));
    }
    // Past 16 entries with the same descriptor: look through the whole tree.
    fetchAll();
    std::vector<Item *> stack{ m_root.get() };
    while (!stack.empty()) {
        Item *it = stack.back();
        stack.pop_back();
        if (it->kind == EntryKind && it->entry->name == wanted)
            return indexOf(it);
        if (it->kind != EntryKind)
            for (auto &child : it->children)
                stack.push_back(child.get());
    }
    return {};
}

QStringList DatabaseModel::families() const
{
    std::set<QString> names;
    std::vector<const Item *> stack;
    if (m_root)
        stack.push_back(m_root.get());
    while (!stack.empty()) {
        const Item *it = stack.back();
        stack.pop_back();
        if (it->kind == EntryKind && !it->entry->family.empty())
            names.insert(QString::fromStdString(it->entry->family));
        else if (it->kind != EntryKind && !it->node.family.empty())
            names.insert(QString::fromStdString(it->node.family));
        if (it->kind != EntryKind)
            for (const auto &child : it->children)
                stack.push_back(child.get());
    }
    return QStringList(names.begin(), names.end());
}

QModelIndex DatabaseModel::index(int row, int column, const QModelIndex &parent) const
{
    const Item *it = item(parent);
    if (!it || row < 0 || row >= static_cast<int>(it->children.size()) || column < 0 || column >= ColumnCount)
        return {};
    return createIndex(row, column, it->children[static_cast<std::size_t>(row)].get());
}

QModelIndex DatabaseModel::parent(const QModelIndex &child) const
{
    if (!child.isValid())
        return {};
    return indexOf(static_cast<Item *>(child.internalPointer())->parent);
}

int DatabaseModel::rowCount(const QModelIndex &parent) const
{
    if (parent.column() > 0)
        return 0;
    const Item *it = item(parent);
    return it ? static_cast<int>(it->children.size()) : 0;
}

int DatabaseModel::columnCount(const QModelIndex &) const
{
    return ColumnCount;
}

bool DatabaseModel::hasChildren(const QModelIndex &parent) const
{
    if (parent.column() > 0)
        return false;
    const Item *it = item(parent);
    if (!it)
        return false;
    if (!it->fetched && (it->kind == BranchKind || it->kind == LeafKind))
        return it->node.entries > 0;
    return !it->children.empty();
}

QVariant DatabaseModel::data(const QModelIndex &index, int role) const
{
    const Item *it = index.isValid() ? item(index) : nullptr;
    if (!it)
        return {};
    const int column = index.column();
    if (role == KindRole)
        return it->kind;
    if (role == EntryNameRole)
        return it->entry ? QString::fromStdString(it->entry->name) : QString();
    if (role == GraspTypesRole) {
        if (it->kind == EntryKind)
            return graspTypes(*it->entry);
        if (it->kind == GraspKind)
            return QStringList{ QString::fromStdString(it->entry->grasps[it->grasp].type) };
        return {};
    }
    if (role == Qt::DecorationRole && column == NameColumn) {
        if (m_icons[0].isNull()) {
            QStyle *style = QApplication::style();
            m_icons = { style->standardIcon(QStyle::SP_DirIcon), style->standardIcon(QStyle::SP_DirOpenIcon),
                style->standardIcon(QStyle::SP_FileIcon), style->standardIcon(QStyle::SP_ArrowRight) };
        }
        switch (it->kind) {
        case BranchKind:
            return m_icons[0];
        case LeafKind:
            return m_icons[1];
        case EntryKind:
            return m_icons[2];
        case GraspKind:
            return m_icons[3];
        }
    }
    if (role == Qt::ToolTipRole && it->kind == EntryKind)
        return tr("%1 (%2)").arg(QString::fromStdString(it->entry->name),
            it->entry->href.empty() ? tr("parametric shape") : QString::fromStdString(it->entry->href));
    if (role == Qt::ToolTipRole && it->kind == GraspKind) {
        const model::Provenance &p = it->entry->grasps[static_cast<std::size_t>(it->grasp)].provenance;
        return tr("%1 by %2, %3")
            .arg(QString::fromStdString(p.method), QString::fromStdString(p.author), QString::fromStdString(p.time));
    }
    if (role == Qt::ToolTipRole && it->node.external && (it->kind == BranchKind || it->kind == LeafKind))
        return tr("Stored in %1; read when it is expanded").arg(QString::fromStdString(it->node.file));
    if (role == Qt::TextAlignmentRole && column == CountColumn)
        return QVariant(Qt::AlignRight | Qt::AlignVCenter);
    if (role != Qt::DisplayRole && role != Qt::EditRole)
        return {};
    switch (it->kind) {
    case BranchKind:
    case LeafKind: {
        const model::NodeInfo &n = it->node;
        if (column == NameColumn) {
            if (!n.family.empty())
                return QString::fromStdString(n.family);
            if (!n.shape.empty())
                return QString::fromStdString(n.shape);
            return (it->kind == LeafKind ? tr("Leaf %1") : tr("Branch %1")).arg(pathText(n.path));
        }
        if (column == FamilyColumn)
            return QString::fromStdString(n.family);
        if (column == CountColumn)
            return static_cast<qulonglong>(n.entries);
        if (column == TypeColumn)
            return it->kind == LeafKind ? tr("leaf") : tr("branch"); // its file is in the tooltip
        return {};
    }
    case EntryKind: {
        const model::DatabaseEntry &e = *it->entry;
        if (column == NameColumn)
            return QString::fromStdString(e.name);
        if (column == FamilyColumn)
            return QString::fromStdString(e.family);
        if (column == CountColumn)
            return static_cast<qulonglong>(e.grasps.size());
        if (column == TypeColumn)
            return graspTypes(e).join(", ");
        return {};
    }
    case GraspKind: {
        const model::Grasp &g = it->entry->grasps[static_cast<std::size_t>(it->grasp)];
        if (column == NameColumn)
            return g.name.empty() ? tr("Grasp %1").arg(it->grasp + 1) : QString::fromStdString(g.name);
        if (column == TypeColumn)
            return QString::fromStdString(g.type);
        return {};
    }
    }
    return {};
}

bool DatabaseModel::setData(const QModelIndex &index, const QVariant &value, int role)
{
    const Item *it = index.isValid() ? item(index) : nullptr;
    if (!it || it->kind != EntryKind || index.column() != NameColumn || role != Qt::EditRole)
        return false;
    const QString to = value.toString().trimmed();
    const QString from = QString::fromStdString(it->entry->name);
    if (!to.isEmpty() && to != from)
        emit renameRequested(from, to); // whoever owns the database renames it and reloads
    return false;
}

Qt::ItemFlags DatabaseModel::flags(const QModelIndex &index) const
{
    Qt::ItemFlags f = QAbstractItemModel::flags(index);
    if (index.isValid() && kind(index) == EntryKind && index.column() == NameColumn)
        f |= Qt::ItemIsEditable;
    return f;
}

QVariant DatabaseModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return {};
    switch (section) {
    case NameColumn:
        return tr("Name");
    case FamilyColumn:
        return tr("Family");
    case CountColumn:
        return tr("Count");
    case TypeColumn:
        return tr("Type");
    }
    return {};
}

} // namespace gw::widgets
