#pragma once

#include <chrono>
#include <string>
#include <string_view>

namespace gw::devices {

/// A serial port (or a pseudo-terminal standing in for one) in raw mode: 8 data bits, no parity,
/// one stop bit, no flow control, at a given baud rate.
class SerialPort {
public:
    SerialPort() = default;
    ~SerialPort();
    SerialPort(const SerialPort &) = delete;
    SerialPort &operator=(const SerialPort &) = delete;

    /// Opens `path`; false with `error` naming it ("/dev/ttyUSB0: No such file or directory").
    bool open(const std::string &path, int baud, std::string &error);
    void close();
    bool isOpen() const { return m_fd >= 0; }
    const std::string &path() const { return m_path; }

    /// Writes all of `bytes`; false with `error` set when the port went away.
    bool write(std::string_view bytes, std::string &error);
    enum class Read { Data, Timeout, Lost };
    /// Appends what arrives within `timeout` to `buffer` (at most 4 KiB at a time); Lost with `error`
    /// set when the port hung up (a device unplugged, the pseudo-terminal's other end closed).
    Read read(std::string &buffer, std::chrono::milliseconds timeout, std::string &error);

private:
    int m_fd = -1;
    std::string m_path;
};

} // namespace gw::devices
