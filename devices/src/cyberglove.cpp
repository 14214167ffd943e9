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
    : SerialDevice(std::move(spec), std::move(port), baud, "^c")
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
    if (!openAndSend("^c?S", error)) // stop a stream, ask the sensor count
        return false;
    int sensors = 0;
    if (!awaitReply(
            [&](std::string &b) {
                const std::size_t reply = b.find("?S");
                if (reply == std::string::npos || b.size() < reply + 4 || b[reply + 3] != 0)
                    return false;
                sensors = std::uint8_t(b[reply + 2]);
                b.clear();
                return true;
            },
            "no reply to the sensor-count query within 1 s (is it a CyberGlove at " + std::to_string(m_baud)
                + " baud?)",
            error))
        return false;
    if (sensors != 18 && sensors != 22) {
        error = m_port + ": the glove says it has " + std::to_string(sensors) + " sensors (18 or 22 expected)";
        m_serial.close();
        return false;
    }
    m_sensors = sensors;
    if (!m_serial.write("S", error)) { // stream
        error = m_port + ": " + error;
        m_serial.close();
        return false;
    }
    return true;
}

} // namespace gw::devices
