// The CyberGlove's serial protocol: "?S" asks the sensor count ('?', 'S', n, 0), "S" streams
// records of 'S', a byte per sensor (1..254) and a terminating 0; "^c" stops the stream.
#include "devices/cyberglove.h"

namespace gw::devices {

std::vector<std::string> cyberGloveSensorNames(int sensors)
{
    std::vector<std::string> all = { "thumb_rotate", "thumb_mpj", "thumb_ij", "thumb_abduct", "index_mpj", "index_pij",
        "index_dij", "middle_mpj", "middle_pij", "middle_dij", "middle_index_abduct", "ring_mpj", "ring_pij",
        "ring_dij", "ring_middle_abduct", "pinky_mpj", "pinky_pij", "pinky_dij", "pinky_ring_abduct", "palm_arch",
        "wrist_pitch", "wrist_yaw" };
    if (sensors == 18)
        std::erase_if(all, [](const std::string &n) { return n.ends_with("_dij"); });
    all.resize(std::size_t(std::max(0, sensors)), "sensor");
    return all;
}

std::vector<DeviceSample> takeCyberGloveRecords(std::string &buffer, int sensors, int *skipped)
{
    std::vector<DeviceSample> out;
    const std::size_t length = std::size_t(sensors) + 2;
    std::size_t at = 0;
    while (buffer.size() - at >= length) {
        if (buffer[at] != 'S' || buffer[at + length - 1] != 0) {
            ++at;
            if (skipped)
                ++*skipped;
            continue;
        }
        DeviceSample s;
        bool ok = true;
        for (int i = 0; i < sensors; ++i) {
            const std::uint8_t v = std::uint8_t(buffer[at + 1 + std::size_t(i)]);
            ok = ok && v != 0;
            s.values.push_back(v);
        }
        if (!ok) { // a 0 inside: not aligned on a record
            ++at;
            if (skipped)
                ++*skipped;
            continue;
        }
        out.push_back(std::move(s));
        at += length;
    }
    buffer.erase(0, at);
    return out;
}

CyberGlove::CyberGlove(std::string spec, std::string port, int baud)
    : InputDevice(std::move(spec))
    , m_port(std::move(port))
    , m_baud(baud)
{
}

CyberGlove::~CyberGlove()
{
    close();
}

std::string CyberGlove::name() const
{
    return "CyberGlove (" + std::to_string(m_sensors.load()) + " sensors) on " + m_port;
}

std::vector<std::string> CyberGlove::channelNames() const
{
    return cyberGloveSensorNames(m_sensors);
}

bool CyberGlove::connect(std::string &error)
{
    if (!m_serial.open(m_port, m_baud, error))
        return false;
    if (!m_serial.write("^c", error) || !m_serial.write("?S", error)) {
        m_serial.close();
        return false;
    }
    m_buffer.clear();
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(1);
    while (std::chrono::steady_clock::now() < deadline) {
        std::string why;
        if (m_serial.read(m_buffer, std::chrono::milliseconds(50), why) == SerialPort::Read::Lost) {
            error = m_port + ": " + why;
            m_serial.close();
            return false;
        }
        const std::size_t reply = m_buffer.find("?S");
        if (reply != std::string::npos && m_buffer.size() >= reply + 4 && m_buffer[reply + 3] == 0) {
            const int n = std::uint8_t(m_buffer[reply + 2]);
            if (n != 18 && n != 22) {
                error = m_port + ": the glove says it has " + std::to_string(n) + " sensors (18 or 22 expected)";
                m_serial.close();
                return false;
            }
            m_sensors = n;
            m_buffer.clear();
            if (!m_serial.write("S", error)) {
                m_serial.close();
                return false;
            }
            return true;
        }
    }
    error = m_port + ": no reply to the sensor-count query within 1 s (is it a CyberGlove at " + std::to_string(m_baud)
        + " baud?)";
    m_serial.close();
    return false;
}

InputDevice::ReadResult CyberGlove::read(std::chrono::milliseconds timeout, std::string &error)
{
    if (m_serial.read(m_buffer, timeout, error) == SerialPort::Read::Lost) {
        error = m_port + ": " + error;
        return ReadResult::Lost;
    }
    const std::vector<DeviceSample> samples = takeCyberGloveRecords(m_buffer, m_sensors);
    for (DeviceSample s : samples) {
        s.time = elapsed();
        deliver(s);
    }
    return samples.empty() ? ReadResult::Idle : ReadResult::Samples;
}

void CyberGlove::disconnect()
{
    if (m_serial.isOpen()) {
        std::string ignored;
        m_serial.write("^c", ignored);
    }
    m_serial.close();
}

} // namespace gw::devices
