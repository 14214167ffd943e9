#pragma once

#include "devices/input_device.h"
#include "devices/serial_port.h"

#include <chrono>
#include <functional>
#include <string>
#include <vector>

namespace gw::devices {

/// What a stream sent that was no sample, since the device connected.
struct StreamFaults {
    int skippedBytes = 0;   ///< bytes that were no record (garbage; the stream resynchronised)
    int droppedRecords = 0; ///< records with an error, or whose rest never came (cut off mid-record)
    bool silent = false;    ///< nothing for a second after samples came

    bool operator==(const StreamFaults &) const = default;
};

/// The sentence of a stream's faults: "connected" when there are none, else "connected; skipped 40
/// bytes that were no record, dropped 1 record (cut off or with an error)", or "…; nothing for 1 s".
std::string faultsMessage(const StreamFaults &faults);

/// A device on a serial port that streams records: the port and its buffer, the reading of records
/// as they complete, and a command that stops the stream when it disconnects. What is no record is
/// skipped and said (the status's message): garbage, a record cut off (bytes of an unfinished record
/// and nothing more for a whole read: its rest never comes, and the next record must not complete
/// it), a stream that stops.
class SerialDevice : public InputDevice {
public:
    SerialDevice(std::string spec, std::string port, int baud, std::string stopCommand);

protected:
    /// Takes the complete records off the front of the buffer, counting what it skips and drops.
    virtual std::vector<DeviceSample> takeRecords(std::string &buffer, StreamFaults &faults) = 0;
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
    StreamFaults m_faults, m_said;
    std::chrono::steady_clock::time_point m_lastSample, m_saidAt;
    bool m_sampled = false;
};

} // namespace gw::devices
