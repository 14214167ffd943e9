// The input devices in the window: the device manager drives the document, the Devices panel
// shows and connects them, a 6-DOF mouse on the camera moves the 3D view.
#include "window/main_window.h"

#include "input/device_manager.h"
#include "input/glove_calibration_wizard.h"
#include "input/glove_mapping_dialog.h"

#include "devices/device_factory.h"
#include "scene/scene_view.h"
#include "widgets/panels/device_panel.h"
#include "widgets/viewport/viewport.h"

#include <QAction>
#include <QDockWidget>
#include <QFileDialog>
#include <QMenu>
#include <QMenuBar>
#include <QStatusBar>
#include <QTimer>

namespace gw::app {

void MainWindow::createDevices()
{
    m_devices = new DeviceManager(m_document, this);
    m_devices->setCameraFrame([this] {
        Eigen::Vector3d eye, centre, up;
        m_viewport->view().cameraLookAt(eye, centre, up);
        const Eigen::Vector3d z = (eye - centre).normalized(), x = up.cross(z).normalized(), y = z.cross(x);
        Eigen::Matrix3d frame;
        frame << x, y, z;
        return frame;
    });
    m_devices->setCameraMover([this](const Eigen::Vector3d &move, const Eigen::Vector3d &turn) {
        scene::SceneView &view = m_viewport->view();
        Eigen::Vector3d eye, centre, up;
        view.cameraLookAt(eye, centre, up);
        // Pushing the cap moves the camera through the scene; twisting it turns the view about its centre.
        const double angle = turn.norm();
        const Eigen::Matrix3d r
            = angle > 0 ? Eigen::AngleAxisd(-angle, turn / angle).toRotationMatrix() : Eigen::Matrix3d::Identity();
        const double distance = (eye - centre).norm();
        eye = centre + r * (eye - centre) + move * distance;
        centre += move * distance;
        view.lookAt(eye, centre, r * up);
        m_viewport->redraw();
    });

    m_devicePanel = new widgets::DevicePanel;
    auto *dock = new QDockWidget(tr("Devices"), this);
    dock->setObjectName("DeviceDock");
    dock->setWidget(m_devicePanel);
    addDockWidget(Qt::LeftDockWidgetArea, dock);
    dock->hide(); // View > Devices shows it; connecting a device does too

    connect(m_devices, &DeviceManager::devicesChanged, this, [this, dock] {
        syncDevicePanel();
        if (!m_devices->specs().isEmpty())
            dock->show();
    });
    connect(m_devices, &DeviceManager::statusChanged, this,
        [this](const QString &spec, const QString &status, const QString &message) {
            syncDevicePanel();
            const DeviceManager::Device *d = m_devices->device(spec);
            const QString name = d ? QString::fromStdString(d->device->name()) : spec;
            statusBar()->showMessage(tr("%1: %2").arg(name, status == "connected" ? status : message), 10000);
        });
    // Live values, at most ten times a second.
    auto *refresh = new QTimer(this);
    refresh->setInterval(100);
    int ticks = 0;
    connect(refresh, &QTimer::timeout, this, [this, ticks]() mutable {
        if (!m_devicePanel->isVisible())
            return;
        syncDevicePanel();
        if (ticks++ % 20 == 0) { // what is attached, every two seconds
            QList<QPair<QString, QString>> attached;
            for (const devices::AttachedDevice &a : devices::attachedDevices())
                attached.push_back({ QString::fromStdString(a.spec), QString::fromStdString(a.description) });
            m_devicePanel->setAttached(attached);
        }
    });
    refresh->start();

    const auto report = [this](bool ok, const QString &what) {
        if (!ok)
            statusBar()->showMessage(what, 10000);
    };
    connect(m_devicePanel, &widgets::DevicePanel::connectRequested, this, [this](const QString &spec) {
        QString error;
        if (!m_devices->connectDevice(spec, &error))
            reportError(tr("Cannot connect %1").arg(spec), error);
    });
    connect(m_devicePanel, &widgets::DevicePanel::disconnectRequested, m_devices, &DeviceManager::disconnectDevice);
    connect(m_devicePanel, &widgets::DevicePanel::targetChosen, this, [this](const QString &spec, bool camera) {
        m_devices->setTarget(spec, camera ? DeviceManager::Target::Camera : DeviceManager::Target::Wrist);
    });
    connect(m_devicePanel, &widgets::DevicePanel::clutchChanged, m_devices, &DeviceManager::setClutch);
    connect(m_devicePanel, &widgets::DevicePanel::captureOpenRequested, this, [this, report](const QString &spec) {
        report(m_devices->captureOpen(spec), tr("%1 has sent no sample to capture yet").arg(spec));
    });
    connect(m_devicePanel, &widgets::DevicePanel::captureFistRequested, this, [this, report](const QString &spec) {
        report(m_devices->captureFist(spec), tr("%1 has sent no sample to capture yet").arg(spec));
    });
    connect(m_devicePanel, &widgets::DevicePanel::shapingChanged, m_devices, &DeviceManager::setSixDofShaping);
    connect(m_devicePanel, &widgets::DevicePanel::referenceRequested, this, [this, report](const QString &spec) {
        report(m_devices->setReference(spec), tr("%1 has sent no pose to take as the reference yet").arg(spec));
    });
    connect(m_devicePanel, &widgets::DevicePanel::saveProfileRequested, this, [this](const QString &spec) {
        QString error;
        if (!m_devices->saveProfile(spec, &error))
            reportError(tr("Cannot save the glove profile"), error);
        else
            statusBar()->showMessage(tr("Saved the glove profile %1").arg(m_devices->profileFile(spec)), 10000);
    });
    connect(m_devicePanel, &widgets::DevicePanel::mappingRequested, this, [this](const QString &spec) {
        const DeviceManager::Device *d = m_devices->device(spec);
        if (!d || d->calibration.sensors.empty())
            return;
        GloveMappingDialog dialog(d->calibration, this);
        devices::GloveCalibration edited;
        QString error;
        if (dialog.exec() == QDialog::Accepted && dialog.calibration(edited, &error)
            && !m_devices->setCalibration(spec, edited, &error))
            reportError(tr("Cannot use the mapping"), error);
    });
    connect(m_devicePanel, &widgets::DevicePanel::calibrationRequested, this, [this](const QString &spec) {
        auto *wizard = new GloveCalibrationWizard(m_devices, spec, this);
        wizard->setAttribute(Qt::WA_DeleteOnClose);
        wizard->show();
    });
    // The tracker's clutch from the keyboard: held while checked.
    auto *clutch = new QAction(tr("Hold Tracker &Clutch"), this);
    clutch->setObjectName("actionTrackerClutch");
    clutch->setCheckable(true);
    clutch->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_K));
    connect(clutch, &QAction::toggled, this, [this](bool held) {
        for (const QString &spec : m_devices->specs())
            m_devices->setClutch(spec, held);
    });
    if (QMenu *view = menuBar()->findChild<QMenu *>("ViewMenu"))
        view->addAction(clutch);
    addAction(clutch);
    connect(m_devicePanel, &widgets::DevicePanel::recordToggled, this, [this](const QString &spec, bool on) {
        QString error;
        if (on) {
            if (!m_devices->startRecording(spec, &error))
                reportError(tr("Cannot record %1").arg(spec), error);
            return;
        }
        const QString file = m_interactive
            ? QFileDialog::getSaveFileName(this, tr("Save Recording"), {}, tr("Device recordings (*.gwrec)"))
            : QString();
        if (!file.isEmpty() && !m_devices->stopRecording(spec, file, &error))
            reportError(tr("Cannot save the recording"), error);
    });
}

void MainWindow::syncDevicePanel()
{
    QList<widgets::DevicePanel::Row> rows;
    for (const QString &spec : m_devices->specs()) {
        const DeviceManager::Device *d = m_devices->device(spec);
        QStringList values;
        const std::vector<std::string> names = d->device->channelNames();
        for (std::size_t i = 0; i < d->last.values.size() && i < 8; ++i)
            values << QString("%1 %2")
                          .arg(i < names.size() ? QString::fromStdString(names[i]) : QString::number(i))
                          .arg(d->last.values[i], 0, 'g', 4);
        if (d->last.buttons)
            values << tr("buttons %1").arg(d->last.buttons, 0, 2);
        rows.push_back({ spec, QString::fromStdString(d->device->name()),
            QString::fromUtf8(devices::kindName(d->device->kind())), DeviceManager::statusText(d->status), d->message,
            values.join("  "), d->target == DeviceManager::Target::Camera });
    }
    m_devicePanel->setRows(rows);
}

} // namespace gw::app
