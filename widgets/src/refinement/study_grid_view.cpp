#include "widgets/refinement/study_grid_view.h"

#include <QHeaderView>

namespace gw::widgets {

StudyGridView::StudyGridView(QWidget *parent)
    : QTableWidget(parent)
{
    setEditTriggers(QAbstractItemView::NoEditTriggers);
    setSelectionMode(QAbstractItemView::SingleSelection);
    horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    verticalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    connect(this, &QTableWidget::cellClicked, this, &StudyGridView::cellChosen);
}

QColor StudyGridView::green()
{
    return QColor(0x8f, 0xd1, 0x7f);
}

QColor StudyGridView::yellow()
{
    return QColor(0xf4, 0xd3, 0x5e);
}

QColor StudyGridView::red()
{
    return QColor(0xe8, 0x7a, 0x6e);
}

void StudyGridView::setTable(const QStringList &rows, const QStringList &columns, const QVector<QVector<Cell>> &cells)
{
    clear();
    setRowCount(int(rows.size()));
    setColumnCount(int(columns.size()));
    setVerticalHeaderLabels(rows);
    setHorizontalHeaderLabels(columns);
    for (int r = 0; r < cells.size() && r < rows.size(); ++r)
        for (int c = 0; c < cells[r].size() && c < columns.size(); ++c) {
            auto *item = new QTableWidgetItem(cells[r][c].text);
            item->setTextAlignment(Qt::AlignCenter);
            item->setBackground(cells[r][c].colour);
            item->setForeground(Qt::black);
            item->setToolTip(cells[r][c].toolTip);
            setItem(r, c, item);
        }
}

} // namespace gw::widgets
