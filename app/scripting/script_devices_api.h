#pragma once

#include <QJSValue>
#include <QObject>

class QJSEngine;

namespace gw::app {

class DeviceManager;

/// The `devices` global: the session's input devices, as the Devices panel has them.
class DevicesApi : public QObject {
    Q_OBJECT

public:
    DevicesApi(DeviceManager *devices, QJSEngine *engine, QObject *parent = nullptr);

    /// [{spec, name, kind, status, message}] of the devices connected.
    Q_INVOKABLE QJSValue list();
    /// [{spec, description}] of what looks attached: spacenavd, USB mice and gloves, serial ports.
    Q_INVOKABLE QJSValue attached();
    /// Connects a device by spec ("spacenav", "polhemus:/dev/ttyUSB0", "replay:FILE", ...); throws an
    /// Error "devices.connect: sentence" for a spec it does not know or a recording that does not load.
    Q_INVOKABLE void connect(const QString &spec);
    Q_INVOKABLE void disconnect(const QString &spec);
    /// {spec, name, kind, status, message, samples, values, buttons}; throws for a device not connected.
    Q_INVOKABLE QJSValue status(const QString &spec);
    /// A tracker's clutch held (it drives the wrist) or released.
    Q_INVOKABLE void setClutch(const QString &spec, bool held);
    /// What a 6-DOF mouse drives: "wrist" or "camera".
    Q_INVOKABLE void setTarget(const QString &spec, const QString &target);
    /// A 6-DOF mouse's sensitivity (1 = 10 cm/s at full deflection), dead zone (raw units) and dominant-axis mode.
    Q_INVOKABLE void setShaping(const QString &spec, double sensitivity, double deadZone, bool dominantAxis);
    /// A glove's calibration from its last sample: the open hand, the fist.
    Q_INVOKABLE void captureOpen(const QString &spec);
    Q_INVOKABLE void captureFist(const QString &spec);
    /// Records what the device sends from now on; stopRecording writes it to `file` (atomically).
    Q_INVOKABLE void record(const QString &spec);
    Q_INVOKABLE void stopRecording(const QString &spec, const QString &file);
    /// {median, max, count} of the seconds from a sample's arrival to the scene showing it.
    Q_INVOKABLE QJSValue latency();

private:
    void fail(const QString &function, const QString &why);

    DeviceManager *m_devices;
    QJSEngine *m_engine;
};

} // namespace gw::app
