#pragma once

#include "devices/input_device.h"

#include <memory>
#include <string>
#include <vector>

namespace gw::devices {

/// The device a spec names: "spacenav" (spacenavd through libspnav), "spacenav-hid" (a 3Dconnexion
/// mouse over hidapi), "p5" (the P5 glove over hidapi), "polhemus:PORT", "cyberglove:PORT" or
/// "replay:FILE". nullptr with `error` set for a spec it does not know, or a recording that does
/// not load (with its file and line). The device is not opened.
std::unique_ptr<InputDevice> makeDevice(const std::string &spec, std::string &error);

/// A device that looks attached: a spec to connect it by and what it is.
struct AttachedDevice {
    std::string spec;
    std::string description;
};
/// What is attached now: spacenavd's socket, 3Dconnexion mice and P5 gloves on USB (hidapi), serial
/// ports (/dev/ttyUSB*, /dev/ttyACM*, offered as a Polhemus and as a CyberGlove: a serial line does
/// not say what is on it). Empty, without an error, on a machine with none.
std::vector<AttachedDevice> attachedDevices();

/// The specs makeDevice takes, for messages and help.
inline constexpr const char *kDeviceSpecs
    = "spacenav, spacenav-hid, p5, polhemus:/dev/ttyX, cyberglove:/dev/ttyX or replay:FILE";

} // namespace gw::devices
