#pragma once
// Devices emulated from their protocol documents, on pseudo-terminals (the kernel here has no
// uinput, uhid or hidraw): a serial Magellan SpaceMouse for the real spacenavd, a Polhemus LIBERTY
// or PATRIOT, a CyberGlove; and the real spacenavd started on one of them. Closing an emulator is
// unplugging its device.

#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace gw::test {

/// A pseudo-terminal: the emulator holds the master, the driver opens slavePath() (or link(), a
/// symlink that can be pointed at the next one, as a udev name stays while devices come and go).
class PseudoTerminal {
public:
    PseudoTerminal();
    ~PseudoTerminal();
    const std::string &slavePath() const { return m_slave; }
    /// Makes `path` a symlink to this terminal (replacing what is there).
    void link(const std::filesystem::path &path) const;
    void write(const std::string &bytes);
    /// What arrived within `timeout` ("" when nothing).
    std::string read(std::chrono::milliseconds timeout);
    /// Unplugs: the driver's next read fails.
    void close();
    bool isOpen() const { return m_master >= 0; }

private:
    int m_master = -1, m_slaveFd = -1;
    std::string m_slave;
};

/// A base for emulators that answer commands on their own thread.
class SerialEmulator {
public:
    virtual ~SerialEmulator();
    PseudoTerminal &terminal() { return m_pty; }
    const std::string &path() const { return m_pty.slavePath(); }
    /// Unplugs the device (the thread stops, the terminal closes).
    void unplug();
    /// Everything the driver has written so far.
    std::string received() const;

protected:
    void start();
    /// Called with the bytes received so far (consume what you answer); and every millisecond.
    virtual void onInput(std::string &input) = 0;
    virtual void onTick() { }
    void send(const std::string &bytes);

    PseudoTerminal m_pty;

private:
    std::thread m_thread;
    std::atomic<bool> m_stop{ false };
    mutable std::mutex m_mutex;
    std::string m_received;
    std::mutex m_writeMutex;
};

/// A serial Magellan SpaceMouse: answers spacenavd's "vQ\r" with its version line; motion and keys
/// are sent as 'd' and 'k' packets in the Magellan nibble code.
class MagellanEmulator final : public SerialEmulator {
public:
    MagellanEmulator();
    ~MagellanEmulator() override;
    /// Whether spacenavd asked its version and set its mode.
    bool detected() const { return m_detected; }
    bool waitDetected(std::chrono::milliseconds timeout) const;
    /// One 'd' packet: x y z rx ry rz as the device's own axes (before the daemon's sign changes).
    void sendMotion(const std::array<int, 6> &axes);
    /// One 'k' packet: bit i is key i + 1 (bit 8 the '*' key).
    void sendKeys(unsigned keys);
    /// The 'd' packet of those axes.
    static std::string motionPacket(const std::array<int, 6> &axes);

protected:
    void onInput(std::string &input) override;

private:
    std::atomic<bool> m_detected{ false };
};

/// A Polhemus tracker: after "C\r" it streams one binary record per station at `rate` Hz until
/// "P"; the stations' poses are set from the test.
class PolhemusEmulator final : public SerialEmulator {
public:
    explicit PolhemusEmulator(bool liberty = true, double rate = 240.0, int stations = 1);
    ~PolhemusEmulator() override;
    /// Station (from 1) at a position in centimetres and an orientation w x y z.
    void setPose(int station, const std::array<float, 3> &cm, const std::array<float, 4> &quaternion);
    bool streaming() const { return m_streaming; }
    /// Records sent so far.
    long records() const { return m_records; }

    // Faults, for the driver to report and ignore.
    /// `bytes` of garbage (no record's signature in it) before every frame from now on (0: none).
    void setGarbage(int bytes) { m_garbage = bytes; }
    /// Frames per second from now on (a flood at ten times the rate, say).
    void setRate(double rate);
    /// Sends the first half of a frame, then nothing until resume(): a record cut off.
    void stopMidRecord();
    void resume();

protected:
    void onInput(std::string &input) override;
    void onTick() override;

private:
    bool m_liberty;
    std::atomic<double> m_rate;
    std::atomic<int> m_garbage{ 0 };
    std::atomic<bool> m_paused{ false }, m_cutOff{ false };
    std::mutex m_poseMutex;
    std::vector<std::pair<std::array<float, 3>, std::array<float, 4>>> m_poses;
    std::atomic<bool> m_streaming{ false };
    std::atomic<long> m_records{ 0 };
    std::chrono::steady_clock::time_point m_start;
    long m_frames = 0;
};

/// A CyberGlove: answers "?S" with its sensor count and streams after "S" (100 Hz) until "^c".
class CyberGloveEmulator final : public SerialEmulator {
public:
    explicit CyberGloveEmulator(int sensors = 22, double rate = 100.0);
    ~CyberGloveEmulator() override;
    void setValues(const std::vector<std::uint8_t> &values);
    bool streaming() const { return m_streaming; }

protected:
    void onInput(std::string &input) override;
    void onTick() override;

private:
    int m_sensors;
    double m_rate;
    std::mutex m_valuesMutex;
    std::vector<std::uint8_t> m_values;
    std::atomic<bool> m_streaming{ false };
    std::chrono::steady_clock::time_point m_start;
    long m_frames = 0;
};

/// Debian's spacenavd in the foreground, in a folder of its own (it binds run/spnav.sock relative to
/// its working directory), reading `serial` from its configuration; SPNAV_SOCKET points libspnav at
/// it. Stopped when destroyed.
class SpacenavdProcess {
public:
    SpacenavdProcess() = default;
    ~SpacenavdProcess();
    /// Starts it and waits (up to 15 s) for its socket: false with `error` set when it cannot run.
    bool start(const std::string &serial, std::string &error);
    void stop();
    bool running() const { return m_pid > 0; }
    std::string socket() const { return (m_dir / "run" / "spnav.sock").string(); }
    /// Where spacenavd is, "" when it is not installed.
    static std::string executable();

private:
    int m_pid = -1;
    std::filesystem::path m_dir;
};

} // namespace gw::test
