// HID devices over hidapi: the P5 glove (reports as libp5glove documents them) and 3Dconnexion's
// 6-DOF mice (reports as spacenavd's raw-HID reader treats them).
#include "devices/hid_devices.h"

#include "devices/hid_enumeration.h"

#include <hidapi.h>

#include <algorithm>
#include <cmath>

namespace gw::devices {

namespace {

unsigned bits(const std::uint8_t *data, int position, int length)
{
    unsigned v = 0;
    for (int i = 0; i < length; ++i) {
        const int bit = position + i;
        v = (v << 1) | ((data[bit / 8] >> (7 - bit % 8)) & 1u);
    }
    return v;
}

int signedBits(const std::uint8_t *data, int position, int length)
{
    const unsigned v = bits(data, position, length);
    return (v & (1u << (length - 1))) ? int(v) - (1 << length) : int(v);
}

int int16At(const std::uint8_t *d)
{
    return std::int16_t(std::uint16_t(d[0] | (d[1] << 8)));
}

hid_device *openFirst(const std::vector<HidDeviceInfo> &found)
{
    for (const HidDeviceInfo &d : found)
        if (hid_device *h = hid_open_path(d.path.c_str())) {
            hid_set_nonblocking(h, 0);
            return h;
        }
    return nullptr;
}

} // namespace

std::optional<P5Report> parseP5Report(const std::uint8_t *data, std::size_t size)
{
    if (size < 24 || data[0] != 1)
        return std::nullopt;
    P5Report r;
    for (int i = 0; i < 5; ++i)
        r.fingers[std::size_t(i)] = int(bits(data, 8 + 6 * i, 6));
    r.buttons = bits(data, 40, 4);
    for (int i = 0; i < 4; ++i) {
        P5Report::Led &led = r.leds[std::size_t(i)];
        const int id = int(bits(data, 44 + 4 * i, 4));
        if (id & 8)
            continue;
        led.id = id;
        led.v2 = signedBits(data, 60 + 30 * i, 10);
        led.v1 = signedBits(data, 70 + 30 * i, 10);
        led.h = signedBits(data, 80 + 30 * i, 10);
    }
    return r;
}

std::optional<Eigen::Vector3d> p5LedPosition(const P5Report::Led &led, const P5Tower &tower)
{
    if (led.id < 0)
        return std::nullopt;
    const double a1 = std::atan(led.v1 / 512.0) + tower.lowerAngle;
    const double a2 = std::atan(led.v2 / 512.0) + tower.upperAngle;
    const double ah = std::atan(led.h / 512.0);
    const double spread = std::tan(a1) - std::tan(a2);
    if (std::abs(spread) < 1e-9)
        return std::nullopt;
    const double depth = tower.separation / spread; // along the heads' axis
    const double d = tower.separation;
    return Eigen::Vector3d(-std::sin(ah) * depth, std::tan(a1) * depth - d / 2, std::cos(ah) * depth - 2 * d);
}

int unwrapP5Reading(int reading, int previous)
{
    if (reading <= -409 && previous - reading >= 670)
        return reading + 1024;
    if (reading >= 409 && previous - reading <= -670)
        return reading - 1024;
    return reading;
}

DeviceSample p5Sample(const P5Report &report, const Eigen::Vector3d &lastPosition)
{
    DeviceSample s;
    for (int f : report.fingers)
        s.values.push_back(f);
    Eigen::Vector3d position = lastPosition;
    bool seen = false;
    for (const P5Report::Led &led : report.leds) // the tower lists the LEDs it sees best first
        if (const std::optional<Eigen::Vector3d> p = p5LedPosition(led)) {
            position = *p;
            seen = true;
            break;
        }
    s.values.insert(s.values.end(), { position.x(), position.y(), position.z(), seen ? 1.0 : 0.0 });
    s.buttons = report.buttons;
    return s;
}

bool applySpaceMouseReport(const std::uint8_t *data, std::size_t size, SpaceMouseState &state)
{
    // USB axes -> spacenavd's: (x, -z, -y, rx, -rz, -ry)
    auto put = [&](int usb, int value) {
        static constexpr int to[6] = { 0, 2, 1, 3, 5, 4 };
        const int axis = to[usb];
        state.axes[std::size_t(axis)] = (axis == 0 || axis == 3) ? value : -value;
    };
    if (size >= 13 && data[0] == 1) { // translation and rotation in one report
        for (int i = 0; i < 6; ++i)
            put(i, int16At(data + 1 + 2 * i));
        return true;
    }
    if (size >= 7 && (data[0] == 1 || data[0] == 2)) {
        const int first = data[0] == 1 ? 0 : 3;
        for (int i = 0; i < 3; ++i)
            put(first + i, int16At(data + 1 + 2 * i));
        return true;
    }
    if (size >= 2 && data[0] == 3) {
        state.buttons = 0;
        for (std::size_t i = 1; i < std::min<std::size_t>(size, 4); ++i)
            state.buttons |= std::uint32_t(data[i]) << (8 * (i - 1));
        return true;
    }
    return false;
}

bool isSpaceMouse(std::uint16_t vendorId, std::uint16_t productId)
{
    static constexpr std::uint16_t logitech[]
        = { 0xc603, 0xc605, 0xc606, 0xc621, 0xc623, 0xc625, 0xc626, 0xc627, 0xc628, 0xc629, 0xc62b, 0xc640 };
    static constexpr std::uint16_t notMice[] = { 0xc650, 0xc651, 0xc62c, 0xc641, 0xc652 };
    if (vendorId == kLogitechVendorId)
        return std::find(std::begin(logitech), std::end(logitech), productId) != std::end(logitech);
    if (vendorId == k3DconnexionVendorId)
        return std::find(std::begin(notMice), std::end(notMice), productId) == std::end(notMice);
    return false;
}

P5Glove::P5Glove(std::string spec)
    : InputDevice(std::move(spec))
{
}

P5Glove::~P5Glove()
{
    close();
}

std::vector<std::string> P5Glove::channelNames() const
{
    return { "index", "middle", "ring", "pinky", "thumb", "x", "y", "z", "visible" };
}

bool P5Glove::connect(std::string &error)
{
    std::string why;
    const std::vector<HidDeviceInfo> found = enumerateHidDevices(kP5VendorId, kP5ProductId, &why);
    if (found.empty()) {
        error = why.empty() ? "P5 glove: no USB device 0d7f:0100 attached" : "P5 glove: " + why;
        return false;
    }
    m_device = openFirst(found);
    if (!m_device) {
        error = "P5 glove: cannot open " + found.front().path + " (permissions of the hidraw device?)";
        return false;
    }
    return true;
}

InputDevice::ReadResult P5Glove::read(std::chrono::milliseconds timeout, std::string &error)
{
    std::uint8_t report[64];
    const int n = hid_read_timeout(static_cast<hid_device *>(m_device), report, sizeof report, int(timeout.count()));
    if (n < 0) {
        error = "P5 glove: the USB device went away";
        return ReadResult::Lost;
    }
    if (std::optional<P5Report> r = parseP5Report(report, std::size_t(n))) {
        for (P5Report::Led &led : r->leds)
            if (led.id >= 0) {
                std::array<int, 3> &before = m_previous[std::size_t(led.id)];
                led.v1 = before[0] = unwrapP5Reading(led.v1, before[0]);
                led.v2 = before[1] = unwrapP5Reading(led.v2, before[1]);
                led.h = before[2] = unwrapP5Reading(led.h, before[2]);
            }
        DeviceSample s = p5Sample(*r, m_position);
        m_position = { s.values[5], s.values[6], s.values[7] };
        s.time = elapsed();
        deliver(s);
        return ReadResult::Samples;
    }
    return ReadResult::Idle;
}

void P5Glove::disconnect()
{
    if (m_device)
        hid_close(static_cast<hid_device *>(m_device));
    m_device = nullptr;
}

SpaceMouseHid::SpaceMouseHid(std::string spec)
    : InputDevice(std::move(spec))
{
}

SpaceMouseHid::~SpaceMouseHid()
{
    close();
}

std::string SpaceMouseHid::name() const
{
    return m_product.empty() ? std::string("3Dconnexion mouse (HID)") : m_product + " (HID)";
}

bool SpaceMouseHid::connect(std::string &error)
{
    std::string why;
    std::vector<HidDeviceInfo> found = enumerateHidDevices(0, 0, &why);
    std::erase_if(found, [](const HidDeviceInfo &d) { return !isSpaceMouse(d.vendorId, d.productId); });
    if (found.empty()) {
        error = why.empty() ? "SpaceNavigator (HID): no 3Dconnexion 6-DOF mouse attached"
                            : "SpaceNavigator (HID): " + why;
        return false;
    }
    m_device = openFirst(found);
    if (!m_device) {
        error = "SpaceNavigator (HID): cannot open " + found.front().path + " (permissions of the hidraw device?)";
        return false;
    }
    m_product = found.front().product;
    m_state = {};
    return true;
}

InputDevice::ReadResult SpaceMouseHid::read(std::chrono::milliseconds timeout, std::string &error)
{
    std::uint8_t report[64];
    const int n = hid_read_timeout(static_cast<hid_device *>(m_device), report, sizeof report, int(timeout.count()));
    if (n < 0) {
        error = name() + ": the USB device went away";
        return ReadResult::Lost;
    }
    if (n == 0 || !applySpaceMouseReport(report, std::size_t(n), m_state))
        return ReadResult::Idle;
    DeviceSample s;
    s.time = elapsed();
    s.values.assign(m_state.axes.begin(), m_state.axes.end());
    s.buttons = m_state.buttons;
    deliver(s);
    return ReadResult::Samples;
}

void SpaceMouseHid::disconnect()
{
    if (m_device)
        hid_close(static_cast<hid_device *>(m_device));
    m_device = nullptr;
}

} // namespace gw::devices
