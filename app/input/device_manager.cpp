#include "input/device_manager.h"

#include "editing/document.h"

#include "devices/device_factory.h"
#include "devices/recording.h"
#include "devices/six_dof.h"
#include "model/kinematics/kinematic_model.h"

#include <QDir>
#include <QFileInfo>
#include <QStandardPaths>
#include <QTimer>

#include <algorithm>
#include <mutex>

namespace gw::app {

using Clock = std::chrono::steady_clock;

/// What a device's thread hands to the GUI thread: its samples (with when they arrived) and status
/// changes; one queued call drains them all.
struct DeviceManager::Inbox {
    std::mutex mutex;
    std::vector<std::pair<devices::DeviceSample, Clock::time_point>> samples;
    struct Status {
        devices::DeviceStatus status;
        std::string message;
        std::size_t after; ///< how many of the samples came before it
    };
    std::vector<Status> statuses;
    bool posted = false;
};

DeviceManager::DeviceManager(Document *document, QObject *parent)
    : QObject(parent)
    , m_document(document)
    , m_timer(new QTimer(this))
{
    m_timer->setInterval(10);
    connect(m_timer, &QTimer::timeout, this, &DeviceManager::tick);
    // A front view: the camera looks along +y with z up.
    m_cameraFrame = [] { return (Eigen::Matrix3d() << 1, 0, 0, 0, 0, 1, 0, -1, 0).finished(); };
    m_profileFolder = QStandardPaths::writableLocation(QStandardPaths::AppConfigLocation) + "/gloves";
    connect(document, &Document::worldReset, this, [this] {
        for (auto &d : m_devices)
            resetCalibration(*d);
    });
}

DeviceManager::~DeviceManager()
{
    for (auto &d : m_devices)
        d->device->close();
}

QString DeviceManager::statusText(devices::DeviceStatus status)
{
    return QString::fromUtf8(devices::statusName(status));
}

bool DeviceManager::connectDevice(const QString &spec, QString *error)
{
    if (find(spec)) {
        if (error)
            *error = tr("%1 is connected already").arg(spec);
        return false;
    }
    std::string why;
    std::unique_ptr<devices::InputDevice> device = devices::makeDevice(spec.toStdString(), why);
    if (!device) {
        if (error)
            *error = QString::fromStdString(why);
        return false;
    }
    auto d = std::make_unique<Device>();
    d->spec = spec;
    d->device = std::move(device);
    resetCalibration(*d);
    auto inbox = d->inbox = std::make_shared<Inbox>();
    auto post = [this, inbox, spec] {
        if (inbox->posted)
            return;
        inbox->posted = true;
        QMetaObject::invokeMethod(
            this, [this, spec] { drain(spec); }, Qt::QueuedConnection);
    };
    d->device->open(
        [inbox, post](const devices::DeviceSample &s) {
            const std::lock_guard lock(inbox->mutex);
            inbox->samples.emplace_back(s, Clock::now());
            post();
        },
        [inbox, post](devices::DeviceStatus status, const std::string &message) {
            const std::lock_guard lock(inbox->mutex);
            inbox->statuses.push_back({ status, message, inbox->samples.size() });
            post();
        });
    m_devices.push_back(std::move(d));
    emit devicesChanged();
    return true;
}

bool DeviceManager::disconnectDevice(const QString &spec)
{
    for (std::size_t i = 0; i < m_devices.size(); ++i)
        if (m_devices[i]->spec == spec || QString::fromStdString(m_devices[i]->device->name()) == spec) {
            m_devices[i]->device->close();
            m_devices.erase(m_devices.begin() + std::ptrdiff_t(i));
            emit devicesChanged();
            return true;
        }
    return false;
}

QStringList DeviceManager::specs() const
{
    QStringList out;
    for (const auto &d : m_devices)
        out << d->spec;
    return out;
}

const DeviceManager::Device *DeviceManager::device(const QString &specOrName) const
{
    for (const auto &d : m_devices)
        if (d->spec == specOrName || QString::fromStdString(d->device->name()) == specOrName)
            return d.get();
    return nullptr;
}

DeviceManager::Device *DeviceManager::find(const QString &spec)
{
    return const_cast<Device *>(device(spec));
}

std::size_t DeviceManager::backlog() const
{
    std::size_t n = 0;
    for (const auto &d : m_devices) {
        const std::lock_guard lock(d->inbox->mutex);
        n += d->inbox->samples.size();
    }
    return n;
}

bool DeviceManager::setTarget(const QString &spec, Target target)
{
    Device *d = find(spec);
    if (!d || d->device->kind() != devices::DeviceKind::SixDof)
        return false;
    d->target = target;
    return true;
}

bool DeviceManager::setClutch(const QString &spec, bool held)
{
    Device *d = find(spec);
    if (!d || d->device->kind() != devices::DeviceKind::Tracker)
        return false;
    d->clutch = held;
    if (!held) {
        d->tracker.release();
        d->gesture = 0;
    }
    return true;
}

bool DeviceManager::setSixDofShaping(const QString &spec, double sensitivity, double deadZone, bool dominantAxis)
{
    Device *d = find(spec);
    if (!d || !(sensitivity > 0) || !(deadZone >= 0))
        return false;
    d->sensitivity = sensitivity;
    d->deadZone = deadZone;
    d->dominantAxis = dominantAxis;
    return true;
}

void DeviceManager::drain(const QString &spec)
{
    const auto it = std::find_if(m_devices.begin(), m_devices.end(), [&](const auto &d) { return d->spec == spec; });
    if (it == m_devices.end()) // disconnected since it posted
        return;
    Device &d = **it;
    std::vector<std::pair<devices::DeviceSample, Clock::time_point>> samples;
    std::vector<Inbox::Status> statuses;
    {
        Inbox &inbox = *d.inbox;
        const std::lock_guard lock(inbox.mutex);
        samples.swap(inbox.samples);
        statuses.swap(inbox.statuses);
        inbox.posted = false;
    }
    // In the order they came: a replay's end or an unplug ends the gesture of the samples before it.
    std::size_t done = 0;
    auto samplesUpTo = [&](std::size_t end) {
        if (end > done)
            applySamples(d, { samples.begin() + std::ptrdiff_t(done), samples.begin() + std::ptrdiff_t(end) });
        done = std::max(done, end);
    };
    for (const Inbox::Status &st : statuses) {
        samplesUpTo(st.after);
        d.status = st.status;
        d.message = QString::fromStdString(st.message);
        if (st.status != devices::DeviceStatus::Connected) {
            d.gesture = 0;
            d.rates.assign(d.rates.size(), 0.0);
        }
        emit statusChanged(d.spec, statusText(st.status), d.message);
    }
    samplesUpTo(samples.size());
}

void DeviceManager::applySamples(
    Device &d, const std::vector<std::pair<devices::DeviceSample, Clock::time_point>> &samples)
{
    d.samples += long(samples.size());
    if (d.recorder)
        for (const auto &s : samples)
            d.recorder->add(s.first);
    // Poses and shapes are absolute: the newest sample says it all, so a burst the GUI could not
    // keep up with costs one edit, not a backlog. Around a button's change (a clutch) the samples
    // on either side count too. A tracker's station 1 drives the wrist.
    std::vector<std::size_t> relevant;
    for (std::size_t i = 0; i < samples.size(); ++i)
        if (d.device->kind() != devices::DeviceKind::Tracker || samples[i].first.station == 1)
            relevant.push_back(i);
    if (relevant.empty())
        return;
    const Clock::time_point oldest = samples.front().second; // the latency of the oldest one waiting
    const Clock::time_point newest = samples.back().second;
    std::uint32_t before = d.last.buttons;
    for (std::size_t j = 0; j + 1 < relevant.size(); ++j) {
        const devices::DeviceSample &s = samples[relevant[j]].first;
        if (s.buttons != before || s.buttons != samples[relevant[j + 1]].first.buttons)
            apply(d, s, oldest, newest);
        before = s.buttons;
    }
    apply(d, samples[relevant.back()].first, oldest, newest);
    emit sampleApplied(d.spec);
}

void DeviceManager::apply(
    Device &d, const devices::DeviceSample &s, Clock::time_point arrival, Clock::time_point newest)
{
    const Clock::time_point now = Clock::now();
    switch (d.device->kind()) {
    case devices::DeviceKind::SixDof: {
        // The cap's buttons: the first switches between the wrist and the camera, the second the
        // dominant-axis mode.
        const std::uint32_t pressed = s.buttons & ~d.last.buttons;
        if (pressed & 1u) {
            d.target = d.target == Target::Wrist ? Target::Camera : Target::Wrist;
            d.gesture = 0;
            emit statusChanged(d.spec, statusText(d.status),
                d.target == Target::Wrist ? tr("moves the wrist") : tr("moves the camera"));
        }
        if (pressed & 2u)
            d.dominantAxis = !d.dominantAxis;
        d.rates = devices::shapedSixDof(s.values, d.deadZone, d.dominantAxis);
        const bool moving = std::any_of(d.rates.begin(), d.rates.end(), [](double v) { return v != 0.0; });
        if (moving && d.gesture == 0)
            d.gesture = newGesture();
        if (!moving)
            d.gesture = 0;
        if (moving && !m_timer->isActive()) {
            m_lastTick = now;
            m_timer->start();
        }
        break;
    }
    case devices::DeviceKind::Tracker: {
        if (s.station != 1)
            break;
        const bool held = d.clutch || s.buttons != 0;
        const Eigen::Isometry3d pose = devices::trackerPose(s);
        if (held && !d.tracker.engaged()) {
            d.tracker.engage(pose, m_document->wristPose());
            d.gesture = newGesture();
        } else if (!held && d.tracker.engaged()) {
            d.tracker.release();
            d.gesture = 0;
        }
        if (d.tracker.engaged())
            m_document->setWristPose(d.tracker.wrist(pose), d.gesture);
        break;
    }
    case devices::DeviceKind::Glove: {
        const std::size_t bends = d.calibration.sensors.size();
        if (!m_document->hand() || !d.calibration.problem().empty() || s.values.size() < bends)
            break;
        // A glove that sees where it is (the P5: x y z and "seen" after its bends) moves the wrist
        // while its first button is held, the fingers still; released, the fingers follow it again.
        if (s.values.size() >= bends + 4) {
            const bool held = (s.buttons & 1u) && s.values[bends + 3] > 0.5;
            Eigen::Isometry3d at = Eigen::Isometry3d::Identity();
            at.translation() = Eigen::Vector3d(s.values[bends], s.values[bends + 1], s.values[bends + 2]);
            if (held && !d.tracker.engaged()) {
                d.tracker.setReference(m_cameraFrame()); // the tower faces the supervisor, like the screen
                d.tracker.engage(at, m_document->wristPose());
                d.gesture = newGesture();
            } else if (!held && d.tracker.engaged()) {
                d.tracker.release();
                d.gesture = 0;
            }
            if (d.tracker.engaged()) {
                m_document->setWristPose(d.tracker.wrist(at), d.gesture);
                d.lastArrival = newest;
                break;
            }
        }
        // A pause of more than half a second in the glove's stream (between when the samples came,
        // not when the GUI applied them: a stalled GUI once split one replay into two steps).
        if (d.gesture == 0 || arrival - d.lastArrival > std::chrono::milliseconds(500))
            d.gesture = newGesture();
        const Eigen::VectorXd q = d.calibration.jointValues(s);
        if (q.size() == m_document->hand()->model->nq())
            m_document->setHandConfiguration(q, tr("Shape the hand with the glove"), d.gesture);
        d.lastArrival = newest;
        break;
    }
    }
    d.last = s;
    if (d.device->kind() != devices::DeviceKind::SixDof && m_latencies.size() < 100000)
        m_latencies.push_back(std::chrono::duration<double>(Clock::now() - arrival).count());
}

void DeviceManager::tick()
{
    const Clock::time_point now = Clock::now();
    const double dt = std::chrono::duration<double>(now - m_lastTick).count();
    m_lastTick = now;
    bool anyMoving = false;
    for (auto &dp : m_devices) {
        Device &d = *dp;
        if (d.device->kind() != devices::DeviceKind::SixDof || d.gesture == 0 || d.rates.size() != 6)
            continue;
        anyMoving = true;
        devices::SixDofMapping mapping;
        mapping.deadZone = 0.0; // shaped already
        mapping.metresPerSecondPerUnit *= d.sensitivity;
        mapping.radiansPerSecondPerUnit *= d.sensitivity;
        mapping.deviceToFrame = m_cameraFrame() * devices::spacenavToCamera();
        devices::SixDofSample sample;
        sample.translation = { d.rates[0], d.rates[1], d.rates[2] };
        sample.rotation = { d.rates[3], d.rates[4], d.rates[5] };
        sample.period = std::min(dt, 0.1);
        if (d.target == Target::Camera) {
            if (m_cameraMover) {
                const Eigen::Isometry3d moved = devices::applySixDof(Eigen::Isometry3d::Identity(), sample, mapping);
                m_cameraMover(moved.translation(),
                    Eigen::AngleAxisd(moved.linear()).axis() * Eigen::AngleAxisd(moved.linear()).angle());
            }
            continue;
        }
        m_document->setWristPose(devices::applySixDof(m_document->wristPose(), sample, mapping), d.gesture);
    }
    if (!anyMoving)
        m_timer->stop();
}

} // namespace gw::app
