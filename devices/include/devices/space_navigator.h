#pragma once

#include "devices/input_device.h"

#include <array>
#include <string>

namespace gw::devices {

/// A 3Dconnexion SpaceNavigator (or any device spacenavd serves: serial Magellans and Spaceballs,
/// USB SpaceMice) through libspnav's connection to the spacenavd daemon (spec "spacenav"). Samples
/// are x y z rx ry rz in the daemon's convention (x right, y up, z away from the user; about +-350
/// at full deflection) and the buttons held; the daemon sends a sample only when a value changes.
/// libspnav keeps one connection per process: connect at most one of these at a time.
class SpaceNavigator final : public InputDevice {
public:
    explicit SpaceNavigator(std::string spec = "spacenav");
    ~SpaceNavigator() override;
    std::string name() const override;
    DeviceKind kind() const override { return DeviceKind::SixDof; }
    std::vector<std::string> channelNames() const override { return { "x", "y", "z", "rx", "ry", "rz" }; }

    /// Where libspnav looks for the daemon: $SPNAV_SOCKET, else /var/run/spnav.sock.
    static std::string socketPath();

protected:
    bool connect(std::string &error) override;
    ReadResult read(std::chrono::milliseconds timeout, std::string &error) override;
    void disconnect() override;

private:
    bool m_open = false;
    std::string m_device;
    std::array<double, 6> m_axes{};
    std::uint32_t m_buttons = 0;
};

} // namespace gw::devices
