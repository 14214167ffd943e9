#include "devices/serial_device.h"

namespace gw::devices {

SerialDevice::SerialDevice(std::string spec, std::string port, int baud, std::string stopCommand)
    : InputDevice(std::move(spec))
    , m_port(std::move(port))
    , m_baud(baud)
    , m_stop(std::move(stopCommand))
{
}

std::string faultsMessage(const StreamFaults &f)
{
    std::string m = "connected";
    auto add = [&](const std::string &part) { m += (m == "connected" ? "; " : ", ") + part; };
    if (f.skippedBytes)
        add("skipped " + std::to_string(f.skippedBytes) + (f.skippedBytes == 1 ? " byte" : " bytes")
            + " that were no record");
    if (f.droppedRecords)
        add("dropped " + std::to_string(f.droppedRecords) + (f.droppedRecords == 1 ? " record" : " records")
            + " (cut off or with an error)");
    if (f.silent)
        add("nothing for 1 s");
    return m;
}

bool SerialDevice::openAndSend(const std::string &commands, std::string &error)
{
    m_buffer.clear();
    m_faults = m_said = {};
    m_sampled = false;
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
    const std::size_t had = m_buffer.size();
    if (m_serial.read(m_buffer, timeout, error) == SerialPort::Read::Lost) {
        error = m_port + ": " + error;
        return ReadResult::Lost;
    }
    const bool arrived = m_buffer.size() > had;
    const std::vector<DeviceSample> samples = takeRecords(m_buffer, m_faults);
    if (!arrived && !m_buffer.empty()) {
        // An unfinished record and nothing more for a whole read (a record takes a few
        // milliseconds at these rates): cut off. Its rest never comes; the next record must not
        // be taken for it.
        m_buffer.clear();
        ++m_faults.droppedRecords;
    }
    const auto now = std::chrono::steady_clock::now();
    for (DeviceSample s : samples) {
        s.time = elapsed();
        deliver(s);
    }
    if (!samples.empty()) {
        m_lastSample = now;
        m_sampled = true;
    }
    m_faults.silent = m_sampled && now - m_lastSample > std::chrono::seconds(1);
    // Said at once when a kind of fault starts or ends, else at most once a second: garbage before
    // every record must not become a message per read for the GUI to show.
    const bool newKind = (m_faults.skippedBytes > 0) != (m_said.skippedBytes > 0)
        || (m_faults.droppedRecords > 0) != (m_said.droppedRecords > 0) || m_faults.silent != m_said.silent;
    if (!(m_faults == m_said) && (newKind || now - m_saidAt >= std::chrono::seconds(1))) {
        m_said = m_faults;
        m_saidAt = now;
        setMessage(faultsMessage(m_faults));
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
