// The Polhemus PATRIOT / LIBERTY serial protocol, binary output (the trackers' manuals; the
// open-source VRPN and ROS drivers read the same records).
#include "devices/polhemus.h"

#include <Eigen/Geometry>

#include <cmath>
#include <cstring>

namespace gw::devices {

namespace {

constexpr std::size_t kHeader = 8;
constexpr std::size_t kPayload = 7 * 4 + 2; // position, quaternion, CR LF

float floatAt(const std::string &b, std::size_t at)
{
    std::uint32_t bits = 0;
    for (int i = 3; i >= 0; --i)
        bits = (bits << 8) | std::uint8_t(b[at + std::size_t(i)]);
    float f;
    std::memcpy(&f, &bits, sizeof f);
    return f;
}

void putFloat(std::string &out, float f)
{
    std::uint32_t bits;
    std::memcpy(&bits, &f, sizeof bits);
    for (int i = 0; i < 4; ++i)
        out += char((bits >> (8 * i)) & 0xff);
}

bool isSignature(const std::string &b, std::size_t at)
{
    return (b[at] == 'L' && b[at + 1] == 'Y') || (b[at] == 'P' && b[at + 1] == 'A');
}

} // namespace

std::vector<DeviceSample> takePolhemusRecords(std::string &buffer, int *skipped, int *dropped)
{
    std::vector<DeviceSample> out;
    std::size_t at = 0;
    while (buffer.size() - at >= kHeader) {
        if (!isSignature(buffer, at)) {
            ++at;
            if (skipped)
                ++*skipped;
            continue;
        }
        const std::size_t size = std::uint8_t(buffer[at + 6]) | (std::size_t(std::uint8_t(buffer[at + 7])) << 8);
        if (size > 1024) { // not a header after all
            ++at;
            if (skipped)
                ++*skipped;
            continue;
        }
        if (buffer.size() - at < kHeader + size)
            break; // the rest of the record is still on its way
        const int station = std::uint8_t(buffer[at + 2]);
        const bool error = buffer[at + 4] != 0 && buffer[at + 4] != ' ';
        if (error || size != kPayload) {
            if (dropped)
                ++*dropped;
            at += kHeader + size;
            continue;
        }
        const std::size_t p = at + kHeader;
        DeviceSample s;
        s.station = station;
        Eigen::Quaterniond q(
            floatAt(buffer, p + 12), floatAt(buffer, p + 16), floatAt(buffer, p + 20), floatAt(buffer, p + 24));
        const Eigen::Vector3d position(floatAt(buffer, p), floatAt(buffer, p + 4), floatAt(buffer, p + 8));
        at += kHeader + size;
        if (!position.allFinite() || !q.coeffs().allFinite() || q.norm() < 1e-6) {
            if (dropped)
                ++*dropped;
            continue;
        }
        q.normalize();
        s.values = { position.x() / 100, position.y() / 100, position.z() / 100, q.w(), q.x(), q.y(), q.z() };
        out.push_back(std::move(s));
    }
    buffer.erase(0, at);
    return out;
}

std::string polhemusRecord(bool liberty, int station, const float position[3], const float quaternion[4])
{
    std::string r = liberty ? "LY" : "PA";
    r += char(station);
    r += 'C'; // the continuous-output command started it
    r += char(0);
    r += char(0);
    r += char(kPayload & 0xff);
    r += char(kPayload >> 8);
    for (int i = 0; i < 3; ++i)
        putFloat(r, position[i]);
    for (int i = 0; i < 4; ++i)
        putFloat(r, quaternion[i]);
    r += "\r\n";
    return r;
}

PolhemusTracker::PolhemusTracker(std::string spec, std::string port, int baud)
    : SerialDevice(std::move(spec), std::move(port), baud, "P") // "P" without a return stops the stream
{
}

PolhemusTracker::~PolhemusTracker()
{
    close();
}

std::string PolhemusTracker::name() const
{
    return "Polhemus " + (m_model.empty() ? std::string("tracker") : m_model) + " on " + m_port;
}

std::vector<std::string> PolhemusTracker::channelNames() const
{
    return { "x", "y", "z", "qw", "qx", "qy", "qz" };
}

bool PolhemusTracker::connect(std::string &error)
{
    // Stop any stream, then binary, centimetres, position and quaternion per station, and continuous
    // output; a tracker answers with records within a frame or two.
    if (!openAndSend("PF1\rU1\rO*,2,7,1\rC\r", error))
        return false;
    return awaitReply(
        [this](std::string &b) {
            for (std::size_t i = 0; i + 1 < b.size(); ++i)
                if (isSignature(b, i)) {
                    m_model = b[i] == 'L' ? "LIBERTY" : "PATRIOT";
                    return true;
                }
            return false;
        },
        "no Polhemus records within 1 s of the continuous-output command (is it a PATRIOT or LIBERTY at "
            + std::to_string(m_baud) + " baud?)",
        error);
}

} // namespace gw::devices
