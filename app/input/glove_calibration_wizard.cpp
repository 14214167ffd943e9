#include "input/glove_calibration_wizard.h"

#include "input/device_manager.h"

#include <QLabel>
#include <QPushButton>
#include <QTimer>
#include <QVBoxLayout>

namespace gw::app {

GloveCalibrationWizard::GloveCalibrationWizard(DeviceManager *devices, const QString &spec, QWidget *parent)
    : QWizard(parent)
    , m_devices(devices)
    , m_spec(spec)
{
    setWindowTitle(tr("Calibrate the Glove"));
    setObjectName("GloveCalibrationWizard");
    addPage(capturePage(tr("The open hand"),
        tr("Put on the glove, open your hand flat with the fingers together, and press Capture."), false));
    addPage(capturePage(
        tr("The fist"), tr("Close your hand into a fist, thumb over the fingers, and press Capture."), true));
    auto *last = new QWizardPage;
    last->setTitle(tr("Your profile"));
    auto *layout = new QVBoxLayout(last);
    auto *text = new QLabel(tr("Keep this calibration as your profile for this hand: the glove takes it whenever "
                               "it connects to this hand again."),
        last);
    text->setWordWrap(true);
    auto *save = new QPushButton(tr("Save Profile"), last);
    save->setObjectName("GloveWizardSave");
    auto *result = new QLabel(last);
    layout->addWidget(text);
    layout->addWidget(save);
    layout->addWidget(result);
    connect(save, &QPushButton::clicked, this, [this, result] {
        saveProfile();
        result->setText(m_outcome);
    });
    addPage(last);
    auto *timer = new QTimer(this);
    connect(timer, &QTimer::timeout, this, &GloveCalibrationWizard::showValues);
    timer->start(100);
}

QWizardPage *GloveCalibrationWizard::capturePage(const QString &title, const QString &text, bool fist)
{
    auto *page = new QWizardPage;
    page->setTitle(title);
    auto *layout = new QVBoxLayout(page);
    auto *help = new QLabel(text, page);
    help->setWordWrap(true);
    auto *values = new QLabel(page);
    values->setWordWrap(true);
    m_values << values;
    auto *capture = new QPushButton(tr("Capture"), page);
    capture->setObjectName(fist ? "GloveWizardFist" : "GloveWizardOpen");
    auto *result = new QLabel(page);
    layout->addWidget(help);
    layout->addWidget(values, 1);
    layout->addWidget(capture);
    layout->addWidget(result);
    connect(capture, &QPushButton::clicked, this, [this, fist, result] {
        fist ? captureFist() : captureOpen();
        result->setText(m_outcome);
    });
    return page;
}

void GloveCalibrationWizard::showValues()
{
    const DeviceManager::Device *d = m_devices->device(m_spec);
    QStringList v;
    if (d)
        for (std::size_t i = 0; i < d->last.values.size(); ++i)
            v << QString("%1 %2")
                     .arg(i < d->calibration.sensors.size() ? QString::fromStdString(d->calibration.sensors[i])
                                                            : QString::number(i))
                     .arg(d->last.values[i]);
    const QString text
        = d ? tr("Live: %1").arg(v.isEmpty() ? tr("no sample yet") : v.join(", ")) : tr("The glove is not connected.");
    for (QLabel *l : m_values)
        l->setText(text);
}

bool GloveCalibrationWizard::captureOpen()
{
    const bool ok = m_devices->captureOpen(m_spec);
    m_outcome = ok ? tr("Captured the open hand.") : tr("The glove has sent no sample yet.");
    return ok;
}

bool GloveCalibrationWizard::captureFist()
{
    const bool ok = m_devices->captureFist(m_spec);
    m_outcome = ok ? tr("Captured the fist.") : tr("The glove has sent no sample yet.");
    return ok;
}

bool GloveCalibrationWizard::saveProfile()
{
    QString error;
    const bool ok = m_devices->saveProfile(m_spec, &error);
    m_outcome = ok ? tr("Saved as %1").arg(m_devices->profileFile(m_spec)) : error;
    return ok;
}

} // namespace gw::app
