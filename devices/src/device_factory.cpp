#include "devices/device_factory.h"

#include "devices/cyberglove.h"
#include "devices/hid_devices.h"
#include "devices/polhemus.h"
#include "devices/recording.h"
#include "devices/space_navigator.h"

#include "devices/hid_enumeration.h"

#include "model/core/errors.h"

#include <algorithm>
#include <filesystem>

namespace gw::devices {

std::vector<AttachedDevice> attachedDevices()
{
    std::vector<AttachedDevice> out;
    std::error_code ec;
    if (std::filesystem::exists(SpaceNavigator::socketPath(), ec))
        out.push_back({ "spacenav", "spacenavd at " + SpaceNavigator::socketPath() });
    for (const HidDeviceInfo &d : enumerateHidDevices()) {
        if (isSpaceMouse(d.vendorId, d.productId))
            out.push_back({ "spacenav-hid", d.product.empty() ? "3Dconnexion mouse" : d.product });
        else if (d.vendorId == kP5VendorId && d.productId == kP5ProductId)
            out.push_back({ "p5", "P5 glove" });
    }
    std::vector<std::string> ports;
    for (const auto &e : std::filesystem::directory_iterator("/dev", ec)) {
        const std::string name = e.path().filename().string();
        if (name.starts_with("ttyUSB") || name.starts_with("ttyACM"))
            ports.push_back(e.path().string());
    }
    std::sort(ports.begin(), ports.end());
    for (const std::string &p : ports) {
        out.push_back({ "polhemus:" + p, "a Polhemus tracker on " + p + "?" });
        out.push_back({ "cyberglove:" + p, "a CyberGlove on " + p + "?" });
    }
    // Keep one entry per spec (a mouse with two HID interfaces lists twice).
    std::vector<AttachedDevice> unique;
    for (AttachedDevice &a : out)
        if (std::none_of(unique.begin(), unique.end(), [&](const AttachedDevice &u) { return u.spec == a.spec; }))
            unique.push_back(std::move(a));
    return unique;
}

std::unique_ptr<InputDevice> makeDevice(const std::string &spec, std::string &error)
{
    const std::size_t colon = spec.find(':');
    const std::string head = spec.substr(0, colon), tail = colon == std::string::npos ? "" : spec.substr(colon + 1);
    if (spec == "spacenav")
        return std::make_unique<SpaceNavigator>(spec);
    if (spec == "spacenav-hid")
        return std::make_unique<SpaceMouseHid>(spec);
    if (spec == "p5")
        return std::make_unique<P5Glove>(spec);
    if ((head == "polhemus" || head == "cyberglove" || head == "replay") && tail.empty()) {
        error = "device '" + spec + "' needs " + (head == "replay" ? "a file" : "a serial port") + " after the colon";
        return nullptr;
    }
    if (head == "polhemus")
        return std::make_unique<PolhemusTracker>(spec, tail);
    if (head == "cyberglove")
        return std::make_unique<CyberGlove>(spec, tail);
    if (head == "replay") {
        try {
            return std::make_unique<ReplayDevice>(spec, tail);
        } catch (const model::LoadError &e) {
            error = e.what();
            return nullptr;
        }
    }
    error = "unknown device '" + spec + "' (give " + kDeviceSpecs + ")";
    return nullptr;
}

} // namespace gw::devices
