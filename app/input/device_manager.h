#pragma once

#include "devices/input_device.h"
#include "devices/mapping.h"

#include <Eigen/Geometry>

#include <QObject>
#include <QString>
#include <QStringList>

#include <chrono>
#include <functional>
#include <memory>
#include <vector>

class QTimer;

namespace gw::devices {
class DeviceRecorder;
}

namespace gw::app {

class Document;

/// The input devices of a session: connects them by spec, moves their samples from each device's
/// reading thread to the GUI thread through a queue, and turns them into the same undo commands
/// as the panels' edits, one undo step per gesture: a 6-DOF push (from leaving rest to rest
/// again), a tracker's clutch press, a glove's burst of motion (a pause of half a second ends it).
/// A 6-DOF mouse moves the wrist (or the camera) at rates; a tracker places the wrist through its
/// clutch; a glove shapes the fingers through its calibration.
class DeviceManager : public QObject {
    Q_OBJECT

private:
    struct Inbox; ///< what a device's thread hands the GUI thread

public:
    enum class Target { Wrist, Camera };

    /// What the session knows of one device.
    struct Device {
        std::unique_ptr<devices::InputDevice> device;
        std::shared_ptr<Inbox> inbox;
        QString spec;
        devices::DeviceStatus status = devices::DeviceStatus::Closed;
        QString message;
        devices::DeviceSample last; ///< the last sample applied
        long samples = 0;           ///< samples received
        Target target = Target::Wrist;
        double sensitivity = 1.0;
        double deadZone = 8.0; ///< raw units of a 6-DOF mouse
        bool dominantAxis = false;
        bool clutch = false; ///< a tracker drives the wrist while its clutch is held
        devices::TrackerClutch tracker;
        devices::GloveCalibration calibration;
        std::shared_ptr<devices::DeviceRecorder> recorder;
        std::vector<double> rates; ///< a 6-DOF mouse's axes, shaped
        int gesture = 0;           ///< the merge key of the gesture under way, 0 between gestures
        /// When the newest sample of the last batch applied to the glove's shape (or a tracker's
        /// wrist) came from the device: a glove's gesture ends at a pause in its stream, however
        /// late the GUI gets to the samples.
        std::chrono::steady_clock::time_point lastArrival;
    };

    explicit DeviceManager(Document *document, QObject *parent = nullptr);
    ~DeviceManager() override;

    /// The rotation from the camera's frame (x right, y up, z toward the viewer) to the world; a
    /// front view (looking along +y, z up) until a view sets it.
    void setCameraFrame(std::function<Eigen::Matrix3d()> frame) { m_cameraFrame = std::move(frame); }
    /// Moves the camera by a translation and a rotation vector in the world (a 6-DOF mouse on the camera).
    void setCameraMover(std::function<void(const Eigen::Vector3d &, const Eigen::Vector3d &)> mover)
    {
        m_cameraMover = std::move(mover);
    }

    /// Connects the device a spec names (devices::makeDevice); false with `error` set for a spec it
    /// does not know, one already connected, or a recording that does not load. A device that is
    /// not there yet is connected all the same: its status says it is looking for it.
    bool connectDevice(const QString &spec, QString *error = nullptr);
    bool disconnectDevice(const QString &spec);
    QStringList specs() const;
    /// A device by spec or by name; null when there is none.
    const Device *device(const QString &specOrName) const;

    bool setTarget(const QString &spec, Target target);
    bool setClutch(const QString &spec, bool held);
    bool setSixDofShaping(const QString &spec, double sensitivity, double deadZone, bool dominantAxis);
    /// A glove's calibration: capture the open hand or the fist from its last sample, or set or load one.
    bool captureOpen(const QString &spec);
    bool captureFist(const QString &spec);
    bool setCalibration(const QString &spec, const devices::GloveCalibration &calibration, QString *error = nullptr);
    /// Where glove profiles are kept: FOLDER/USER/HAND.gwglove, one per hand and per user (by default
    /// the application's configuration folder, "gloves"). A glove that connects, or a hand that is
    /// loaded, takes the profile of its hand and user when there is one for its sensors.
    void setProfileFolder(const QString &folder) { m_profileFolder = folder; }
    QString profileFile(const QString &spec) const;
    /// Writes the glove's calibration as the profile of its hand and the user (atomically).
    bool saveProfile(const QString &spec, QString *error = nullptr);
    /// The tracker's reference calibration: its orientation now is taken to be the camera's, so
    /// moving it right moves the wrist right on the screen.
    bool setReference(const QString &spec);

    /// Records what a device sends from now on, and writes it (atomically) when stopped.
    bool startRecording(const QString &spec, QString *error = nullptr);
    bool stopRecording(const QString &spec, const QString &file, QString *error = nullptr);

    /// Seconds from a sample's arrival on its device's thread to the document (and so the scene)
    /// showing it, for the last samples applied (at most 100,000).
    const std::vector<double> &latencies() const { return m_latencies; }
    /// Samples waiting for the GUI thread.
    std::size_t backlog() const;

    static QString statusText(devices::DeviceStatus status);
    /// The user a glove profile is for ($USER, "default" without one).
    static QString userName();

signals:
    void devicesChanged();
    void statusChanged(const QString &spec, const QString &status, const QString &message);
    void sampleApplied(const QString &spec);

private:
    Device *find(const QString &spec);
    void drain(const QString &spec);
    void applySamples(
        Device &d, const std::vector<std::pair<devices::DeviceSample, std::chrono::steady_clock::time_point>> &samples);
    /// One sample of a batch that came from `arrival` (its oldest) to `newest`.
    void apply(Device &d, const devices::DeviceSample &sample, std::chrono::steady_clock::time_point arrival,
        std::chrono::steady_clock::time_point newest);
    void tick();
    void resetCalibration(Device &d);
    /// A glove's open or fist values from its last sample (`values`: the calibration's open or fist).
    bool capture(const QString &spec, std::vector<double> devices::GloveCalibration::*values);
    QString profileFor(const Device &d) const;
    int newGesture() { return ++m_gestureSerial; }

    Document *m_document;
    std::vector<std::unique_ptr<Device>> m_devices;
    QTimer *m_timer;
    std::chrono::steady_clock::time_point m_lastTick;
    std::function<Eigen::Matrix3d()> m_cameraFrame;
    std::function<void(const Eigen::Vector3d &, const Eigen::Vector3d &)> m_cameraMover;
    std::vector<double> m_latencies;
    QString m_profileFolder;
    int m_gestureSerial = 0x40000000; ///< merge keys apart from the panels' drags
};

} // namespace gw::app
