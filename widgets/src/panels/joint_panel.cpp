#include "widgets/panels/joint_panel.h"

#include "model/kinematics/kinematic_model.h"

#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QLabel>
#include <QSlider>

#include <cmath>
#include <numbers>

namespace gw::widgets {

struct JointPanel::Row {
    int qIndex = -1;
    double scale = 1.0;              ///< display units per model unit: degrees per radian or millimetres per metre
    double lower = 0.0, upper = 0.0; ///< model units
    int mergeKey = 0;
    int dragStartPosition = 0; ///< where the current drag began, to give back the exact start value
    double dragStartValue = 0.0;
    double value = 0.0; ///< the value last shown or emitted, model units
    QLabel *label = nullptr;
    QSlider *slider = nullptr;
    QDoubleSpinBox *spin = nullptr;

    int sliderPosition(double value) const { return static_cast<int>(std::lround(value * scale * kStepsPerUnit)); }
};

JointPanel::JointPanel(QWidget *parent)
    : QWidget(parent)
    , m_grid(new QGridLayout(this))
    , m_empty(new QLabel(this))
{
    m_grid->setColumnStretch(1, 1);
    m_empty->setText(tr("No hand loaded."));
    m_empty->setAlignment(Qt::AlignCenter);
    m_grid->addWidget(m_empty, 0, 0, 1, 3);
}

JointPanel::~JointPanel() = default;

void JointPanel::setModel(std::shared_ptr<const model::KinematicModel> model)
{
    for (auto &row : m_rows) {
        delete row->label;
        delete row->slider;
        delete row->spin;
    }
    m_rows.clear();
    m_model = std::move(model);
    m_empty->setVisible(!m_model || m_model->nq() == 0);
    if (!m_model)
        return;

    int line = 1;
    for (int j : m_model->actuatedJoints()) {
        const model::Joint &joint = m_model->joints()[j];
        if (joint.qSize != 1)
            continue;
        auto row = std::make_unique<Row>();
        row->qIndex = joint.qIndex;
        const bool linear = joint.type == model::JointType::Prismatic;
        row->scale = linear ? 1000.0 : 180.0 / std::numbers::pi;
        row->lower = joint.hasLimits ? joint.lower : (linear ? -1.0 : -std::numbers::pi);
        row->upper = joint.hasLimits ? joint.upper : (linear ? 1.0 : std::numbers::pi);

        row->label = new QLabel(QString::fromStdString(joint.name), this);
        row->label->setToolTip(tr("%1 joint '%2', limits %3 to %4 %5")
                                   .arg(QString::fromUtf8(model::jointTypeName(joint.type).data()))
                                   .arg(QString::fromStdString(joint.name))
                                   .arg(row->lower * row->scale, 0, 'f', 1)
                                   .arg(row->upper * row->scale, 0, 'f', 1)
                                   .arg(linear ? tr("mm") : tr("°")));
        row->slider = new QSlider(Qt::Horizontal, this);
        row->slider->setObjectName(QString::fromStdString("slider:" + joint.name));
        row->slider->setRange(row->sliderPosition(row->lower), row->sliderPosition(row->upper));
        row->slider->setSingleStep(kStepsPerUnit);
        row->slider->setPageStep(10 * kStepsPerUnit);
        row->spin = new QDoubleSpinBox(this);
        row->spin->setObjectName(QString::fromStdString("spin:" + joint.name));
        row->spin->setDecimals(1);
        row->spin->setRange(row->lower * row->scale, row->upper * row->scale);
        row->spin->setSuffix(linear ? tr(" mm") : tr("°"));
        row->spin->setKeyboardTracking(false);
        row->spin->setAccelerated(true);

        Row *r = row.get();
        connect(row->slider, &QSlider::sliderPressed, this, [this, r] {
            r->mergeKey = ++m_dragSerial;
            r->dragStartPosition = r->slider->sliderPosition();
            r->dragStartValue = r->value;
        });
        connect(row->slider, &QSlider::sliderReleased, this, [r] { r->mergeKey = 0; });
        connect(row->slider, &QSlider::valueChanged, this, [this, r](int position) { onSlider(*r, position); });
        connect(row->spin, &QDoubleSpinBox::valueChanged, this, [this, r](double v) { onSpinBox(*r, v); });

        m_grid->addWidget(row->label, line, 0);
        m_grid->addWidget(row->slider, line, 1);
        m_grid->addWidget(row->spin, line, 2);
        ++line;
        m_rows.push_back(std::move(row));
    }
    m_grid->setRowStretch(line, 1);
    setConfiguration(m_model->neutralConfiguration());
}

void JointPanel::setConfiguration(const Eigen::VectorXd &q)
{
    m_updating = true;
    for (auto &row : m_rows) {
        if (row->qIndex >= q.size())
            continue;
        const double v = q[row->qIndex];
        row->value = v;
        if (!row->slider->isSliderDown())
            row->slider->setValue(row->sliderPosition(v));
        row->spin->setValue(v * row->scale);
    }
    m_updating = false;
}

QSlider *JointPanel::slider(int qIndex) const
{
    for (const auto &row : m_rows)
        if (row->qIndex == qIndex)
            return row->slider;
    return nullptr;
}

QDoubleSpinBox *JointPanel::spinBox(int qIndex) const
{
    for (const auto &row : m_rows)
        if (row->qIndex == qIndex)
            return row->spin;
    return nullptr;
}

void JointPanel::onSlider(Row &row, int position)
{
    if (m_updating)
        return;
    const bool dragging = row.slider->isSliderDown();
    // A drag back to where it began gives back the exact start value, so the edit cancels out.
    const double value = dragging && position == row.dragStartPosition
        ? row.dragStartValue
        : std::clamp(position / (row.scale * kStepsPerUnit), row.lower, row.upper);
    emit jointEdited(row.qIndex, value, dragging ? row.mergeKey : 0);
}

void JointPanel::onSpinBox(Row &row, double displayValue)
{
    if (m_updating)
        return;
    emit jointEdited(row.qIndex, std::clamp(displayValue / row.scale, row.lower, row.upper), 0);
}

} // namespace gw::widgets
