#pragma once

#include "database/similar_grasps.h"

#include "model/database/database.h"

#include <QDialog>
#include <QImage>

#include <vector>

class QCheckBox;
class QLabel;
class QTableWidget;
class QTextBrowser;

namespace gw::app {

/// Grasp > Find Similar: the k entries of the database most like the object being edited, each
/// with a thumbnail of its grasp, its distance and the distance per descriptor component (why it
/// was chosen); Use Grasp transfers the chosen one onto the object (interpolated with near matches
/// and refined when asked).
class FindSimilarDialog : public QDialog {
    Q_OBJECT

public:
    /// `components` names the parts of the metric, as the database has them; `thumbnails` one per
    /// hit (null ones are left blank).
    FindSimilarDialog(const QString &objectName, const std::vector<model::QueryHit> &hits,
        const std::vector<model::DescriptorComponent> &components, const std::vector<QImage> &thumbnails,
        QWidget *parent = nullptr);

    const std::vector<model::QueryHit> &hits() const { return m_hits; }
    /// The chosen hit (the table's current row) and its first grasp.
    TransferRequest request() const;
    bool refine() const;

    QTableWidget *table() const { return m_table; }
    QTextBrowser *breakdown() const { return m_breakdown; }
    QCheckBox *refineBox() const { return m_refine; }
    QCheckBox *interpolateBox() const { return m_interpolate; }

private:
    void showBreakdown(int row);

    std::vector<model::QueryHit> m_hits;
    std::vector<model::DescriptorComponent> m_components;
    QTableWidget *m_table;
    QTextBrowser *m_breakdown;
    QCheckBox *m_refine, *m_interpolate;
};

} // namespace gw::app
