#pragma once

#include <QColor>
#include <QString>
#include <QStringList>
#include <QTableWidget>
#include <QVector>

namespace gw::widgets {

/// The parametric study's table (the paper's TABLE I): one cell per location, rows and columns
/// labelled, each cell a text and a colour. Clicking a cell emits cellChosen.
class StudyGridView : public QTableWidget {
    Q_OBJECT

public:
    struct Cell {
        QString text;
        QColor colour;
        QString toolTip;
    };

    explicit StudyGridView(QWidget *parent = nullptr);

    /// Shows a table: `rows` x `columns` labels, cells[row][column].
    void setTable(const QStringList &rows, const QStringList &columns, const QVector<QVector<Cell>> &cells);
    /// The colours a study's cells take: every angle held, one failed, more failed.
    static QColor green();
    static QColor yellow();
    static QColor red();

signals:
    void cellChosen(int row, int column);
};

} // namespace gw::widgets
