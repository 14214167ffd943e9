#include "device_emulators.h"

#include "devices/polhemus.h"

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <poll.h>
#include <stdexcept>
#include <sys/wait.h>
#include <termios.h>
#include <unistd.h>

namespace gw::test {

namespace fs = std::filesystem;

PseudoTerminal::PseudoTerminal()
{
    m_master = posix_openpt(O_RDWR | O_NOCTTY | O_CLOEXEC);
    if (m_master < 0 || grantpt(m_master) != 0 || unlockpt(m_master) != 0)
        throw std::runtime_error(std::string("cannot make a pseudo-terminal: ") + std::strerror(errno));
    m_slave = ptsname(m_master);
    // The emulator keeps the slave open too: the master then reads no EIO while the driver is away,
    // and a raw line keeps the kernel from echoing what the emulator sends.
    m_slaveFd = ::open(m_slave.c_str(), O_RDWR | O_NOCTTY | O_CLOEXEC);
    termios t{};
    tcgetattr(m_slaveFd, &t);
    cfmakeraw(&t);
    tcsetattr(m_slaveFd, TCSANOW, &t);
}

PseudoTerminal::~PseudoTerminal()
{
    close();
}

void PseudoTerminal::link(const fs::path &path) const
{
    std::error_code ignored;
    fs::remove(path, ignored);
    fs::create_symlink(m_slave, path);
}

void PseudoTerminal::write(const std::string &bytes)
{
    std::size_t done = 0;
    while (m_master >= 0 && done < bytes.size()) {
        const ssize_t n = ::write(m_master, bytes.data() + done, bytes.size() - done);
        if (n < 0 && (errno == EAGAIN || errno == EINTR))
            continue;
        if (n <= 0)
            return;
        done += std::size_t(n);
    }
}

std::string PseudoTerminal::read(std::chrono::milliseconds timeout)
{
    if (m_master < 0)
        return {};
    pollfd p{ m_master, POLLIN, 0 };
    if (::poll(&p, 1, int(timeout.count())) <= 0 || !(p.revents & POLLIN))
        return {};
    char buffer[512];
    const ssize_t n = ::read(m_master, buffer, sizeof buffer);
    return n > 0 ? std::string(buffer, std::size_t(n)) : std::string();
}

void PseudoTerminal::close()
{
    if (m_slaveFd >= 0)
        ::close(m_slaveFd);
    if (m_master >= 0)
        ::close(m_master);
    m_slaveFd = m_master = -1;
}

SerialEmulator::~SerialEmulator()
{
    // Derived destructors call unplug(): their members are gone by now.
}

void SerialEmulator::start()
{
    m_thread = std::thread([this] {
        std::string input;
        while (!m_stop) {
            const std::string bytes = m_pty.read(std::chrono::milliseconds(1));
            if (!bytes.empty()) {
                {
                    const std::lock_guard lock(m_mutex);
                    m_received += bytes;
                }
                input += bytes;
                onInput(input);
            }
            onTick();
        }
    });
}

void SerialEmulator::unplug()
{
    m_stop = true;
    if (m_thread.joinable())
        m_thread.join();
    m_pty.close();
}

std::string SerialEmulator::received() const
{
    const std::lock_guard lock(m_mutex);
    return m_received;
}

void SerialEmulator::send(const std::string &bytes)
{
    const std::lock_guard lock(m_writeMutex);
    m_pty.write(bytes);
}

MagellanEmulator::MagellanEmulator()
{
    start();
}

MagellanEmulator::~MagellanEmulator()
{
    unplug();
}

bool MagellanEmulator::waitDetected(std::chrono::milliseconds timeout) const
{
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (!m_detected && std::chrono::steady_clock::now() < end)
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    return m_detected;
}

std::string MagellanEmulator::motionPacket(const std::array<int, 6> &axes)
{
    static constexpr char code[] = "0AB3D56GH9:K<MN?";
    std::string p = "d";
    for (int v : axes) {
        const unsigned u = unsigned(v + 0x8000) & 0xffff;
        for (int shift = 12; shift >= 0; shift -= 4)
            p += code[(u >> shift) & 15];
    }
    return p + "\r";
}

void MagellanEmulator::sendMotion(const std::array<int, 6> &axes)
{
    send(motionPacket(axes));
}

void MagellanEmulator::sendKeys(unsigned keys)
{
    static constexpr char code[] = "0AB3D56GH9:K<MN?";
    send(std::string("k") + code[keys & 15] + code[(keys >> 4) & 15] + code[(keys >> 8) & 15] + "\r");
}

void MagellanEmulator::onInput(std::string &input)
{
    // spacenavd probes for a Spaceball first ("\r@RESET\r": silence), then asks the Magellan's
    // version ("vQ\r") and sets its mode ("m3\r").
    if (const std::size_t at = input.find("vQ\r"); at != std::string::npos) {
        send("v  MAGELLAN  Version 6.60  3Dconnexion GmbH 05/11/01\r");
        input.erase(0, at + 3);
    }
    if (const std::size_t at = input.find("m3\r"); at != std::string::npos) {
        m_detected = true;
        input.erase(0, at + 3);
    }
    if (input.size() > 64)
        input.clear();
}

PolhemusEmulator::PolhemusEmulator(bool liberty, double rate, int stations)
    : m_liberty(liberty)
    , m_rate(rate)
    , m_poses(std::size_t(stations), { { 0.f, 0.f, 0.f }, { 1.f, 0.f, 0.f, 0.f } })
{
    start();
}

PolhemusEmulator::~PolhemusEmulator()
{
    unplug();
}

void PolhemusEmulator::setPose(int station, const std::array<float, 3> &cm, const std::array<float, 4> &q)
{
    const std::lock_guard lock(m_poseMutex);
    m_poses.at(std::size_t(station - 1)) = { cm, q };
}

void PolhemusEmulator::setRate(double rate)
{
    const std::lock_guard lock(m_poseMutex);
    m_rate = rate;
    m_start = std::chrono::steady_clock::now();
    m_frames = 0;
}

void PolhemusEmulator::stopMidRecord()
{
    m_cutOff = true;
}

void PolhemusEmulator::resume()
{
    const std::lock_guard lock(m_poseMutex);
    m_start = std::chrono::steady_clock::now();
    m_frames = 0;
    m_paused = false;
}

void PolhemusEmulator::onInput(std::string &input)
{
    for (std::size_t at; !input.empty();) {
        if (input[0] == 'P') { // single record / stop
            m_streaming = false;
            input.erase(0, 1);
            continue;
        }
        if ((at = input.find('\r')) == std::string::npos)
            return;
        const std::string command = input.substr(0, at);
        input.erase(0, at + 1);
        if (command == "C") {
            m_start = std::chrono::steady_clock::now();
            m_frames = 0;
            m_streaming = true;
        }
    }
}

void PolhemusEmulator::onTick()
{
    if (!m_streaming || m_paused)
        return;
    std::unique_lock lock(m_poseMutex);
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
    while (m_frames < long(t * m_rate)) {
        ++m_frames;
        std::string frame;
        for (int i = 0; i < m_garbage; ++i)
            frame += char("garbage\x01\xfe\x00"[i % 10]); // no 'L' 'Y' or 'P' 'A' in it
        for (std::size_t s = 0; s < m_poses.size(); ++s)
            frame += devices::polhemusRecord(m_liberty, int(s + 1), m_poses[s].first.data(), m_poses[s].second.data());
        if (m_cutOff.exchange(false)) {
            frame.resize(frame.size() / 2);
            m_paused = true;
        }
        lock.unlock();
        send(frame);
        lock.lock();
        m_records += long(m_poses.size());
        if (m_paused)
            return;
    }
}

CyberGloveEmulator::CyberGloveEmulator(int sensors, double rate)
    : m_sensors(sensors)
    , m_rate(rate)
    , m_values(std::size_t(sensors), 40)
{
    start();
}

CyberGloveEmulator::~CyberGloveEmulator()
{
    unplug();
}

void CyberGloveEmulator::setValues(const std::vector<std::uint8_t> &values)
{
    const std::lock_guard lock(m_valuesMutex);
    m_values = values;
}

void CyberGloveEmulator::onInput(std::string &input)
{
    while (!input.empty()) {
        if (input.starts_with("^c")) {
            m_streaming = false;
            input.erase(0, 2);
        } else if (input.starts_with("?S")) {
            send(std::string("?S") + char(m_sensors) + '\0');
            input.erase(0, 2);
        } else if (input[0] == 'S') {
            m_start = std::chrono::steady_clock::now();
            m_frames = 0;
            m_streaming = true;
            input.erase(0, 1);
        } else if (input.size() >= 2 || (input[0] != '^' && input[0] != '?')) {
            input.erase(0, 1); // not a command this glove knows
        } else {
            return; // the rest of a two-byte command is on its way
        }
    }
}

void CyberGloveEmulator::onTick()
{
    if (!m_streaming)
        return;
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
    while (m_frames < long(t * m_rate)) {
        ++m_frames;
        std::string record = "S";
        {
            const std::lock_guard lock(m_valuesMutex);
            for (std::uint8_t v : m_values)
                record += char(v);
        }
        record += '\0';
        send(record);
    }
}

SpacenavdProcess::~SpacenavdProcess()
{
    stop();
}

std::string SpacenavdProcess::executable()
{
    for (const char *p : { "/usr/bin/spacenavd", "/usr/sbin/spacenavd", "/usr/local/bin/spacenavd" })
        if (fs::exists(p))
            return p;
    return {};
}

bool SpacenavdProcess::start(const std::string &serial, std::string &error)
{
    const std::string exe = executable();
    if (exe.empty()) {
        error = "spacenavd is not installed (Debian's package spacenavd; scripts/install-deps.sh installs it)";
        return false;
    }
    char folder[] = "/tmp/gw-spacenavd-XXXXXX";
    if (!mkdtemp(folder)) {
        error = std::string("mkdtemp: ") + std::strerror(errno);
        return false;
    }
    m_dir = folder;
    fs::create_directories(m_dir / "run");
    const fs::path config = m_dir / "spnavrc";
    if (FILE *f = std::fopen(config.c_str(), "w")) {
        std::fprintf(f, "serial = %s\n", serial.c_str());
        std::fclose(f);
    }
    const std::string log = (m_dir / "spacenavd.log").string();
    m_pid = fork();
    if (m_pid == 0) {
        if (chdir(m_dir.c_str()) != 0)
            _exit(126);
        const int out = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        dup2(out, 1);
        dup2(out, 2);
        execl(exe.c_str(), exe.c_str(), "-d", "-v", "-c", config.c_str(), static_cast<char *>(nullptr));
        _exit(127);
    }
    // It probes for a Spaceball for about 2 s before it asks the Magellan, then binds its socket.
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(15);
    while (std::chrono::steady_clock::now() < end) {
        if (fs::exists(socket())) {
            setenv("SPNAV_SOCKET", socket().c_str(), 1);
            return true;
        }
        int status = 0;
        if (waitpid(m_pid, &status, WNOHANG) == m_pid) {
            m_pid = -1;
            error = "spacenavd exited before it made its socket (see " + log + ")";
            return false;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    error = "spacenavd made no socket within 15 s (see " + log + ")";
    stop();
    return false;
}

void SpacenavdProcess::stop()
{
    if (m_pid > 0) {
        kill(m_pid, SIGTERM);
        int status = 0;
        waitpid(m_pid, &status, 0);
        m_pid = -1;
    }
    if (!m_dir.empty()) {
        std::error_code ignored;
        fs::remove_all(m_dir, ignored);
        m_dir.clear();
    }
}

} // namespace gw::test
