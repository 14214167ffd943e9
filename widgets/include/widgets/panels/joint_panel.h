#pragma once

#include <Eigen/Core>

#include <QWidget>

#include <memory>
#include <vector>

class QDoubleSpinBox;
class QGridLayout;
class QLabel;
class QSlider;

namespace gw::model {
class KinematicModel;
}

namespace gw::widgets {

/// One slider and spin box per actuated joint of a hand: degrees for revolute joints, millimetres
/// for prismatic ones, within the joint's limits. It shows the configuration it is given and
/// reports what the user changed; mimic joints have no row (they follow their leaders in the
/// model).
class JointPanel : public QWidget {
    Q_OBJECT

public:
    explicit JointPanel(QWidget *parent = nullptr);
    ~JointPanel() override;

    /// Builds the rows for a model (nullptr: none). Only 1-DOF actuated joints get a row.
    void setModel(std::shared_ptr<const model::KinematicModel> model);
    /// Shows a configuration (radians, metres) without emitting jointEdited().
    void setConfiguration(const Eigen::VectorXd &q);

    int rowCount() const { return static_cast<int>(m_rows.size()); }
    /// The widgets of the row for configuration coordinate `qIndex`, nullptr when it has none.
    QSlider *slider(int qIndex) const;
    QDoubleSpinBox *spinBox(int qIndex) const;

    /// Slider steps per degree (revolute) or per millimetre (prismatic).
    static constexpr int kStepsPerUnit = 10;

signals:
    /// The user set coordinate `qIndex` to `value` (radians or metres). Edits with the same
    /// non-zero `mergeKey` belong to one continuous drag and may be merged into one undo step.
    void jointEdited(int qIndex, double value, int mergeKey);

private:
    struct Row;
    void onSlider(Row &row, int position);
    void onSpinBox(Row &row, double displayValue);

    std::shared_ptr<const model::KinematicModel> m_model;
    std::vector<std::unique_ptr<Row>> m_rows;
    QGridLayout *m_grid;
    QLabel *m_empty;
    int m_dragSerial = 0;
    bool m_updating = false;
};

} // namespace gw::widgets
