#pragma once

#include <QWidget>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;

namespace gw::model {
struct GraspObject;
struct SurfaceProperties;
} // namespace gw::model

namespace gw::widgets {

/// The object's surface (friction, rigid or soft with a stiffness, fragile) and mass, with what its
/// geometry measures. Shows the object it is given; reports what the user changed.
class ObjectPanel : public QWidget {
    Q_OBJECT

public:
    explicit ObjectPanel(QWidget *parent = nullptr);
    /// Shows an object (nullptr: none) without emitting.
    void setObject(const model::GraspObject *object);

    QDoubleSpinBox *frictionBox() const { return m_friction; }
    QComboBox *softnessBox() const { return m_softness; }
    QDoubleSpinBox *stiffnessBox() const { return m_stiffness; }
    QCheckBox *fragileBox() const { return m_fragile; }
    QDoubleSpinBox *massBox() const { return m_mass; }

signals:
    void surfaceEdited(const model::SurfaceProperties &surface);
    /// Kilograms.
    void massEdited(double mass);

private:
    void emitSurface();

    QLabel *m_name;
    QLabel *m_measures;
    QDoubleSpinBox *m_friction;
    QComboBox *m_softness;
    QDoubleSpinBox *m_stiffness;
    QCheckBox *m_fragile;
    QDoubleSpinBox *m_mass;
    bool m_updating = false;
};

} // namespace gw::widgets
