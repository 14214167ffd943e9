#pragma once

#include <QWizard>

class QLabel;

namespace gw::app {

class DeviceManager;

/// The glove's calibration, step by step: the open hand captured, the fist captured (each from the
/// glove's live values, shown as they come), then kept as the supervisor's profile for this hand.
class GloveCalibrationWizard : public QWizard {
    Q_OBJECT

public:
    GloveCalibrationWizard(DeviceManager *devices, const QString &spec, QWidget *parent = nullptr);
    /// What the last capture or save said ("" before any).
    QString outcome() const { return m_outcome; }
    /// The steps' work, as their buttons do it: false with outcome() saying why.
    bool captureOpen();
    bool captureFist();
    bool saveProfile();

private:
    QWizardPage *capturePage(const QString &title, const QString &text, bool fist);
    void showValues();

    DeviceManager *m_devices;
    QString m_spec;
    QString m_outcome;
    QList<QLabel *> m_values;
};

} // namespace gw::app
