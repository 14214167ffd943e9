#include "widgets/panels/device_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

namespace gw::widgets {

DevicePanel::DevicePanel(QWidget *parent)
    : QWidget(parent)
    , m_table(new QTableWidget(0, 4, this))
    , m_spec(new QLineEdit(this))
    , m_connect(new QPushButton(tr("Connect"), this))
    , m_disconnect(new QPushButton(tr("Disconnect"), this))
    , m_open(new QPushButton(tr("Capture Open Hand"), this))
    , m_fist(new QPushButton(tr("Capture Fist"), this))
    , m_record(new QPushButton(tr("Record"), this))
    , m_reference(new QPushButton(tr("Set Reference"), this))
    , m_profile(new QPushButton(tr("Save Profile"), this))
    , m_mapping(new QPushButton(tr("Mapping…"), this))
    , m_calibrate(new QPushButton(tr("Calibrate…"), this))
    , m_target(new QComboBox(this))
    , m_attached(new QComboBox(this))
    , m_clutch(new QCheckBox(tr("Clutch (the tracker drives the wrist)"), this))
    , m_dominant(new QCheckBox(tr("Dominant axis only"), this))
    , m_sensitivity(new QDoubleSpinBox(this))
    , m_deadZone(new QDoubleSpinBox(this))
    , m_hint(new QLabel(this))
{
    setObjectName("DevicePanel");
    m_table->setObjectName("DeviceTable");
    m_table->setHorizontalHeaderLabels({ tr("Device"), tr("Kind"), tr("Status"), tr("Values") });
    m_table->horizontalHeader()->setStretchLastSection(true);
    m_table->horizontalHeader()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
    m_table->horizontalHeader()->setSectionResizeMode(2, QHeaderView::ResizeToContents);
    m_table->setColumnWidth(0, 200);
    m_table->setWordWrap(false);
    setMinimumWidth(380);
    m_table->verticalHeader()->hide();
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setSelectionMode(QAbstractItemView::SingleSelection);
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_spec->setObjectName("DeviceSpec");
    m_spec->setPlaceholderText(tr("spacenav, polhemus:/dev/ttyUSB0, cyberglove:/dev/ttyUSB1, replay:FILE"));
    m_target->addItems({ tr("Moves the wrist"), tr("Moves the camera") });
    m_record->setCheckable(true);
    m_sensitivity->setRange(0.05, 20.0);
    m_sensitivity->setSingleStep(0.1);
    m_sensitivity->setValue(1.0);
    m_sensitivity->setPrefix(tr("sensitivity "));
    m_deadZone->setRange(0.0, 200.0);
    m_deadZone->setDecimals(0);
    m_deadZone->setValue(8.0);
    m_deadZone->setPrefix(tr("dead zone "));
    m_reference->setToolTip(tr("Hold the tracker aligned with the screen (x right, y up) and press: its motion then "
                               "moves the wrist as it moves on the screen"));
    m_profile->setToolTip(tr("Keep this calibration as your profile for this hand"));
    m_hint->setWordWrap(true);

    m_attached->setObjectName("DeviceAttached");
    m_attached->setToolTip(tr("What looks attached: choose one to connect it"));
    auto *connectRow = new QHBoxLayout;
    connectRow->addWidget(m_spec, 1);
    connectRow->addWidget(m_connect);
    auto *controls = new QGridLayout;
    controls->addWidget(m_disconnect, 0, 0);
    controls->addWidget(m_record, 0, 1);
    controls->addWidget(m_target, 1, 0, 1, 2);
    controls->addWidget(m_sensitivity, 2, 0);
    controls->addWidget(m_deadZone, 2, 1);
    controls->addWidget(m_dominant, 3, 0, 1, 2);
    controls->addWidget(m_clutch, 4, 0);
    controls->addWidget(m_reference, 4, 1);
    controls->addWidget(m_open, 5, 0);
    controls->addWidget(m_fist, 5, 1);
    controls->addWidget(m_mapping, 6, 0);
    controls->addWidget(m_profile, 6, 1);
    controls->addWidget(m_calibrate, 7, 0, 1, 2);
    auto *layout = new QVBoxLayout(this);
    layout->addWidget(m_attached);
    layout->addLayout(connectRow);
    layout->addWidget(m_table, 1);
    layout->addWidget(m_hint);
    layout->addLayout(controls);

    auto connectSpec = [this] {
        if (!m_spec->text().trimmed().isEmpty())
            emit connectRequested(m_spec->text().trimmed());
    };
    connect(m_connect, &QPushButton::clicked, this, connectSpec);
    connect(m_attached, &QComboBox::activated, this, [this](int i) {
        if (const QString spec = m_attached->itemData(i).toString(); !spec.isEmpty())
            m_spec->setText(spec);
    });
    connect(m_spec, &QLineEdit::returnPressed, this, connectSpec);
    connect(m_disconnect, &QPushButton::clicked, this, [this] { emit disconnectRequested(currentSpec()); });
    connect(m_target, &QComboBox::activated, this, [this](int i) { emit targetChosen(currentSpec(), i == 1); });
    connect(m_clutch, &QCheckBox::toggled, this, [this](bool on) { emit clutchChanged(currentSpec(), on); });
    connect(m_open, &QPushButton::clicked, this, [this] { emit captureOpenRequested(currentSpec()); });
    connect(m_fist, &QPushButton::clicked, this, [this] { emit captureFistRequested(currentSpec()); });
    connect(m_record, &QPushButton::toggled, this, [this](bool on) {
        m_record->setText(on ? tr("Stop Recording…") : tr("Record"));
        emit recordToggled(currentSpec(), on);
    });
    auto shaping = [this] {
        emit shapingChanged(currentSpec(), m_sensitivity->value(), m_deadZone->value(), m_dominant->isChecked());
    };
    connect(m_sensitivity, &QDoubleSpinBox::valueChanged, this, shaping);
    connect(m_deadZone, &QDoubleSpinBox::valueChanged, this, shaping);
    connect(m_dominant, &QCheckBox::toggled, this, shaping);
    connect(m_reference, &QPushButton::clicked, this, [this] { emit referenceRequested(currentSpec()); });
    connect(m_profile, &QPushButton::clicked, this, [this] { emit saveProfileRequested(currentSpec()); });
    connect(m_mapping, &QPushButton::clicked, this, [this] { emit mappingRequested(currentSpec()); });
    connect(m_calibrate, &QPushButton::clicked, this, [this] { emit calibrationRequested(currentSpec()); });
    connect(m_table, &QTableWidget::itemSelectionChanged, this, &DevicePanel::updateButtons);
    updateButtons();
}

void DevicePanel::setRows(const QList<Row> &rows)
{
    const QString chosen = currentSpec();
    m_rows = rows;
    m_table->setRowCount(int(rows.size()));
    for (int r = 0; r < rows.size(); ++r) {
        const Row &row = rows[r];
        const QStringList cells = { row.name, row.kind, row.status, row.values };
        for (int c = 0; c < cells.size(); ++c) {
            QTableWidgetItem *item = m_table->item(r, c);
            if (!item)
                m_table->setItem(r, c, item = new QTableWidgetItem);
            item->setText(cells[c]);
            item->setToolTip(c == 2 ? row.message : row.spec);
            if (c == 2)
                item->setForeground(row.status == "connected"                        ? QColor(0, 130, 0)
                        : row.status == "disconnected" || row.status == "connecting" ? QColor(180, 0, 0)
                                                                                     : QColor(90, 90, 90));
        }
        if (row.spec == chosen || (chosen.isEmpty() && r == rows.size() - 1))
            m_table->selectRow(r);
    }
    updateButtons();
}

void DevicePanel::setAttached(const QList<QPair<QString, QString>> &attached)
{
    QStringList now;
    for (const auto &a : attached)
        now << a.first;
    QStringList before;
    for (int i = 1; i < m_attached->count(); ++i)
        before << m_attached->itemData(i).toString();
    if (now == before && m_attached->count() > 0)
        return;
    m_attached->clear();
    m_attached->addItem(attached.isEmpty() ? tr("Nothing attached found")
                                           : tr("Attached: %n device(s)", nullptr, int(attached.size())));
    for (const auto &a : attached)
        m_attached->addItem(a.second + " (" + a.first + ")", a.first);
}

QString DevicePanel::currentSpec() const
{
    const int r = m_table->currentRow();
    return r >= 0 && r < m_rows.size() ? m_rows[r].spec : QString();
}

void DevicePanel::updateButtons()
{
    const int r = m_table->currentRow();
    const Row *row = r >= 0 && r < m_rows.size() ? &m_rows[r] : nullptr;
    m_disconnect->setEnabled(row);
    m_record->setEnabled(row);
    const bool sixDof = row && row->kind == "six-dof", tracker = row && row->kind == "tracker",
               glove = row && row->kind == "glove";
    for (QWidget *w : std::initializer_list<QWidget *>{ m_target, m_sensitivity, m_deadZone, m_dominant })
        w->setEnabled(sixDof);
    m_clutch->setEnabled(tracker);
    m_reference->setEnabled(tracker);
    for (QWidget *w : std::initializer_list<QWidget *>{ m_open, m_fist, m_mapping, m_profile, m_calibrate })
        w->setEnabled(glove);
    m_hint->setText(row ? row->name + ": " + row->message : tr("No device chosen."));
    if (row)
        m_target->setCurrentIndex(row->camera ? 1 : 0);
}

} // namespace gw::widgets
