#include "widgets/device_panel.h"

#include <QCheckBox>
#include <QComboBox>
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
    , m_target(new QComboBox(this))
    , m_clutch(new QCheckBox(tr("Clutch (the tracker drives the wrist)"), this))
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
    m_hint->setWordWrap(true);

    auto *connectRow = new QHBoxLayout;
    connectRow->addWidget(m_spec, 1);
    connectRow->addWidget(m_connect);
    auto *controls = new QGridLayout;
    controls->addWidget(m_disconnect, 0, 0);
    controls->addWidget(m_record, 0, 1);
    controls->addWidget(m_target, 1, 0, 1, 2);
    controls->addWidget(m_clutch, 2, 0, 1, 2);
    controls->addWidget(m_open, 3, 0);
    controls->addWidget(m_fist, 3, 1);
    auto *layout = new QVBoxLayout(this);
    layout->addLayout(connectRow);
    layout->addWidget(m_table, 1);
    layout->addWidget(m_hint);
    layout->addLayout(controls);

    auto connectSpec = [this] {
        if (!m_spec->text().trimmed().isEmpty())
            emit connectRequested(m_spec->text().trimmed());
    };
    connect(m_connect, &QPushButton::clicked, this, connectSpec);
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
    m_target->setEnabled(row && row->kind == "six-dof");
    m_clutch->setEnabled(row && row->kind == "tracker");
    m_open->setEnabled(row && row->kind == "glove");
    m_fist->setEnabled(row && row->kind == "glove");
    m_hint->setText(row ? row->name + ": " + row->message : tr("No device chosen."));
}

} // namespace gw::widgets
