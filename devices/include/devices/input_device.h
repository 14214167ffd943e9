#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace gw::devices {

/// What a device measures, and so what it can drive: a 6-DOF mouse moves the wrist or the camera
/// by rates, a tracker places the wrist through a clutch, a glove shapes the fingers.
enum class DeviceKind { SixDof, Tracker, Glove };

/// "six-dof", "tracker" or "glove" (recordings and scripts use these).
const char *kindName(DeviceKind kind);
/// The kind of that name; false when there is none.
bool kindFromName(const std::string &name, DeviceKind &kind);

/// One reading: `values` in the device's channels (channelNames()), `buttons` a bit per button held.
///   six-dof: x y z rx ry rz, raw device units (about +-350 at full deflection);
///   tracker: x y z in metres, then the orientation as a quaternion w x y z, in the tracker's frame;
///   glove:   one raw value per sensor.
struct DeviceSample {
    double time = 0.0; ///< seconds since the device connected (a replay: since the recording began)
    std::vector<double> values;
    std::uint32_t buttons = 0;
    int station = 1; ///< a tracker's station (receiver), from 1

    bool operator==(const DeviceSample &) const = default;
};

enum class DeviceStatus {
    Closed,       ///< not opened, or closed
    Connecting,   ///< opened, looking for the device
    Connected,    ///< samples arrive
    Disconnected, ///< it went away (unplugged, the daemon stopped, a pseudo-terminal closed); retrying
    Finished,     ///< a replay reached the end of its recording
};
const char *statusName(DeviceStatus status);

/// An input device: open() starts a reading thread that connects, reads samples and hands each to
/// the sample handler (on that thread), and when the device goes away reports Disconnected and
/// keeps trying to connect again until close(). Status changes go to the status handler, with a
/// sentence naming the device. Drivers implement connect(), read() and disconnect().
class InputDevice {
public:
    using SampleHandler = std::function<void(const DeviceSample &)>;
    using StatusHandler = std::function<void(DeviceStatus, const std::string &message)>;

    explicit InputDevice(std::string spec);
    virtual ~InputDevice();
    InputDevice(const InputDevice &) = delete;
    InputDevice &operator=(const InputDevice &) = delete;

    /// The spec it was made from ("polhemus:/dev/ttyS0", "spacenav", "replay:glove.gwrec").
    const std::string &spec() const { return m_spec; }
    /// For people: "Polhemus LIBERTY on /dev/ttyS0".
    virtual std::string name() const = 0;
    virtual DeviceKind kind() const = 0;
    /// The names of the sample's values, in order.
    virtual std::vector<std::string> channelNames() const = 0;

    /// Starts the reading thread (the first connect happens on it). Handlers run on that thread.
    void open(SampleHandler onSample, StatusHandler onStatus);
    /// Stops the thread and closes the device; no handler runs after it returns.
    void close();
    DeviceStatus status() const { return m_status.load(); }
    /// The last status sentence ("connected", "unplugged: read: Input/output error", ...).
    std::string message() const;
    /// How long to wait before trying to connect again after a failure (default 0.25 s).
    void setRetryInterval(std::chrono::milliseconds interval) { m_retry = interval; }

protected:
    enum class ReadResult { Samples, Idle, Lost, Finished };
    /// Opens the transport and starts the stream; false with `error` set when the device is not there.
    virtual bool connect(std::string &error) = 0;
    /// Waits at most `timeout` for data and hands every complete sample to deliver(); Lost with `error`
    /// set when the device went away.
    virtual ReadResult read(std::chrono::milliseconds timeout, std::string &error) = 0;
    virtual void disconnect() = 0;
    /// Hands a sample to the handler (the reading thread only).
    void deliver(const DeviceSample &sample);
    /// Seconds since connect() last succeeded.
    double elapsed() const;
    /// Says something of the device without changing its status (a stream's faults, its silence).
    void setMessage(std::string message) { setStatus(status(), std::move(message)); }

private:
    void run();
    void setStatus(DeviceStatus status, std::string message);

    std::string m_spec;
    SampleHandler m_onSample;
    StatusHandler m_onStatus;
    std::atomic<DeviceStatus> m_status{ DeviceStatus::Closed };
    mutable std::mutex m_messageMutex;
    std::string m_message;
    std::atomic<bool> m_stop{ false };
    std::thread m_thread;
    std::chrono::milliseconds m_retry{ 250 };
    std::chrono::steady_clock::time_point m_connectedAt;
};

} // namespace gw::devices
