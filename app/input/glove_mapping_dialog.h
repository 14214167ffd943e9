#pragma once

#include "devices/mapping.h"

#include <QDialog>

class QTableWidget;

namespace gw::app {

/// The mapping editor of a glove: its calibration's joints-by-sensors matrix as a table (a row per
/// joint, a column per sensor, each cell the weight of that sensor's bend in that joint's place in
/// its range), and each sensor's open and fist values in the first two rows.
class GloveMappingDialog : public QDialog {
    Q_OBJECT

public:
    GloveMappingDialog(const devices::GloveCalibration &calibration, QWidget *parent = nullptr);
    QTableWidget *table() const { return m_table; }
    /// The calibration as edited; false with `error` naming the first cell that is not a finite number.
    bool calibration(devices::GloveCalibration &out, QString *error) const;

private:
    devices::GloveCalibration m_calibration;
    QTableWidget *m_table;
};

} // namespace gw::app
