#include "devices/device_factory.h"

#include "devices/cyberglove.h"
#include "devices/hid_devices.h"
#include "devices/polhemus.h"
#include "devices/recording.h"
#include "devices/space_navigator.h"

#include "model/errors.h"

namespace gw::devices {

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
