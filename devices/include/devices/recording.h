#pragma once

#include "devices/input_device.h"

#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

namespace gw::devices {

/// A device's stream as a file (`.gwrec`, text): what the device was, then one line per sample with
/// its time, station, buttons and values.
///
///     graspwright-device-recording 1
///     kind glove
///     spec cyberglove:/dev/ttyUSB0
///     name CyberGlove (22 sensors) on /dev/ttyUSB0
///     channels thumb_rotate thumb_mpj ...
///     samples
///     0.000000 1 0 120 131 ...
struct DeviceRecording {
    DeviceKind kind = DeviceKind::SixDof;
    std::string spec, name;
    std::vector<std::string> channels;
    std::vector<DeviceSample> samples; ///< times from 0, not decreasing

    double duration() const { return samples.empty() ? 0.0 : samples.back().time; }
};

/// Reads a recording. Throws model::LoadError naming the file and line of what is wrong.
DeviceRecording loadRecording(const std::filesystem::path &file);
std::string recordingText(const DeviceRecording &recording);
/// Writes it atomically (nothing changes on disk on failure). Throws std::runtime_error.
void saveRecording(const DeviceRecording &recording, const std::filesystem::path &file);

/// Records a device's samples as they arrive (from any thread), its times from the first sample.
class DeviceRecorder {
public:
    DeviceRecorder(const InputDevice &device);
    void add(const DeviceSample &sample);
    /// What has been recorded so far.
    DeviceRecording recording() const;
    std::size_t size() const;

private:
    mutable std::mutex m_mutex;
    DeviceRecording m_recording;
    double m_start = -1.0;
};

/// A recording played back as the device it was (spec "replay:FILE"): the samples at their times
/// from when it connects, then Finished.
class ReplayDevice final : public InputDevice {
public:
    /// Throws model::LoadError for a file that does not load.
    ReplayDevice(std::string spec, const std::filesystem::path &file);
    ~ReplayDevice() override;
    std::string name() const override;
    DeviceKind kind() const override { return m_recording.kind; }
    std::vector<std::string> channelNames() const override { return m_recording.channels; }
    const DeviceRecording &recording() const { return m_recording; }
    /// Plays `speed` times as fast (default 1).
    void setSpeed(double speed) { m_speed = speed > 0 ? speed : 1.0; }

protected:
    bool connect(std::string &error) override;
    ReadResult read(std::chrono::milliseconds timeout, std::string &error) override;
    void disconnect() override { }

private:
    std::filesystem::path m_file;
    DeviceRecording m_recording;
    std::size_t m_next = 0;
    std::atomic<double> m_speed{ 1.0 };
};

} // namespace gw::devices
