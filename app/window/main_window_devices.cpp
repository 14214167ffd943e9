// The input devices in the window: the device manager drives the document, the Devices panel
// shows and connects them, a 6-DOF mouse on the camera moves the 3D view.
#include "window/main_window.h"

#include "input/device_manager.h"

#include "scene/scene_view.h"
#include "widgets/device_panel.h"
#include "widgets/viewport.h"

#include <QDockWidget>
#include <QFileDialog>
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
    connect(refresh, &QTimer::timeout, this, [this] {
        if (m_devicePanel->isVisible())
            syncDevicePanel();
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
        rows.push_back(
            { spec, QString::fromStdString(d->device->name()), QString::fromUtf8(devices::kindName(d->device->kind())),
                DeviceManager::statusText(d->status), d->message, values.join("  ") });
    }
    m_devicePanel->setRows(rows);
}

} // namespace gw::app
