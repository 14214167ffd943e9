#pragma once

#include "devices/input_device.h"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace gw::devices {

/// The Essential Reality P5 glove: USB 0d7f:0100, 24-byte input reports (report id 1).
inline constexpr std::uint16_t kP5VendorId = 0x0d7f;
inline constexpr std::uint16_t kP5ProductId = 0x0100;

/// One P5 report decoded (libp5glove's layout, an MSB-first bit stream): five bend sensors (0..63:
/// index, middle, ring, pinky, thumb) at bits 8 + 6i, buttons A, B, C at bits 40..43, and four
/// slots of optical readings, each an LED id (4 bits at 44 + 4i; 8 or more: empty) and three signed
/// 10-bit values at bit 60 + 30i.
struct P5Report {
    std::array<int, 5> fingers{};
    std::uint32_t buttons = 0; ///< bit 0 A, bit 1 B, bit 2 C
    struct Led {
        int id = -1; ///< -1: the slot is empty
        int v1 = 0, v2 = 0, h = 0;
    };
    std::array<Led, 4> leds{};
};
/// nullopt for a report that is not a P5 input report (too short, another report id).
std::optional<P5Report> parseP5Report(const std::uint8_t *data, std::size_t size);
/// The P5 tower's geometry: its two sensor heads `separation` metres apart, tilted `lowerAngle` and
/// `upperAngle` radians (libp5glove's values for its own glove: 7.9 inches, +17 and -10 degrees).
struct P5Tower {
    double separation = 0.20066;
    double lowerAngle = 0.29670597283903605;  ///< 17 degrees
    double upperAngle = -0.17453292519943295; ///< -10 degrees
};
/// Where an LED is, in metres in the tower's frame (x to the side, y up, z away from the tower),
/// triangulated from its readings (each the tangent of its angle from a head's axis, times 512: v1
/// from the lower head, v2 and h from the upper); nullopt for readings whose rays do not meet.
std::optional<Eigen::Vector3d> p5LedPosition(const P5Report::Led &led, const P5Tower &tower = {});
/// A reading past the sensor's range wraps around (+-512 to -+512): unwrapped against the LED's
/// previous reading (libp5glove's correction).
int unwrapP5Reading(int reading, int previous);
/// The glove sample of a report: the five bends, then the glove's position x y z (metres, the
/// tower's frame: the first LED the tower sees, else `lastPosition`) and whether an LED was seen;
/// the buttons as buttons.
DeviceSample p5Sample(const P5Report &report, const Eigen::Vector3d &lastPosition = Eigen::Vector3d::Zero());

/// A 3Dconnexion 6-DOF mouse's HID input reports: report 1 translation (3 x int16 little endian; 6
/// values on newer devices, translation and rotation in one report), report 2 rotation, report 3
/// the buttons' bit mask. The axes come out in spacenavd's convention (x right, y up, z away from
/// the user), as libspnav gives them: the USB axes swapped and inverted as the daemon does.
struct SpaceMouseState {
    std::array<double, 6> axes{};
    std::uint32_t buttons = 0;
};
/// Applies one report to the state; false for a report it does not know.
bool applySpaceMouseReport(const std::uint8_t *data, std::size_t size, SpaceMouseState &state);
/// Whether a USB device is one of 3Dconnexion's 6-DOF mice (not their keyboards or cadmice).
bool isSpaceMouse(std::uint16_t vendorId, std::uint16_t productId);

/// The P5 glove over hidapi (spec "p5").
class P5Glove final : public InputDevice {
public:
    explicit P5Glove(std::string spec = "p5");
    ~P5Glove() override;
    std::string name() const override { return "P5 glove"; }
    DeviceKind kind() const override { return DeviceKind::Glove; }
    std::vector<std::string> channelNames() const override;

protected:
    bool connect(std::string &error) override;
    ReadResult read(std::chrono::milliseconds timeout, std::string &error) override;
    void disconnect() override;

private:
    void *m_device = nullptr; ///< hid_device
    Eigen::Vector3d m_position = Eigen::Vector3d::Zero();
    std::array<std::array<int, 3>, 8> m_previous{}; ///< each LED's last readings, to unwrap
};

/// A 3Dconnexion mouse read directly over hidapi when no spacenavd runs (spec "spacenav-hid").
class SpaceMouseHid final : public InputDevice {
public:
    explicit SpaceMouseHid(std::string spec = "spacenav-hid");
    ~SpaceMouseHid() override;
    std::string name() const override;
    DeviceKind kind() const override { return DeviceKind::SixDof; }
    std::vector<std::string> channelNames() const override { return { "x", "y", "z", "rx", "ry", "rz" }; }

protected:
    bool connect(std::string &error) override;
    ReadResult read(std::chrono::milliseconds timeout, std::string &error) override;
    void disconnect() override;

private:
    void *m_device = nullptr;
    std::string m_product;
    SpaceMouseState m_state;
};

} // namespace gw::devices
