#include "widgets/panels/object_panel.h"

#include "model/bodies/object.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>

namespace gw::widgets {

ObjectPanel::ObjectPanel(QWidget *parent)
    : QWidget(parent)
    , m_name(new QLabel(this))
    , m_measures(new QLabel(this))
    , m_friction(new QDoubleSpinBox(this))
    , m_softness(new QComboBox(this))
    , m_stiffness(new QDoubleSpinBox(this))
    , m_fragile(new QCheckBox(tr("Fragile: keep grasp forces low"), this))
    , m_mass(new QDoubleSpinBox(this))
{
    m_friction->setRange(0.0, 3.0);
    m_friction->setDecimals(2);
    m_friction->setSingleStep(0.05);
    m_softness->addItems({ tr("Rigid"), tr("Soft") });
    m_stiffness->setRange(0.0, 1e7);
    m_stiffness->setDecimals(0);
    m_stiffness->setSuffix(tr(" N/m"));
    m_mass->setRange(0.1, 1e6);
    m_mass->setDecimals(1);
    m_mass->setSuffix(tr(" g"));
    for (QDoubleSpinBox *b : { m_friction, m_stiffness, m_mass })
        b->setKeyboardTracking(false);
    m_measures->setWordWrap(true);
    auto *form = new QFormLayout(this);
    form->addRow(tr("Object"), m_name);
    form->addRow(tr("Friction"), m_friction);
    form->addRow(tr("Softness"), m_softness);
    form->addRow(tr("Stiffness"), m_stiffness);
    form->addRow(QString(), m_fragile);
    form->addRow(tr("Mass"), m_mass);
    form->addRow(tr("Geometry"), m_measures);
    connect(m_friction, &QDoubleSpinBox::valueChanged, this, &ObjectPanel::emitSurface);
    connect(m_stiffness, &QDoubleSpinBox::valueChanged, this, &ObjectPanel::emitSurface);
    connect(m_softness, &QComboBox::currentIndexChanged, this, &ObjectPanel::emitSurface);
    connect(m_fragile, &QCheckBox::toggled, this, &ObjectPanel::emitSurface);
    connect(m_mass, &QDoubleSpinBox::valueChanged, this, [this](double grams) {
        if (!m_updating)
            emit massEdited(grams / 1000.0);
    });
    setObject(nullptr);
}

void ObjectPanel::emitSurface()
{
    m_stiffness->setEnabled(m_softness->currentIndex() == 1);
    if (m_updating)
        return;
    model::SurfaceProperties s;
    s.friction = m_friction->value();
    s.soft = m_softness->currentIndex() == 1;
    s.stiffness = s.soft ? std::max(1.0, m_stiffness->value()) : 0.0;
    s.fragile = m_fragile->isChecked();
    emit surfaceEdited(s);
}

void ObjectPanel::setObject(const model::GraspObject *object)
{
    m_updating = true;
    setEnabled(object != nullptr);
    if (object) {
        m_name->setText(
            QString::fromStdString(object->name) + (object->isArticulated() ? tr(" (articulated)") : QString()));
        m_friction->setValue(object->surface.friction);
        m_softness->setCurrentIndex(object->surface.soft ? 1 : 0);
        m_stiffness->setValue(object->surface.stiffness);
        m_stiffness->setEnabled(object->surface.soft);
        m_fragile->setChecked(object->surface.fragile);
        m_mass->setValue(object->mass.mass * 1000.0);
        const auto &e = object->measures.extents;
        m_measures->setText(tr("%1 x %2 x %3 mm, %4 cm³, mass from %5")
                                .arg(e[0] * 1000, 0, 'f', 1)
                                .arg(e[1] * 1000, 0, 'f', 1)
                                .arg(e[2] * 1000, 0, 'f', 1)
                                .arg(object->measures.volume * 1e6, 0, 'f', 1)
                                .arg(QString::fromStdString(object->mass.source)));
    } else {
        m_name->setText(tr("No object loaded."));
        m_measures->clear();
    }
    m_updating = false;
}

} // namespace gw::widgets
