#include "devices/serial_device.h"

namespace gw::devices {

SerialDevice::SerialDevice(std::string spec, std::string port, int baud, std::string stopCommand)
    : InputDevice(std::move(spec))
    , m_port(std::move(port))
    , m_baud(baud)
    , m_stop(std::move(stopCommand))
{
}

bool SerialDevice::openAndSend(const std::string &commands, std::string &error)
{
    m_buffer.clear();
    if (!m_serial.open(m_port, m_baud, error))
        return false;
    if (!m_serial.write(commands, error)) {
        error = m_port + ": " + error;
        m_serial.close();
        return false;
    }
    return true;
}

bool SerialDevice::awaitReply(
    const std::function<bool(std::string &buffer)> &answered, const std::string &silence, std::string &error)
{
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(1);
    while (std::chrono::steady_clock::now() < deadline) {
        std::string why;
        if (m_serial.read(m_buffer, std::chrono::milliseconds(50), why) == SerialPort::Read::Lost) {
            error = m_port + ": " + why;
            m_serial.close();
            return false;
        }
        if (answered(m_buffer))
            return true;
    }
    error = m_port + ": " + silence;
    m_serial.close();
    return false;
}

InputDevice::ReadResult SerialDevice::read(std::chrono::milliseconds timeout, std::string &error)
{
    if (m_serial.read(m_buffer, timeout, error) == SerialPort::Read::Lost) {
        error = m_port + ": " + error;
        return ReadResult::Lost;
    }
    const std::vector<DeviceSample> samples = takeRecords(m_buffer);
    for (DeviceSample s : samples) {
        s.time = elapsed();
        deliver(s);
    }
    return samples.empty() ? ReadResult::Idle : ReadResult::Samples;
}

void SerialDevice::disconnect()
{
    if (m_serial.isOpen()) {
        std::string ignored;
        m_serial.write(m_stop, ignored);
    }
    m_serial.close();
}

} // namespace gw::devices
