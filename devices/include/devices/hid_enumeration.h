#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace gw::devices {

/// A HID device as the operating system lists it.
struct HidDeviceInfo {
    std::string path;
    std::uint16_t vendorId = 0;
    std::uint16_t productId = 0;
    std::string manufacturer;
    std::string product;
    std::string serial;
    int interfaceNumber = -1;
};

/// The HID devices present (through hidapi over hidraw), optionally only those of one vendor and
/// product (0 matches any). Returns an empty list, with `error` set, when HID access fails.
std::vector<HidDeviceInfo> enumerateHidDevices(
    std::uint16_t vendorId = 0, std::uint16_t productId = 0, std::string *error = nullptr);

/// USB vendor ids of the 6-DOF mice Graspwright knows (3Dconnexion, and Logitech's older ones).
inline constexpr std::uint16_t k3DconnexionVendorId = 0x256f;
inline constexpr std::uint16_t kLogitechVendorId = 0x046d;

} // namespace gw::devices
