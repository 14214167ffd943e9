#include "database/find_similar_dialog.h"

#include <QCheckBox>
#include <QDialogButtonBox>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QTextBrowser>
#include <QVBoxLayout>

#include <algorithm>

namespace gw::app {

namespace {

enum Column { EntryColumn, FamilyColumn, DistanceColumn, GraspColumn, ColumnCount };

QString graspLabel(const model::DatabaseEntry &e)
{
    if (e.grasps.empty())
        return FindSimilarDialog::tr("no grasp");
    const model::Grasp &g = e.grasps.front();
    QString text = QString::fromStdString(g.type + ", " + g.algorithm);
    if (g.validation)
        text += g.validation->passed ? FindSimilarDialog::tr(", validated")
                                     : FindSimilarDialog::tr(", failed validation");
    return text;
}

} // namespace

FindSimilarDialog::FindSimilarDialog(const QString &objectName, const std::vector<model::QueryHit> &hits,
    const std::vector<model::DescriptorComponent> &components, const std::vector<QImage> &thumbnails, QWidget *parent)
    : QDialog(parent)
    , m_hits(hits)
    , m_components(components)
    , m_table(new QTableWidget(int(hits.size()), ColumnCount, this))
    , m_breakdown(new QTextBrowser(this))
    , m_refine(new QCheckBox(tr("Refine and validate"), this))
    , m_interpolate(new QCheckBox(tr("Interpolate with matches about as near"), this))
{
    setObjectName("FindSimilarDialog");
    setWindowTitle(tr("Find Similar"));
    auto *title = new QLabel(
        tr("The objects of the database most like <b>%1</b>, nearest first:").arg(objectName.toHtmlEscaped()), this);
    m_table->setObjectName("FindSimilarTable");
    m_table->setHorizontalHeaderLabels({ tr("Object"), tr("Family"), tr("Distance"), tr("Grasp") });
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setSelectionMode(QAbstractItemView::SingleSelection);
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->verticalHeader()->hide();
    QSize icon(0, 0);
    for (const QImage &t : thumbnails)
        if (!t.isNull())
            icon = icon.expandedTo(t.size());
    m_table->setIconSize(icon);
    m_table->verticalHeader()->setDefaultSectionSize(std::max(28, icon.height() + 6));
    for (std::size_t i = 0; i < hits.size(); ++i) {
        const model::DatabaseEntry &e = hits[i].entry;
        auto *name = new QTableWidgetItem(QString::fromStdString(e.name));
        if (i < thumbnails.size() && !thumbnails[i].isNull())
            name->setIcon(QIcon(QPixmap::fromImage(thumbnails[i])));
        m_table->setItem(int(i), EntryColumn, name);
        m_table->setItem(int(i), FamilyColumn, new QTableWidgetItem(QString::fromStdString(e.family)));
        auto *distance = new QTableWidgetItem(QString::number(hits[i].distance, 'f', 3));
        distance->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
        m_table->setItem(int(i), DistanceColumn, distance);
        m_table->setItem(int(i), GraspColumn, new QTableWidgetItem(graspLabel(e)));
    }
    m_table->horizontalHeader()->setSectionResizeMode(EntryColumn, QHeaderView::ResizeToContents);
    m_table->horizontalHeader()->setSectionResizeMode(GraspColumn, QHeaderView::Stretch);
    m_breakdown->setObjectName("FindSimilarBreakdown");
    m_breakdown->setMinimumHeight(150);
    m_refine->setChecked(true);
    m_refine->setToolTip(tr("Run the refinement search on the transferred grasp and validate it in simulation"));
    m_interpolate->setChecked(true);
    m_interpolate->setToolTip(tr("Blend the wrist pose and preshape of the next matches within 25 % of this one's "
                                 "distance, weighted by inverse distance"));

    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Cancel, this);
    QPushButton *use = buttons->addButton(tr("Use Grasp"), QDialogButtonBox::AcceptRole);
    use->setObjectName("FindSimilarUse");
    use->setDefault(true);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(m_table, &QTableWidget::currentCellChanged, this, [this, use](int row) {
        showBreakdown(row);
        use->setEnabled(row >= 0 && !m_hits[std::size_t(row)].entry.grasps.empty());
    });
    connect(m_table, &QTableWidget::cellDoubleClicked, this, [this] { accept(); });

    auto *layout = new QVBoxLayout(this);
    layout->addWidget(title);
    layout->addWidget(m_table, 3);
    layout->addWidget(m_breakdown, 2);
    layout->addWidget(m_refine);
    layout->addWidget(m_interpolate);
    layout->addWidget(buttons);
    resize(720, 640);
    if (!hits.empty())
        m_table->setCurrentCell(0, EntryColumn);
    else
        use->setEnabled(false);
}

TransferRequest FindSimilarDialog::request() const
{
    TransferRequest r;
    r.hit = std::size_t(std::max(0, m_table->currentRow()));
    r.grasp = 0;
    r.interpolate = m_interpolate->isChecked();
    return r;
}

bool FindSimilarDialog::refine() const
{
    return m_refine->isChecked();
}

void FindSimilarDialog::showBreakdown(int row)
{
    if (row < 0 || std::size_t(row) >= m_hits.size()) {
        m_breakdown->clear();
        return;
    }
    const model::QueryHit &h = m_hits[std::size_t(row)];
    const double largest = h.components.empty() ? 0.0 : *std::max_element(h.components.begin(), h.components.end());
    QString html = tr("<b>%1</b> at distance %2, the sum of:<table cellspacing=2>")
                       .arg(QString::fromStdString(h.entry.name).toHtmlEscaped())
                       .arg(h.distance, 0, 'f', 3);
    for (std::size_t c = 0; c < h.components.size() && c < m_components.size(); ++c) {
        const int width = largest > 0 ? int(160 * h.components[c] / largest) : 0;
        html += QStringLiteral("<tr><td>%1</td><td align=right>%2</td><td><table cellspacing=0 cellpadding=0><tr>"
                               "<td bgcolor=#4a7fb5 width=%3 height=10></td></tr></table></td></tr>")
                    .arg(QString::fromStdString(m_components[c].name).toHtmlEscaped())
                    .arg(h.components[c], 0, 'f', 3)
                    .arg(std::max(1, width));
    }
    html += QStringLiteral("</table>");
    m_breakdown->setHtml(html);
}

} // namespace gw::app
