#pragma once

#include "devices/serial_device.h"

#include <string>
#include <vector>

namespace gw::devices {

/// Takes the complete binary records off the front of `buffer` (a Polhemus LIBERTY "LY" or
/// PATRIOT "PA" header: signature, station, command, error, reserved, payload size little endian;
/// then the output list this driver asks for, "O*,2,7,1": position x y z in centimetres and the
/// orientation quaternion w x y z, float32 little endian, then CR LF). Bytes that are not a record
/// are skipped (the stream resynchronises on the next header); `skipped` counts them. Samples give
/// the position in metres and the normalised quaternion; a record with its error byte set, or a
/// payload that is not the list asked for, is dropped and counted in `dropped`.
std::vector<DeviceSample> takePolhemusRecords(std::string &buffer, int *skipped = nullptr, int *dropped = nullptr);

/// One record as a PATRIOT or LIBERTY sends it (for emulators and tests): position in centimetres.
std::string polhemusRecord(bool liberty, int station, const float position[3], const float quaternion[4]);

/// A Polhemus PATRIOT or LIBERTY on a serial port (spec "polhemus:/dev/ttyS0"): binary output in
/// centimetres with position and quaternion per station, continuous mode; up to 240 Hz per station.
class PolhemusTracker final : public SerialDevice {
public:
    /// `port`: the serial device; 115200 baud, 8N1.
    PolhemusTracker(std::string spec, std::string port, int baud = 115200);
    ~PolhemusTracker() override;
    std::string name() const override;
    DeviceKind kind() const override { return DeviceKind::Tracker; }
    std::vector<std::string> channelNames() const override;

protected:
    bool connect(std::string &error) override;
    std::vector<DeviceSample> takeRecords(std::string &buffer, StreamFaults &faults) override
    {
        return takePolhemusRecords(buffer, &faults.skippedBytes, &faults.droppedRecords);
    }

private:
    std::string m_model; ///< "LIBERTY" or "PATRIOT", from its first record
};

} // namespace gw::devices
