#pragma once

#include "devices/serial_device.h"

#include <string>
#include <vector>

namespace gw::devices {

/// The sensor names of a 22-sensor CyberGlove in its stream's order (an 18-sensor glove has no
/// distal joints: the names without "_dij").
std::vector<std::string> cyberGloveSensorNames(int sensors);

/// Takes the complete streamed records off the front of `buffer`: 'S', one byte per sensor (1 to
/// 254), then a terminating 0. Bytes that are not a record are skipped (`skipped` counts them).
std::vector<DeviceSample> takeCyberGloveRecords(std::string &buffer, int sensors, int *skipped = nullptr);

/// A CyberGlove (I, II or III in serial mode) on a serial port (spec "cyberglove:/dev/ttyUSB0"),
/// 115200 baud: asks the sensor count ("?S"), then streams ("S") raw bend values.
class CyberGlove final : public SerialDevice {
public:
    CyberGlove(std::string spec, std::string port, int baud = 115200);
    ~CyberGlove() override;
    std::string name() const override;
    DeviceKind kind() const override { return DeviceKind::Glove; }
    std::vector<std::string> channelNames() const override;

protected:
    bool connect(std::string &error) override;
    std::vector<DeviceSample> takeRecords(std::string &buffer, StreamFaults &faults) override
    {
        return takeCyberGloveRecords(buffer, m_sensors, &faults.skippedBytes);
    }

private:
    std::atomic<int> m_sensors{ 22 };
};

} // namespace gw::devices
