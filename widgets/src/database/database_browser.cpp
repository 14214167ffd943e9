#include "widgets/database/database_browser.h"

#include "widgets/database/database_model.h"

#include <QAction>
#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QSortFilterProxyModel>
#include <QSplitter>
#include <QTextBrowser>
#include <QToolButton>
#include <QTreeView>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace gw::widgets {

namespace {

/// Entries whose name or family contains the text and that have a grasp of the type; the grasps of
/// that type under them; the branches above them (recursive filtering).
class DatabaseFilter : public QSortFilterProxyModel {
public:
    using QSortFilterProxyModel::QSortFilterProxyModel;

    void set(const QString &text, const QString &type)
    {
        m_text = text;
        m_type = type;
        invalidateRowsFilter();
    }
    bool active() const { return !m_text.isEmpty() || !m_type.isEmpty(); }

protected:
    bool filterAcceptsRow(int row, const QModelIndex &parent) const override
    {
        if (!active())
            return true;
        const QModelIndex i = sourceModel()->index(row, 0, parent);
        switch (i.data(DatabaseModel::KindRole).toInt()) {
        case DatabaseModel::EntryKind:
            return entryMatches(i);
        case DatabaseModel::GraspKind:
            return entryMatches(i.parent()) && typeMatches(i);
        default:
            return false; // a branch or leaf shows when something below it does
        }
    }

private:
    bool typeMatches(const QModelIndex &i) const
    {
        return m_type.isEmpty() || i.data(DatabaseModel::GraspTypesRole).toStringList().contains(m_type);
    }
    bool entryMatches(const QModelIndex &i) const
    {
        const QString name = i.data(Qt::DisplayRole).toString();
        const QString family = i.siblingAtColumn(DatabaseModel::FamilyColumn).data().toString();
        const bool named = m_text.isEmpty() || name.contains(m_text, Qt::CaseInsensitive)
            || family.contains(m_text, Qt::CaseInsensitive);
        return named && typeMatches(i);
    }

    QString m_text, m_type;
};

QString escaped(const std::string &s)
{
    return QString::fromStdString(s).toHtmlEscaped();
}

QString number(double v, int decimals = 3)
{
    return QString::number(v, 'g', decimals + 1);
}

QString row(const QString &label, const QString &value)
{
    return QStringLiteral("<tr><td style='color:#666;padding-right:8px'>%1</td><td>%2</td></tr>").arg(label, value);
}

QString entrySummary(const model::DatabaseEntry &e)
{
    QString html = QStringLiteral("<b>%1</b><table>").arg(escaped(e.name));
    html += row(QObject::tr("Family"), e.family.empty() ? QObject::tr("(none)") : escaped(e.family));
    if (e.shape)
        html += row(QObject::tr("Object"), QObject::tr("parametric shape"));
    else
        html += row(QObject::tr("Object"), escaped(e.href));
    const model::SurfaceProperties &s = e.surface;
    QString surface = QObject::tr("friction %1, %2")
                          .arg(number(s.friction),
                              s.soft ? QObject::tr("soft (%1 N/m)").arg(number(s.stiffness)) : QObject::tr("rigid"));
    if (s.fragile)
        surface += QObject::tr(", fragile");
    html += row(QObject::tr("Surface"), surface);
    if (e.mass)
        html += row(QObject::tr("Mass"), QObject::tr("%1 g").arg(number(*e.mass * 1000.0)));
    html += row(QObject::tr("Grasps"), QString::number(e.grasps.size()));
    html += row(QObject::tr("Descriptor"), QObject::tr("%1 values").arg(e.descriptor.size()));
    return html + "</table>";
}

QString graspSummary(const model::Grasp &g, int index, const model::DatabaseEntry &e)
{
    const QString name = g.name.empty() ? QObject::tr("Grasp %1").arg(index + 1) : escaped(g.name);
    QString html = QStringLiteral("<b>%1</b> of <b>%2</b><table>").arg(name, escaped(e.name));
    html += row(QObject::tr("Family"), e.family.empty() ? QObject::tr("(none)") : escaped(e.family));
    html += row(QObject::tr("Type"), escaped(g.type));
    html += row(QObject::tr("Algorithm"), escaped(g.algorithm));
    if (!g.hand.empty())
        html += row(QObject::tr("Hand"), escaped(g.hand));
    html += row(QObject::tr("Surface"),
        QObject::tr("friction %1, %2")
            .arg(number(e.surface.friction), e.surface.soft ? QObject::tr("soft") : QObject::tr("rigid")));
    int active = 0;
    for (const model::GraspContact &c : g.contacts)
        active += c.active ? 1 : 0;
    html += row(QObject::tr("Contacts"), QObject::tr("%1 (%2 active)").arg(g.contacts.size()).arg(active));
    html += row(QObject::tr("Path"), QObject::tr("%1 waypoints").arg(g.path.size()));
    if (g.quality) {
        const model::GraspQualityRecord &q = *g.quality;
        html += row(QObject::tr("Quality"),
            QObject::tr("%1, ε %2, volume %3, rank %4")
                .arg(q.forceClosure ? QObject::tr("force closure") : QObject::tr("no force closure"))
                .arg(number(q.epsilonL1))
                .arg(number(q.volumeL1))
                .arg(q.graspMatrixRank));
    } else {
        html += row(QObject::tr("Quality"), QObject::tr("not computed"));
    }
    if (g.validation)
        html += row(QObject::tr("Validation"),
            g.validation->passed ? QObject::tr("passed")
                                 : QObject::tr("failed: %1").arg(escaped(g.validation->reason)));
    if (g.validation)
        for (const model::StudyRecord &s : g.validation->studies) {
            QString what = escaped(s.name);
            if (s.palmOffset != 0.0)
                what += QObject::tr(", palm %1 mm back").arg(number(s.palmOffset * 1000));
            if (s.handFollows)
                what += QObject::tr(", hand re-aimed");
            html += row(QObject::tr("Study"),
                QObject::tr("%1: %2 of %3 held (95 %: %4–%5 %)")
                    .arg(what)
                    .arg(s.passed)
                    .arg(s.trials.size())
                    .arg(number(100 * s.low))
                    .arg(number(100 * s.high)));
        }
    const model::Provenance &p = g.provenance;
    QString made = escaped(p.method);
    if (!p.author.empty())
        made += QObject::tr(" by %1").arg(escaped(p.author));
    if (!p.time.empty())
        made += QObject::tr(", %1").arg(escaped(p.time));
    html += row(QObject::tr("Made"), made);
    if (!p.note.empty())
        html += row(QObject::tr("Note"), escaped(p.note));
    return html + "</table>";
}

QString nodeSummary(const model::NodeInfo &n, const QString &title)
{
    QString html = QStringLiteral("<b>%1</b><table>").arg(title.toHtmlEscaped());
    html += row(QObject::tr("Holds"), QObject::tr("%1 objects").arg(n.entries));
    html += row(QObject::tr("Height"), QString::number(n.height));
    html += row(QObject::tr("Radius"), number(n.radius));
    if (!n.family.empty())
        html += row(QObject::tr("Family"), escaped(n.family));
    if (!n.shape.empty())
        html += row(QObject::tr("Shape"), escaped(n.shape));
    if (n.minSize || n.maxSize)
        html += row(QObject::tr("Size"),
            QObject::tr("%1 to %2 mm")
                .arg(n.minSize ? number(*n.minSize * 1000) : "?", n.maxSize ? number(*n.maxSize * 1000) : "?"));
    if (n.external)
        html += row(QObject::tr("File"), escaped(n.file) + (n.loaded ? QString() : QObject::tr(" (not read yet)")));
    return html + "</table>";
}

} // namespace

DatabaseBrowser::DatabaseBrowser(QWidget *parent)
    : QWidget(parent)
    , m_model(new DatabaseModel(this))
    , m_proxy(new DatabaseFilter(this))
    , m_title(new QLabel(this))
    , m_filter(new QLineEdit(this))
    , m_type(new QComboBox(this))
    , m_add(new QToolButton(this))
    , m_refineAll(new QToolButton(this))
    , m_findSimilar(new QToolButton(this))
    , m_view(new QTreeView(this))
    , m_preview(new QTextBrowser(this))
{
    m_proxy->setSourceModel(m_model);
    m_proxy->setRecursiveFilteringEnabled(true);
    m_title->setWordWrap(true);
    m_filter->setPlaceholderText(tr("Filter by name"));
    m_filter->setClearButtonEnabled(true);
    m_filter->setToolTip(tr("Shows the objects whose name or family contains this text"));
    m_filter->setObjectName("DatabaseFilter");
    m_type->addItem(tr("All types"), QString());
    m_type->addItem(tr("Fingertip"), QStringLiteral("fingertip"));
    m_type->addItem(tr("Whole hand"), QStringLiteral("whole-hand"));
    m_type->setObjectName("DatabaseTypeFilter");
    m_add->setText(tr("Add Grasp…"));
    m_add->setToolTip(tr("Add the grasp being edited to the database"));
    m_add->setObjectName("DatabaseAddButton");
    m_refineAll->setText(tr("Refine All…"));
    m_refineAll->setToolTip(tr("Refine and validate every grasp of the database"));
    m_refineAll->setObjectName("DatabaseRefineAllButton");
    m_findSimilar->setText(tr("Find Similar…"));
    m_findSimilar->setToolTip(tr("Propose grasps from the objects most like the one being edited"));
    m_findSimilar->setObjectName("DatabaseFindSimilarButton");
    m_view->setModel(m_proxy);
    m_view->setObjectName("DatabaseTree");
    m_view->setUniformRowHeights(true);
    m_view->setIndentation(14); // deep trees keep room for names
    m_view->setAlternatingRowColors(true);
    m_view->setEditTriggers(QAbstractItemView::EditKeyPressed);
    m_view->setContextMenuPolicy(Qt::CustomContextMenu);
    m_view->header()->setStretchLastSection(false);
    m_view->header()->setSectionResizeMode(DatabaseModel::NameColumn, QHeaderView::Stretch);
    for (int c : { DatabaseModel::FamilyColumn, DatabaseModel::CountColumn, DatabaseModel::TypeColumn })
        m_view->header()->setSectionResizeMode(c, QHeaderView::ResizeToContents);
    m_preview->setObjectName("DatabasePreview");
    m_preview->setOpenLinks(false);

    auto *filters = new QHBoxLayout;
    filters->addWidget(m_filter, 1);
    filters->addWidget(m_type);
    auto *actions = new QHBoxLayout;
    actions->addWidget(m_add);
    actions->addWidget(m_refineAll);
    actions->addWidget(m_findSimilar);
    actions->addStretch(1);
    auto *splitter = new QSplitter(Qt::Vertical, this);
    splitter->addWidget(m_view);
    splitter->addWidget(m_preview);
    splitter->setStretchFactor(0, 3);
    splitter->setStretchFactor(1, 1);
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(m_title);
    layout->addLayout(filters);
    layout->addLayout(actions);
    layout->addWidget(splitter, 1);

    auto *remove = new QAction(tr("Delete"), m_view);
    remove->setShortcut(QKeySequence::Delete);
    remove->setShortcutContext(Qt::WidgetShortcut);
    connect(remove, &QAction::triggered, this, [this] {
        if (!selectedEntry().isEmpty())
            emit deleteRequested(selectedEntry());
    });
    m_view->addAction(remove);

    connect(m_filter, &QLineEdit::textChanged, this, &DatabaseBrowser::applyFilter);
    connect(m_type, &QComboBox::currentIndexChanged, this, &DatabaseBrowser::applyFilter);
    connect(m_add, &QToolButton::clicked, this, &DatabaseBrowser::addRequested);
    connect(m_refineAll, &QToolButton::clicked, this, &DatabaseBrowser::refineAllRequested);
    connect(m_findSimilar, &QToolButton::clicked, this, &DatabaseBrowser::findSimilarRequested);
    connect(m_view->selectionModel(), &QItemSelectionModel::currentChanged, this,
        [this](const QModelIndex &current) { onCurrentChanged(current); });
    connect(m_view, &QTreeView::activated, this, [this](const QModelIndex &i) {
        int g = -1;
        if (const model::Grasp *grasp = m_model->grasp(toSource(i), &g))
            emit graspActivated(*grasp, i.data(DatabaseModel::EntryNameRole).toString());
    });
    connect(m_view, &QTreeView::customContextMenuRequested, this, &DatabaseBrowser::showContextMenu);
    connect(m_model, &DatabaseModel::renameRequested, this, &DatabaseBrowser::renameRequested);
    connect(m_model, &DatabaseModel::loadFailed, this, [this](const QString &message) {
        m_preview->setHtml(tr("<b>Cannot read this part of the database</b><p>%1</p>").arg(message.toHtmlEscaped()));
        emit loadFailed(message);
    });
    setDatabase(nullptr);
}

QModelIndex DatabaseBrowser::toSource(const QModelIndex &viewIndex) const
{
    return m_proxy->mapToSource(viewIndex);
}

QModelIndex DatabaseBrowser::fromSource(const QModelIndex &sourceIndex) const
{
    return m_proxy->mapFromSource(sourceIndex);
}

void DatabaseBrowser::setDatabase(const model::Database *database)
{
    m_database = database;
    m_model->setDatabase(database);
    m_add->setEnabled(database != nullptr);
    m_refineAll->setEnabled(database != nullptr);
    m_findSimilar->setEnabled(database != nullptr);
    m_filter->setEnabled(database != nullptr);
    m_type->setEnabled(database != nullptr);
    if (static_cast<DatabaseFilter *>(m_proxy)->active())
        m_model->fetchAll();
    updateTitle();
    showPreview({});
}

void DatabaseBrowser::updateTitle()
{
    if (!m_database) {
        m_title->setText(tr("No database is open: File > Database > Open… or New…"));
        return;
    }
    const QString name = m_database->name().empty() ? QString::fromStdString(m_database->rootFile().filename().string())
                                                    : QString::fromStdString(m_database->name());
    m_title->setText(tr("<b>%1</b> for %2: %3 objects%4")
                         .arg(name.toHtmlEscaped(), QString::fromStdString(m_database->handName()).toHtmlEscaped())
                         .arg(m_database->size())
                         .arg(m_database->isDirty() ? tr(", not saved") : QString()));
    m_title->setToolTip(QString::fromStdString(m_database->rootFile().string()));
}

void DatabaseBrowser::follow(const DatabaseChange &change)
{
    reload();
    using Kind = DatabaseChange::Kind;
    if (change.kind != Kind::Removed && change.kind != Kind::Saved && change.kind != Kind::HistoryCleared
        && !change.entry.isEmpty())
        reveal(change.entry);
}

void DatabaseBrowser::reload()
{
    // Expanded branches and the selection by what they are, since paths change with the tree.
    std::vector<model::NodePath> expanded;
    std::vector<QModelIndex> stack{ QModelIndex() };
    while (!stack.empty()) {
        const QModelIndex parent = stack.back();
        stack.pop_back();
        for (int r = 0; r < m_proxy->rowCount(parent); ++r) {
            const QModelIndex i = m_proxy->index(r, 0, parent);
            if (!m_view->isExpanded(i))
                continue;
            if (const model::NodeInfo *n = m_model->node(toSource(i)))
                expanded.push_back(n->path);
            stack.push_back(i);
        }
    }
    const QString entry = selectedEntry();
    const int grasp = selectedGrasp();
    m_model->reload();
    if (static_cast<DatabaseFilter *>(m_proxy)->active())
        m_model->fetchAll();
    std::sort(expanded.begin(), expanded.end(), [](const auto &a, const auto &b) { return a.size() < b.size(); });
    for (const model::NodePath &path : expanded) {
        const QModelIndex i = fromSource(m_model->indexForPath(path));
        if (i.isValid())
            m_view->expand(i);
    }
    updateTitle();
    if (!entry.isEmpty() && !reveal(entry, grasp))
        showPreview({});
}

bool DatabaseBrowser::reveal(const QString &entryName, int grasp)
{
    QModelIndex source = m_model->indexOfEntry(entryName);
    if (!source.isValid())
        return false;
    if (grasp >= 0 && grasp < m_model->rowCount(source))
        source = m_model->index(grasp, 0, source);
    QModelIndex at = fromSource(source);
    if (!at.isValid()) { // filtered out: show everything
        m_filter->clear();
        m_type->setCurrentIndex(0);
        at = fromSource(source);
    }
    for (QModelIndex p = at.parent(); p.isValid(); p = p.parent())
        m_view->expand(p);
    m_revealing = true;
    m_view->setCurrentIndex(at);
    m_revealing = false;
    m_view->scrollTo(at);
    return true;
}

QString DatabaseBrowser::selectedEntry() const
{
    return m_view->currentIndex().data(DatabaseModel::EntryNameRole).toString();
}

int DatabaseBrowser::selectedGrasp() const
{
    int g = -1;
    return m_model->grasp(toSource(m_view->currentIndex()), &g) ? g : -1;
}

QStringList DatabaseBrowser::families() const
{
    return m_model->families();
}

void DatabaseBrowser::applyFilter()
{
    auto *filter = static_cast<DatabaseFilter *>(m_proxy);
    const QString text = m_filter->text().trimmed();
    const QString type = m_type->currentData().toString();
    if (!text.isEmpty() || !type.isEmpty())
        m_model->fetchAll(); // a filter looks through the whole database
    filter->set(text, type);
    if (filter->active())
        m_view->expandAll();
}

void DatabaseBrowser::onCurrentChanged(const QModelIndex &current)
{
    showPreview(current);
    if (m_revealing)
        return;
    if (const model::Grasp *grasp = m_model->grasp(toSource(current)))
        emit graspActivated(*grasp, current.data(DatabaseModel::EntryNameRole).toString());
}

void DatabaseBrowser::showPreview(const QModelIndex &viewIndex)
{
    const QModelIndex source = toSource(viewIndex);
    int g = -1;
    if (const model::Grasp *grasp = m_model->grasp(source, &g))
        m_preview->setHtml(graspSummary(*grasp, g, *m_model->entry(source)));
    else if (const model::DatabaseEntry *entry = m_model->entry(source))
        m_preview->setHtml(entrySummary(*entry));
    else if (const model::NodeInfo *node = m_model->node(source))
        m_preview->setHtml(nodeSummary(*node, source.data().toString()));
    else if (m_database)
        m_preview->setHtml(tr("<p>%1 objects. Expand a branch to read it; select a grasp to load it into the "
                              "editor.</p>")
                               .arg(m_database->size()));
    else
        m_preview->clear();
}

void DatabaseBrowser::showContextMenu(const QPoint &at)
{
    if (!m_database)
        return;
    const QModelIndex index = m_view->indexAt(at);
    const QString entry = index.data(DatabaseModel::EntryNameRole).toString();
    QMenu menu(this);
    menu.addAction(tr("Add the Current Grasp…"), this, &DatabaseBrowser::addRequested);
    if (!entry.isEmpty()) {
        menu.addSeparator();
        menu.addAction(tr("Rename %1…").arg(entry), this, [this, index] {
            m_view->setCurrentIndex(index);
            QModelIndex name = index;
            if (m_model->kind(toSource(index)) == DatabaseModel::GraspKind)
                name = index.parent();
            m_view->edit(name.siblingAtColumn(DatabaseModel::NameColumn));
        });
        menu.addAction(tr("Move %1 to Another Leaf…").arg(entry), this, [this, entry] { emit moveRequested(entry); });
        menu.addAction(tr("Delete %1").arg(entry), this, [this, entry] { emit deleteRequested(entry); });
    }
    menu.exec(m_view->viewport()->mapToGlobal(at));
}

} // namespace gw::widgets
