// The only file that includes <spnav.h>: with X11 support it pulls in Xlib's Status, Bool and None
// macros.
#include "devices/space_navigator.h"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <poll.h>
#include <sys/socket.h>

#include <spnav.h> // last: Xlib macros (ButtonPress, None, Status, ...) end here

namespace gw::devices {

SpaceNavigator::SpaceNavigator(std::string spec)
    : InputDevice(std::move(spec))
{
}

SpaceNavigator::~SpaceNavigator()
{
    close();
}

std::string SpaceNavigator::socketPath()
{
    const char *env = std::getenv("SPNAV_SOCKET");
    return env && *env ? env : "/var/run/spnav.sock";
}

std::string SpaceNavigator::name() const
{
    return m_device.empty() ? std::string("SpaceNavigator (spacenavd)") : m_device + " (spacenavd)";
}

bool SpaceNavigator::connect(std::string &error)
{
    if (spnav_open() == -1) {
        error = "SpaceNavigator: cannot connect to spacenavd at " + socketPath() + " (is the daemon running?)";
        return false;
    }
    m_open = true;
    char name[256] = {};
    if (spnav_dev_name(name, sizeof name) > 0)
        m_device = name;
    m_axes = {};
    m_buttons = 0;
    return true;
}

InputDevice::ReadResult SpaceNavigator::read(std::chrono::milliseconds timeout, std::string &error)
{
    const int fd = spnav_fd();
    pollfd p{ fd, POLLIN, 0 };
    if (fd < 0 || ::poll(&p, 1, int(timeout.count())) < 0) {
        error = "spacenavd: the connection is gone";
        return ReadResult::Lost;
    }
    if (!(p.revents & (POLLIN | POLLHUP | POLLERR)))
        return ReadResult::Idle;
    char peek;
    if (p.revents & (POLLHUP | POLLERR) || ::recv(fd, &peek, 1, MSG_PEEK | MSG_DONTWAIT) == 0) {
        error = "spacenavd closed the connection (the daemon stopped)";
        return ReadResult::Lost;
    }
    bool any = false;
    spnav_event e;
    std::memset(&e, 0, sizeof e);
    while (int type = spnav_poll_event(&e)) {
        if (type == SPNAV_EVENT_MOTION) {
            m_axes = { double(e.motion.x), double(e.motion.y), double(e.motion.z), double(e.motion.rx),
                double(e.motion.ry), double(e.motion.rz) };
        } else if (type == SPNAV_EVENT_BUTTON) {
            if (e.button.bnum < 0 || e.button.bnum >= 32)
                continue;
            const std::uint32_t bit = 1u << e.button.bnum;
            m_buttons = e.button.press ? (m_buttons | bit) : (m_buttons & ~bit);
        } else {
            continue;
        }
        DeviceSample s;
        s.time = elapsed();
        s.values.assign(m_axes.begin(), m_axes.end());
        s.buttons = m_buttons;
        deliver(s);
        any = true;
        std::memset(&e, 0, sizeof e);
    }
    return any ? ReadResult::Samples : ReadResult::Idle;
}

void SpaceNavigator::disconnect()
{
    if (m_open)
        spnav_close();
    m_open = false;
}

} // namespace gw::devices
