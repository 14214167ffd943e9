#pragma once

#include "devices/input_device.h"
#include "devices/serial_port.h"

#include <functional>
#include <string>
#include <vector>

namespace gw::devices {

/// A device on a serial port that streams records: the port and its buffer, the reading of records
/// as they complete, and a command that stops the stream when it disconnects.
class SerialDevice : public InputDevice {
public:
    SerialDevice(std::string spec, std::string port, int baud, std::string stopCommand);

protected:
    /// Takes the complete records off the front of the buffer.
    virtual std::vector<DeviceSample> takeRecords(std::string &buffer) = 0;
    /// Opens the port and writes `commands`; false with `error` naming the port.
    bool openAndSend(const std::string &commands, std::string &error);
    /// Reads for up to a second until `answered` finds the reply in the buffer; false (the port
    /// closed) with `error` set to `silence` when nothing answers.
    bool awaitReply(
        const std::function<bool(std::string &buffer)> &answered, const std::string &silence, std::string &error);
    ReadResult read(std::chrono::milliseconds timeout, std::string &error) final;
    void disconnect() final;

    std::string m_port;
    int m_baud;
    SerialPort m_serial;
    std::string m_buffer;

private:
    std::string m_stop;
};

} // namespace gw::devices
