#include "input/glove_mapping_dialog.h"

#include <QDialogButtonBox>
#include <QHeaderView>
#include <QLabel>
#include <QMessageBox>
#include <QTableWidget>
#include <QVBoxLayout>

#include <cmath>

namespace gw::app {

GloveMappingDialog::GloveMappingDialog(const devices::GloveCalibration &c, QWidget *parent)
    : QDialog(parent)
    , m_calibration(c)
    , m_table(new QTableWidget(int(c.joints.size()) + 2, int(c.sensors.size()), this))
{
    setWindowTitle(tr("Glove Mapping"));
    setObjectName("GloveMappingDialog");
    QStringList rows{ tr("open (raw)"), tr("fist (raw)") }, columns;
    for (const std::string &j : c.joints)
        rows << QString::fromStdString(j);
    for (const std::string &s : c.sensors)
        columns << QString::fromStdString(s);
    m_table->setVerticalHeaderLabels(rows);
    m_table->setHorizontalHeaderLabels(columns);
    for (int s = 0; s < int(c.sensors.size()); ++s) {
        m_table->setItem(0, s, new QTableWidgetItem(QString::number(c.open[std::size_t(s)])));
        m_table->setItem(1, s, new QTableWidgetItem(QString::number(c.fist[std::size_t(s)])));
        for (int j = 0; j < int(c.joints.size()); ++j)
            m_table->setItem(j + 2, s, new QTableWidgetItem(QString::number(c.sensorToJoint(j, s))));
    }
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    auto *layout = new QVBoxLayout(this);
    auto *help = new QLabel(tr("A joint's place in its range (0 lower limit, 1 upper) is the sum of each sensor's "
                               "bend (0 open, 1 fist) times its weight: several weights in a row make a synergy."),
        this);
    help->setWordWrap(true);
    layout->addWidget(help);
    layout->addWidget(m_table, 1);
    layout->addWidget(buttons);
    resize(900, 420);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(buttons, &QDialogButtonBox::accepted, this, [this] {
        devices::GloveCalibration ignored;
        QString error;
        if (calibration(ignored, &error))
            accept();
        else
            QMessageBox::warning(this, tr("Glove Mapping"), error);
    });
}

bool GloveMappingDialog::calibration(devices::GloveCalibration &out, QString *error) const
{
    devices::GloveCalibration c = m_calibration;
    for (int r = 0; r < m_table->rowCount(); ++r)
        for (int s = 0; s < m_table->columnCount(); ++s) {
            bool ok = false;
            const QTableWidgetItem *item = m_table->item(r, s);
            const double v = item ? item->text().toDouble(&ok) : 0.0;
            if (!ok || !std::isfinite(v)) {
                if (error)
                    *error = tr("%1, %2: '%3' is not a number")
                                 .arg(m_table->verticalHeaderItem(r)->text(), m_table->horizontalHeaderItem(s)->text(),
                                     item ? item->text() : QString());
                return false;
            }
            if (r == 0)
                c.open[std::size_t(s)] = v;
            else if (r == 1)
                c.fist[std::size_t(s)] = v;
            else
                c.sensorToJoint(r - 2, s) = v;
        }
    out = std::move(c);
    return true;
}

} // namespace gw::app
