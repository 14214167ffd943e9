#include "devices/input_device.h"

namespace gw::devices {

const char *kindName(DeviceKind kind)
{
    switch (kind) {
    case DeviceKind::SixDof:
        return "six-dof";
    case DeviceKind::Tracker:
        return "tracker";
    case DeviceKind::Glove:
        break;
    }
    return "glove";
}

bool kindFromName(const std::string &name, DeviceKind &kind)
{
    for (DeviceKind k : { DeviceKind::SixDof, DeviceKind::Tracker, DeviceKind::Glove })
        if (name == kindName(k)) {
            kind = k;
            return true;
        }
    return false;
}

const char *statusName(DeviceStatus status)
{
    switch (status) {
    case DeviceStatus::Closed:
        return "closed";
    case DeviceStatus::Connecting:
        return "connecting";
    case DeviceStatus::Connected:
        return "connected";
    case DeviceStatus::Disconnected:
        return "disconnected";
    case DeviceStatus::Finished:
        break;
    }
    return "finished";
}

InputDevice::InputDevice(std::string spec)
    : m_spec(std::move(spec))
{
}

InputDevice::~InputDevice()
{
    // A driver's destructor must have called close(): by now its members are gone.
}

void InputDevice::open(SampleHandler onSample, StatusHandler onStatus)
{
    close();
    m_onSample = std::move(onSample);
    m_onStatus = std::move(onStatus);
    m_stop = false;
    setStatus(DeviceStatus::Connecting, "connecting");
    m_thread = std::thread([this] { run(); });
}

void InputDevice::close()
{
    if (!m_thread.joinable())
        return;
    m_stop = true;
    m_thread.join();
    setStatus(DeviceStatus::Closed, "closed");
    m_onSample = {};
    m_onStatus = {};
}

std::string InputDevice::message() const
{
    const std::lock_guard lock(m_messageMutex);
    return m_message;
}

void InputDevice::deliver(const DeviceSample &sample)
{
    if (m_onSample)
        m_onSample(sample);
}

double InputDevice::elapsed() const
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - m_connectedAt).count();
}

void InputDevice::setStatus(DeviceStatus status, std::string message)
{
    const bool changed = m_status.exchange(status) != status;
    {
        const std::lock_guard lock(m_messageMutex);
        if (!changed && m_message == message)
            return;
        m_message = message;
    }
    if (m_onStatus)
        m_onStatus(status, message);
}

void InputDevice::run()
{
    bool connected = false;
    while (!m_stop) {
        if (!connected) {
            std::string error;
            if (connect(error)) {
                connected = true;
                m_connectedAt = std::chrono::steady_clock::now();
                setStatus(DeviceStatus::Connected, "connected");
                continue;
            }
            // Not there (yet, or again): say why, and look again after a while.
            setStatus(
                status() == DeviceStatus::Connecting ? DeviceStatus::Connecting : DeviceStatus::Disconnected, error);
            for (auto waited = std::chrono::milliseconds(0); waited < m_retry && !m_stop;
                 waited += std::chrono::milliseconds(10))
                std::this_thread::sleep_for(std::chrono::milliseconds(10));
            continue;
        }
        std::string error;
        const ReadResult r = read(std::chrono::milliseconds(50), error);
        if (r == ReadResult::Lost) {
            disconnect();
            connected = false;
            setStatus(DeviceStatus::Disconnected, "unplugged: " + error);
        } else if (r == ReadResult::Finished) {
            disconnect();
            setStatus(DeviceStatus::Finished, error.empty() ? std::string("finished") : error);
            while (!m_stop)
                std::this_thread::sleep_for(std::chrono::milliseconds(10));
            return;
        }
    }
    if (connected)
        disconnect();
}

} // namespace gw::devices
