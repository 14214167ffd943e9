#pragma once

#include "widgets/refinement/refinement_panel.h"

#include <QWidget>

#include <optional>

class QChartView;
class QLineSeries;

namespace gw::widgets {

/// The colour of contact `index`'s lines, which the panel's table of contacts uses as the legend.
QColor contactColour(int index);

/// The two plots of a validation: each contact's normal force with its commanded force (dashed),
/// and the object's drift (translation in mm on the left axis, rotation in degrees on the right)
/// under the tolerance. Both name the phases along the top and draw their boundaries; the phase
/// in which the grasp failed is shaded.
class ValidationCharts : public QWidget {
    Q_OBJECT

public:
    explicit ValidationCharts(QWidget *parent = nullptr);

    void setTrace(const RefinementPanel::Trace &trace);
    /// A vertical line at `time` seconds in both plots (the replay's frame); empty removes it.
    void setCursor(std::optional<double> time);

private:
    QChartView *m_forces;
    QChartView *m_drift;
    QLineSeries *m_forceCursor = nullptr;
    QLineSeries *m_driftCursor = nullptr;
};

} // namespace gw::widgets
