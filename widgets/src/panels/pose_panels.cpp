#include "widgets/panels/pose_panels.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include <cmath>
#include <numbers>

namespace gw::widgets {

namespace {

constexpr double kDegrees = 180.0 / std::numbers::pi;

QDoubleSpinBox *lengthBox(QWidget *parent)
{
    auto *s = new QDoubleSpinBox(parent);
    s->setRange(-5000.0, 5000.0);
    s->setDecimals(1);
    s->setSuffix(QObject::tr(" mm"));
    s->setKeyboardTracking(false);
    s->setSingleStep(1.0);
    return s;
}

} // namespace

WristPosePanel::WristPosePanel(QWidget *parent)
    : QWidget(parent)
    , m_frame(new QComboBox(this))
{
    m_frame->addItems({ tr("World"), tr("Object") });
    auto *form = new QFormLayout(this);
    form->addRow(tr("Relative to"), m_frame);
    const char *names[6] = { QT_TR_NOOP("x"), QT_TR_NOOP("y"), QT_TR_NOOP("z"), QT_TR_NOOP("roll"), QT_TR_NOOP("pitch"),
        QT_TR_NOOP("yaw") };
    // rows in the order people say them: x, y, z, yaw, pitch, roll
    const int order[6] = { 0, 1, 2, 5, 4, 3 };
    for (int i = 0; i < 6; ++i) {
        if (i < 3) {
            m_spins[i] = lengthBox(this);
        } else {
            m_spins[i] = new QDoubleSpinBox(this);
            m_spins[i]->setRange(-180.0, 180.0);
            m_spins[i]->setWrapping(true);
            m_spins[i]->setDecimals(1);
            m_spins[i]->setSuffix(tr("°"));
            m_spins[i]->setKeyboardTracking(false);
        }
        m_spins[i]->setObjectName(QString("wrist:%1").arg(names[i]));
    }
    for (int i : order)
        form->addRow(tr(names[i]), m_spins[i]);
    for (int i = 0; i < 6; ++i)
        connect(m_spins[i], &QDoubleSpinBox::valueChanged, this, [this] {
            if (m_updating)
                return;
            Eigen::Matrix<double, 6, 1> v;
            for (int k = 0; k < 6; ++k)
                v[k] = m_spins[k]->value() / (k < 3 ? 1000.0 : kDegrees);
            emit poseEdited(v, frame());
        });
    connect(m_frame, &QComboBox::currentIndexChanged, this, &WristPosePanel::frameChanged);
}

WristPosePanel::Frame WristPosePanel::frame() const
{
    return static_cast<Frame>(m_frame->currentIndex());
}

void WristPosePanel::setPose(const Eigen::Matrix<double, 6, 1> &xyzRpy)
{
    m_updating = true;
    for (int k = 0; k < 6; ++k)
        m_spins[k]->setValue(xyzRpy[k] * (k < 3 ? 1000.0 : kDegrees));
    m_updating = false;
}

FingertipPanel::FingertipPanel(QWidget *parent)
    : QWidget(parent)
    , m_frame(new QComboBox(this))
    , m_grid(new QGridLayout)
{
    m_frame->addItems({ tr("World"), tr("Palm") });
    auto *layout = new QVBoxLayout(this);
    auto *top = new QFormLayout;
    top->addRow(tr("Relative to"), m_frame);
    layout->addLayout(top);
    layout->addLayout(m_grid);
    layout->addStretch(1);
    connect(m_frame, &QComboBox::currentIndexChanged, this, &FingertipPanel::frameChanged);
}

FingertipPanel::Frame FingertipPanel::frame() const
{
    return static_cast<Frame>(m_frame->currentIndex());
}

void FingertipPanel::setFingers(const QStringList &names)
{
    for (QWidget *w : m_rowWidgets)
        delete w;
    m_rowWidgets.clear();
    m_spins.clear();
    m_residuals.clear();
    for (int f = 0; f < names.size(); ++f) {
        auto *label = new QLabel(names[f], this);
        m_grid->addWidget(label, 2 * f, 0, 1, 3);
        m_rowWidgets.push_back(label);
        std::array<QDoubleSpinBox *, 3> boxes{};
        for (int a = 0; a < 3; ++a) {
            boxes[a] = lengthBox(this);
            boxes[a]->setObjectName(QString("fingertip:%1:%2").arg(names[f]).arg("xyz"[a]));
            m_grid->addWidget(boxes[a], 2 * f + 1, a);
            m_rowWidgets.push_back(boxes[a]);
            connect(boxes[a], &QDoubleSpinBox::valueChanged, this, [this, f] {
                if (m_updating)
                    return;
                const auto &b = m_spins[f];
                emit fingertipEdited(f, Eigen::Vector3d(b[0]->value(), b[1]->value(), b[2]->value()) / 1000.0, frame());
            });
        }
        auto *residual = new QLabel(this);
        residual->setObjectName(QString("residual:%1").arg(names[f]));
        m_grid->addWidget(residual, 2 * f, 2, Qt::AlignRight);
        m_rowWidgets.push_back(residual);
        m_spins.push_back(boxes);
        m_residuals.push_back(residual);
    }
}

void FingertipPanel::setPositions(const std::vector<Eigen::Vector3d> &positions)
{
    m_updating = true;
    for (std::size_t f = 0; f < positions.size() && f < m_spins.size(); ++f)
        for (int a = 0; a < 3; ++a)
            m_spins[f][a]->setValue(positions[f][a] * 1000.0);
    m_updating = false;
}

void FingertipPanel::setResidual(int finger, double residual)
{
    if (finger < 0 || finger >= static_cast<int>(m_residuals.size()))
        return;
    QLabel *l = m_residuals[finger];
    if (std::isnan(residual) || residual < 1e-4) {
        l->clear();
        return;
    }
    l->setText(tr("out of reach by %1 mm").arg(residual * 1000.0, 0, 'f', 1));
    l->setStyleSheet("color: #b03a2e");
}

QDoubleSpinBox *FingertipPanel::spinBox(int finger, int axis) const
{
    return finger >= 0 && finger < static_cast<int>(m_spins.size()) ? m_spins[finger][axis] : nullptr;
}

QString FingertipPanel::residualText(int finger) const
{
    return finger >= 0 && finger < static_cast<int>(m_residuals.size()) ? m_residuals[finger]->text() : QString();
}

GraspPanel::GraspPanel(QWidget *parent)
    : QWidget(parent)
    , m_type(new QComboBox(this))
    , m_preshape(new QComboBox(this))
    , m_phase(new QComboBox(this))
    , m_path(new QListWidget(this))
    , m_contacts(new QTableWidget(0, 3, this))
{
    m_type->addItem(tr("Fingertip (precision)"), "fingertip");
    m_type->addItem(tr("Whole hand (power)"), "whole-hand");
    auto *form = new QFormLayout(this);
    form->addRow(tr("Grasp type"), m_type);
    auto *apply = new QPushButton(tr("Apply"), this);
    auto *row = new QHBoxLayout;
    row->addWidget(m_preshape, 1);
    row->addWidget(apply);
    form->addRow(tr("Preshape"), row);
    auto *cylindrical = new QPushButton(tr("Align cylindrical"), this);
    auto *spherical = new QPushButton(tr("Align spherical"), this);
    cylindrical->setToolTip(
        tr("Move the wrist so C_h = 1/4 P1 + 1/4 P2 + 1/2 P3 meets the object's centre, X on its long axis"));
    spherical->setToolTip(tr("Move the wrist so C_h = (P1 + P2 + P3) / 3 meets the object's centre"));
    auto *align = new QHBoxLayout;
    align->addWidget(cylindrical);
    align->addWidget(spherical);
    form->addRow(tr("Align to object"), align);
    m_phase->addItems({ "approach", "preshape", "close" });
    m_phase->setEditable(true);
    auto *record = new QPushButton(tr("Record"), this);
    auto *remove = new QPushButton(tr("Remove"), this);
    auto *play = new QPushButton(tr("Play"), this);
    record->setToolTip(tr("Add the hand as it is now to the finger path, one second after the last waypoint"));
    auto *pathButtons = new QHBoxLayout;
    pathButtons->addWidget(m_phase, 1);
    pathButtons->addWidget(record);
    pathButtons->addWidget(remove);
    pathButtons->addWidget(play);
    m_path->setMaximumHeight(90);
    form->addRow(tr("Finger path"), pathButtons);
    form->addRow(QString(), m_path);
    m_contacts->setHorizontalHeaderLabels({ tr("Finger"), tr("Force"), tr("Active") });
    m_contacts->verticalHeader()->hide();
    m_contacts->horizontalHeader()->setStretchLastSection(true);
    m_contacts->setMaximumHeight(130);
    form->addRow(tr("Contacts"), m_contacts);
    connect(record, &QPushButton::clicked, this, [this] { emit recordRequested(m_phase->currentText()); });
    connect(remove, &QPushButton::clicked, this, [this] {
        if (m_path->currentRow() >= 0)
            emit removeRequested(m_path->currentRow());
    });
    connect(play, &QPushButton::clicked, this, &GraspPanel::playRequested);
    connect(m_type, &QComboBox::currentIndexChanged, this, [this] {
        if (!m_updating)
            emit graspTypeChosen(m_type->currentData().toString());
    });
    connect(apply, &QPushButton::clicked, this, [this] { emit preshapeChosen(m_preshape->currentText()); });
    connect(cylindrical, &QPushButton::clicked, this, [this] { emit alignRequested(true); });
    connect(spherical, &QPushButton::clicked, this, [this] { emit alignRequested(false); });
}

void GraspPanel::setPath(const QStringList &waypoints)
{
    const int row = m_path->currentRow();
    m_path->clear();
    m_path->addItems(waypoints);
    m_path->setCurrentRow(std::min(row, m_path->count() - 1));
}

void GraspPanel::setContacts(const QStringList &fingers, const std::vector<std::pair<double, bool>> &contacts)
{
    m_updating = true;
    m_contacts->setRowCount(fingers.size());
    for (int f = 0; f < fingers.size(); ++f) {
        auto *name = new QTableWidgetItem(fingers[f]);
        name->setFlags(Qt::ItemIsEnabled);
        m_contacts->setItem(f, 0, name);
        auto *force = qobject_cast<QDoubleSpinBox *>(m_contacts->cellWidget(f, 1));
        auto *active = qobject_cast<QCheckBox *>(m_contacts->cellWidget(f, 2));
        if (!force) {
            force = new QDoubleSpinBox;
            force->setRange(0.0, 500.0);
            force->setDecimals(2);
            force->setSuffix(tr(" N"));
            force->setKeyboardTracking(false);
            active = new QCheckBox;
            m_contacts->setCellWidget(f, 1, force);
            m_contacts->setCellWidget(f, 2, active);
            auto changed = [this, f, force, active] {
                if (!m_updating)
                    emit contactEdited(f, force->value(), active->isChecked());
            };
            connect(force, &QDoubleSpinBox::valueChanged, this, changed);
            connect(active, &QCheckBox::toggled, this, changed);
        }
        if (f < static_cast<int>(contacts.size())) {
            force->setValue(contacts[f].first);
            active->setChecked(contacts[f].second);
        }
    }
    m_updating = false;
}

void GraspPanel::setPreshapes(const QStringList &names)
{
    m_preshape->clear();
    m_preshape->addItems(names);
}

void GraspPanel::setGraspType(const QString &type)
{
    m_updating = true;
    m_type->setCurrentIndex(std::max(0, m_type->findData(type)));
    m_updating = false;
}

} // namespace gw::widgets
