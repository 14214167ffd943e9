#include "devices/recording.h"

#include "model/core/atomic_file.h"
#include "model/core/errors.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace gw::devices {

namespace {

constexpr const char *kMagic = "graspwright-device-recording 1";

} // namespace

DeviceRecording loadRecording(const std::filesystem::path &file)
{
    std::ifstream in(file);
    const std::string where = file.string();
    if (!in)
        throw model::LoadError(where, 0, 0, "cannot open the recording");
    DeviceRecording r;
    std::string line;
    int number = 0;
    auto fail = [&](const std::string &sentence) { throw model::LoadError(where, number, 1, sentence); };
    if (!std::getline(in, line) || (++number, line != kMagic))
        fail("not a device recording (its first line must be \"" + std::string(kMagic) + "\")");
    bool kind = false, samples = false;
    while (std::getline(in, line)) {
        ++number;
        if (line.empty() || line[0] == '#')
            continue;
        if (!samples) {
            const std::size_t space = line.find(' ');
            const std::string key = line.substr(0, space),
                              value = space == std::string::npos ? "" : line.substr(space + 1);
            if (key == "kind") {
                if (!kindFromName(value, r.kind))
                    fail("unknown device kind '" + value + "' (six-dof, tracker or glove)");
                kind = true;
            } else if (key == "spec") {
                r.spec = value;
            } else if (key == "name") {
                r.name = value;
            } else if (key == "channels") {
                std::istringstream names(value);
                for (std::string n; names >> n;)
                    r.channels.push_back(n);
            } else if (key == "samples") {
                if (!kind)
                    fail("the recording names no device kind before its samples");
                if (r.channels.empty())
                    fail("the recording names no channels before its samples");
                samples = true;
            } else {
                fail("unknown line '" + key + "' (kind, spec, name, channels, samples)");
            }
            continue;
        }
        std::istringstream fields(line);
        DeviceSample s;
        unsigned long buttons = 0;
        if (!(fields >> s.time >> s.station >> buttons))
            fail("a sample is: time station buttons values...");
        s.buttons = std::uint32_t(buttons);
        for (double v; fields >> v;)
            s.values.push_back(v);
        if (!fields.eof())
            fail("a sample's values must be numbers");
        if (s.values.size() != r.channels.size())
            fail("a sample has " + std::to_string(s.values.size()) + " values, the recording "
                + std::to_string(r.channels.size()) + " channels");
        bool finite = std::isfinite(s.time);
        for (double v : s.values)
            finite = finite && std::isfinite(v);
        if (!finite)
            fail("a sample's time and values must be finite numbers");
        if (!r.samples.empty() && s.time < r.samples.back().time)
            fail("the samples' times must not decrease");
        r.samples.push_back(std::move(s));
    }
    if (!samples)
        fail("the recording has no \"samples\" line");
    return r;
}

std::string recordingText(const DeviceRecording &r)
{
    std::string out
        = std::string(kMagic) + "\nkind " + kindName(r.kind) + "\nspec " + r.spec + "\nname " + r.name + "\nchannels";
    for (const std::string &c : r.channels)
        out += " " + c;
    out += "\nsamples\n";
    char number[40];
    for (const DeviceSample &s : r.samples) {
        std::snprintf(number, sizeof number, "%.6f %d %u", s.time, s.station, unsigned(s.buttons));
        out += number;
        for (double v : s.values) {
            std::snprintf(number, sizeof number, " %.9g", v);
            out += number;
        }
        out += '\n';
    }
    return out;
}

void saveRecording(const DeviceRecording &recording, const std::filesystem::path &file)
{
    model::writeFileAtomically(file, recordingText(recording));
}

DeviceRecorder::DeviceRecorder(const InputDevice &device)
{
    m_recording.kind = device.kind();
    m_recording.spec = device.spec();
    m_recording.name = device.name();
    m_recording.channels = device.channelNames();
    if (const auto *replay = dynamic_cast<const ReplayDevice *>(&device)) { // a replay records as the device it was
        m_recording.spec = replay->recording().spec;
        m_recording.name = replay->recording().name;
    }
}

void DeviceRecorder::add(const DeviceSample &sample)
{
    const std::lock_guard lock(m_mutex);
    if (m_start < 0)
        m_start = sample.time;
    DeviceSample s = sample;
    s.time = std::max(0.0, sample.time - m_start);
    if (!m_recording.samples.empty())
        s.time = std::max(s.time, m_recording.samples.back().time);
    if (s.values.size() != m_recording.channels.size()) // a glove that told its sensor count late
        m_recording.channels.resize(s.values.size(), "value");
    m_recording.samples.push_back(std::move(s));
}

DeviceRecording DeviceRecorder::recording() const
{
    const std::lock_guard lock(m_mutex);
    return m_recording;
}

std::size_t DeviceRecorder::size() const
{
    const std::lock_guard lock(m_mutex);
    return m_recording.samples.size();
}

ReplayDevice::ReplayDevice(std::string spec, const std::filesystem::path &file)
    : InputDevice(std::move(spec))
    , m_file(file)
    , m_recording(loadRecording(file))
{
}

ReplayDevice::~ReplayDevice()
{
    close();
}

std::string ReplayDevice::name() const
{
    return "replay of " + (m_recording.name.empty() ? m_recording.spec : m_recording.name) + " ("
        + m_file.filename().string() + ")";
}

bool ReplayDevice::connect(std::string &)
{
    m_next = 0;
    return true;
}

InputDevice::ReadResult ReplayDevice::read(std::chrono::milliseconds timeout, std::string &error)
{
    if (m_next >= m_recording.samples.size()) {
        char text[96];
        std::snprintf(text, sizeof text, "end of the recording (%zu samples, %.1f s)", m_recording.samples.size(),
            m_recording.duration());
        error = text;
        return ReadResult::Finished;
    }
    const double now = elapsed() * m_speed;
    const double next = m_recording.samples[m_next].time;
    if (next > now) {
        const double wait = std::min((next - now) / m_speed, timeout.count() / 1000.0);
        std::this_thread::sleep_for(std::chrono::duration<double>(wait));
        return ReadResult::Idle;
    }
    while (m_next < m_recording.samples.size() && m_recording.samples[m_next].time <= now)
        deliver(m_recording.samples[m_next++]);
    return ReadResult::Samples;
}

} // namespace gw::devices
