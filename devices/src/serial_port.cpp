#include "devices/serial_port.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

namespace gw::devices {

namespace {

speed_t speed(int baud)
{
    switch (baud) {
    case 9600:
        return B9600;
    case 19200:
        return B19200;
    case 38400:
        return B38400;
    case 57600:
        return B57600;
    case 230400:
        return B230400;
    case 460800:
        return B460800;
    default:
        return B115200;
    }
}

} // namespace

SerialPort::~SerialPort()
{
    close();
}

bool SerialPort::open(const std::string &path, int baud, std::string &error)
{
    close();
    const int fd = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) {
        error = path + ": " + std::strerror(errno);
        return false;
    }
    termios t{};
    if (tcgetattr(fd, &t) != 0) {
        error = path + ": not a serial port (" + std::strerror(errno) + ")";
        ::close(fd);
        return false;
    }
    cfmakeraw(&t);
    t.c_cflag |= CLOCAL | CREAD;
    t.c_cflag &= ~(CSTOPB | PARENB | CRTSCTS);
    cfsetispeed(&t, speed(baud));
    cfsetospeed(&t, speed(baud));
    t.c_cc[VMIN] = 0;
    t.c_cc[VTIME] = 0;
    if (tcsetattr(fd, TCSANOW, &t) != 0) {
        error = path + ": cannot set the serial line (" + std::strerror(errno) + ")";
        ::close(fd);
        return false;
    }
    m_fd = fd;
    m_path = path;
    return true;
}

void SerialPort::close()
{
    if (m_fd >= 0)
        ::close(m_fd);
    m_fd = -1;
}

bool SerialPort::write(std::string_view bytes, std::string &error)
{
    while (!bytes.empty()) {
        const ssize_t n = ::write(m_fd, bytes.data(), bytes.size());
        if (n < 0 && (errno == EAGAIN || errno == EINTR)) {
            pollfd p{ m_fd, POLLOUT, 0 };
            ::poll(&p, 1, 100);
            continue;
        }
        if (n <= 0) {
            error = "write: " + std::string(n < 0 ? std::strerror(errno) : "the port is closed");
            return false;
        }
        bytes.remove_prefix(std::size_t(n));
    }
    return true;
}

SerialPort::Read SerialPort::read(std::string &buffer, std::chrono::milliseconds timeout, std::string &error)
{
    pollfd p{ m_fd, POLLIN, 0 };
    const int ready = ::poll(&p, 1, int(timeout.count()));
    if (ready < 0) {
        if (errno == EINTR)
            return Read::Timeout;
        error = std::string("poll: ") + std::strerror(errno);
        return Read::Lost;
    }
    if (ready == 0)
        return Read::Timeout;
    char chunk[4096];
    const ssize_t n = ::read(m_fd, chunk, sizeof chunk);
    if (n > 0) {
        buffer.append(chunk, std::size_t(n));
        return Read::Data;
    }
    if (n < 0 && (errno == EAGAIN || errno == EINTR))
        return Read::Timeout;
    // A pseudo-terminal whose other end closed reads EIO; a USB serial adapter pulled out, 0 or EIO.
    error = "read: " + std::string(n < 0 ? std::strerror(errno) : "end of file");
    return Read::Lost;
}

} // namespace gw::devices
