#pragma once

#include "devices/six_dof.h"

#include <memory>
#include <optional>
#include <string>

namespace gw::devices {

/// A 3Dconnexion SpaceNavigator (or any device spacenavd serves) through libspnav's connection to
/// the spacenavd daemon. libspnav keeps one connection per process: open at most one at a time.
class SpaceNavigator {
public:
    /// Connects to spacenavd; nullptr with `error` naming the daemon's socket when it is not
    /// running.
    static std::unique_ptr<SpaceNavigator> open(std::string *error = nullptr);
    ~SpaceNavigator();

    /// The daemon connection's file descriptor, to wait on (a QSocketNotifier, say).
    int fileDescriptor() const;
    /// The device's name as spacenavd reports it, "" when it has none.
    std::string deviceName() const;

    struct Event {
        enum class Kind { Motion, ButtonDown, ButtonUp } kind = Kind::Motion;
        SixDofSample motion; ///< raw units, period in seconds
        int button = -1;
    };
    /// The next pending event without blocking; nullopt when there is none. Sets `disconnected`
    /// when the daemon went away (the device or daemon was unplugged or stopped).
    std::optional<Event> poll(bool *disconnected = nullptr);

private:
    SpaceNavigator() = default;
    bool m_open = false;
};

/// Where libspnav looks for the daemon.
inline constexpr const char *kSpacenavdSocket = "/var/run/spnav.sock";

} // namespace gw::devices
