// The input devices' calibrations, per-user profiles and recordings (docs/devices.md): a glove's
// open and fist captured, a tracker's reference, saved and loaded per device and user.
#include "input/device_manager.h"

#include "editing/document.h"

#include "devices/recording.h"
#include "model/kinematics/kinematic_model.h"

#include <QDir>
#include <QFileInfo>
#include <QStandardPaths>

#include <algorithm>

namespace gw::app {

namespace {

/// The usual raw range of a glove's sensors, open to fist, until its calibration is captured (a
/// replay's: the recorded glove's).
std::pair<double, double> rawRange(const devices::InputDevice &device)
{
    const auto *replay = dynamic_cast<const devices::ReplayDevice *>(&device);
    const std::string spec = replay ? replay->recording().spec : device.spec();
    if (spec.starts_with("cyberglove:"))
        return { 30.0, 220.0 }; // its bytes run 1 to 254
    if (spec == "p5")
        return { 5.0, 55.0 }; // its bends run 0 to 63
    return { 0.0, 255.0 };
}

} // namespace

void DeviceManager::resetCalibration(Device &d)
{
    if (d.device->kind() != devices::DeviceKind::Glove || !m_document->hand())
        return;
    const model::KinematicModel &m = *m_document->hand()->model;
    std::vector<std::string> joints;
    std::vector<double> lower, upper;
    const Eigen::VectorXd lo = m.lowerLimits(), hi = m.upperLimits();
    for (int q = 0; q < m.nq(); ++q) {
        joints.push_back(m_document->jointName(q).toStdString());
        lower.push_back(lo[q]);
        upper.push_back(hi[q]);
    }
    const auto [open, fist] = rawRange(*d.device);
    // The bend sensors: a glove's channels before the position some gloves add (x y z visible).
    std::vector<std::string> sensors = d.device->channelNames();
    if (const auto x = std::find(sensors.begin(), sensors.end(), "x"); x != sensors.end())
        sensors.erase(x, sensors.end());
    d.calibration = devices::defaultGloveCalibration(sensors, open, fist, joints, lower, upper);
    d.calibration.hand = m_document->hand()->hand ? m_document->hand()->hand->name : m_document->hand()->name;
    d.calibration.user = userName().toStdString();
    // The supervisor's own profile for this hand, when there is one for this glove's sensors.
    const QString profile = profileFor(d);
    if (!QFileInfo::exists(profile))
        return;
    try {
        devices::GloveCalibration saved = devices::loadGloveCalibration(profile.toStdString());
        if (saved.sensors.size() == d.calibration.sensors.size() && saved.joints == d.calibration.joints)
            d.calibration = std::move(saved);
    } catch (const std::exception &e) {
        d.message = tr("the glove profile %1 does not load: %2").arg(profile, QString::fromUtf8(e.what()));
    }
}

QString DeviceManager::userName()
{
    const QString user = qEnvironmentVariable("USER", qEnvironmentVariable("USERNAME"));
    return user.isEmpty() ? QStringLiteral("default") : user;
}

QString DeviceManager::profileFor(const Device &d) const
{
    if (d.device->kind() != devices::DeviceKind::Glove || d.calibration.hand.empty())
        return {};
    return m_profileFolder + "/" + userName() + "/" + QString::fromStdString(d.calibration.hand) + ".gwglove";
}

QString DeviceManager::profileFile(const QString &spec) const
{
    const Device *d = device(spec);
    return d ? profileFor(*d) : QString();
}

bool DeviceManager::saveProfile(const QString &spec, QString *error)
{
    const QString file = profileFile(spec);
    if (file.isEmpty()) {
        if (error)
            *error = tr("%1 is not a glove connected to a hand").arg(spec);
        return false;
    }
    try {
        QDir().mkpath(QFileInfo(file).path());
        devices::saveGloveCalibration(device(spec)->calibration, file.toStdString());
    } catch (const std::exception &e) {
        if (error)
            *error = QString::fromUtf8(e.what());
        return false;
    }
    return true;
}

bool DeviceManager::setReference(const QString &spec)
{
    Device *d = find(spec);
    if (!d || d->device->kind() != devices::DeviceKind::Tracker || d->last.values.size() < 7)
        return false;
    d->tracker.setReference(m_cameraFrame() * devices::trackerPose(d->last).linear().transpose());
    return true;
}

bool DeviceManager::capture(const QString &spec, std::vector<double> devices::GloveCalibration::*values)
{
    Device *d = find(spec);
    if (!d || d->device->kind() != devices::DeviceKind::Glove)
        return false;
    std::vector<double> &to = d->calibration.*values;
    if (d->last.values.size() < to.size())
        return false;
    to.assign(d->last.values.begin(), d->last.values.begin() + std::ptrdiff_t(to.size()));
    return true;
}

bool DeviceManager::captureOpen(const QString &spec)
{
    return capture(spec, &devices::GloveCalibration::open);
}

bool DeviceManager::captureFist(const QString &spec)
{
    return capture(spec, &devices::GloveCalibration::fist);
}

bool DeviceManager::setCalibration(const QString &spec, const devices::GloveCalibration &c, QString *error)
{
    Device *d = find(spec);
    QString why;
    if (!d)
        why = tr("no device %1").arg(spec);
    else if (const std::string p = c.problem(); !p.empty())
        why = QString::fromStdString(p);
    else if (c.sensors.size() != d->calibration.sensors.size())
        why = tr("the calibration has %1 sensors, %2 has %3")
                  .arg(c.sensors.size())
                  .arg(spec)
                  .arg(d->calibration.sensors.size());
    if (!why.isEmpty()) {
        if (error)
            *error = why;
        return false;
    }
    d->calibration = c;
    return true;
}

bool DeviceManager::startRecording(const QString &spec, QString *error)
{
    Device *d = find(spec);
    if (!d) {
        if (error)
            *error = tr("no device %1").arg(spec);
        return false;
    }
    d->recorder = std::make_shared<devices::DeviceRecorder>(*d->device);
    return true;
}

bool DeviceManager::stopRecording(const QString &spec, const QString &file, QString *error)
{
    Device *d = find(spec);
    if (!d || !d->recorder) {
        if (error)
            *error = tr("%1 is not being recorded").arg(spec);
        return false;
    }
    try {
        devices::saveRecording(d->recorder->recording(), file.toStdString());
    } catch (const std::exception &e) {
        if (error)
            *error = QString::fromUtf8(e.what());
        return false;
    }
    d->recorder.reset();
    return true;
}

} // namespace gw::app
