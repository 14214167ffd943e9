// The only file that includes <spnav.h>: with X11 support it pulls in Xlib's Status, Bool and None
// macros.
#include "devices/space_navigator.h"

#include <spnav.h> // last: Xlib macros (ButtonPress, None, Status, ...) end here

#include <cerrno>
#include <cstring>

namespace gw::devices {

std::unique_ptr<SpaceNavigator> SpaceNavigator::open(std::string *error)
{
    errno = 0;
    if (spnav_open() == -1) {
        if (error)
            *error = std::string("SpaceNavigator: cannot connect to spacenavd at ") + kSpacenavdSocket
                + " (is the daemon running?)";
        return nullptr;
    }
    std::unique_ptr<SpaceNavigator> device(new SpaceNavigator);
    device->m_open = true;
    return device;
}

SpaceNavigator::~SpaceNavigator()
{
    if (m_open)
        spnav_close();
}

int SpaceNavigator::fileDescriptor() const
{
    return spnav_fd();
}

std::string SpaceNavigator::deviceName() const
{
    char name[256] = {};
    if (spnav_dev_name(name, sizeof name) < 0)
        return {};
    return name;
}

std::optional<SpaceNavigator::Event> SpaceNavigator::poll(bool *disconnected)
{
    if (disconnected)
        *disconnected = false;
    spnav_event e;
    std::memset(&e, 0, sizeof e);
    const int type = spnav_poll_event(&e);
    if (type == 0) {
        if (disconnected)
            *disconnected = spnav_fd() == -1;
        return std::nullopt;
    }
    Event out;
    if (type == SPNAV_EVENT_MOTION) {
        out.kind = Event::Kind::Motion;
        out.motion.translation = { double(e.motion.x), double(e.motion.y), double(e.motion.z) };
        out.motion.rotation = { double(e.motion.rx), double(e.motion.ry), double(e.motion.rz) };
        out.motion.period = e.motion.period / 1000.0; // milliseconds
    } else if (type == SPNAV_EVENT_BUTTON) {
        out.kind = e.button.press ? Event::Kind::ButtonDown : Event::Kind::ButtonUp;
        out.button = e.button.bnum;
    } else {
        return std::nullopt;
    }
    return out;
}

} // namespace gw::devices
