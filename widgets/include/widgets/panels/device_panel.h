#pragma once

#include <QStringList>
#include <QWidget>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QTableWidget;

namespace gw::widgets {

/// The Devices panel: the devices attached to the session with their status and live values, a
/// field to connect one by spec, and for the chosen device disconnect, what a 6-DOF mouse drives,
/// a tracker's clutch, a glove's calibration (capture open hand and fist) and recording. It holds no
/// devices: the application fills it and answers its signals.
class DevicePanel : public QWidget {
    Q_OBJECT

public:
    explicit DevicePanel(QWidget *parent = nullptr);

    /// One row per device: spec, name, kind ("six-dof", "tracker", "glove"), status and its sentence.
    struct Row {
        QString spec, name, kind, status, message, values;
        bool camera = false; ///< a 6-DOF mouse that moves the camera
    };
    void setRows(const QList<Row> &rows);
    /// What looks attached (spec, description): choosing one fills the spec field.
    void setAttached(const QList<QPair<QString, QString>> &attached);
    /// The spec of the chosen row, "" when none.
    QString currentSpec() const;
    QTableWidget *table() const { return m_table; }
    QLineEdit *specField() const { return m_spec; }

signals:
    void connectRequested(const QString &spec);
    void disconnectRequested(const QString &spec);
    void targetChosen(const QString &spec, bool camera);
    void clutchChanged(const QString &spec, bool held);
    void captureOpenRequested(const QString &spec);
    void captureFistRequested(const QString &spec);
    void recordToggled(const QString &spec, bool recording);
    /// A 6-DOF mouse's sensitivity (1: 10 cm/s at full deflection), dead zone (raw units), dominant axis.
    void shapingChanged(const QString &spec, double sensitivity, double deadZone, bool dominantAxis);
    void referenceRequested(const QString &spec);
    void saveProfileRequested(const QString &spec);
    void mappingRequested(const QString &spec);
    void calibrationRequested(const QString &spec);

private:
    void updateButtons();

    QTableWidget *m_table;
    QLineEdit *m_spec;
    QPushButton *m_connect, *m_disconnect, *m_open, *m_fist, *m_record, *m_reference, *m_profile, *m_mapping,
        *m_calibrate;
    QComboBox *m_target, *m_attached;
    QCheckBox *m_clutch, *m_dominant;
    QDoubleSpinBox *m_sensitivity, *m_deadZone;
    QLabel *m_hint;
    QList<Row> m_rows;
};

} // namespace gw::widgets
