#pragma once

#include "devices/input_device.h"

#include <memory>
#include <string>

namespace gw::devices {

/// The device a spec names: "spacenav" (spacenavd through libspnav), "spacenav-hid" (a 3Dconnexion
/// mouse over hidapi), "p5" (the P5 glove over hidapi), "polhemus:PORT", "cyberglove:PORT" or
/// "replay:FILE". nullptr with `error` set for a spec it does not know, or a recording that does
/// not load (with its file and line). The device is not opened.
std::unique_ptr<InputDevice> makeDevice(const std::string &spec, std::string &error);

/// The specs makeDevice takes, for messages and help.
inline constexpr const char *kDeviceSpecs
    = "spacenav, spacenav-hid, p5, polhemus:/dev/ttyX, cyberglove:/dev/ttyX or replay:FILE";

} // namespace gw::devices
