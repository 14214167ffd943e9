#include "devices/mapping.h"

#include "model/core/atomic_file.h"
#include "model/core/errors.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace gw::devices {

Eigen::Isometry3d trackerPose(const DeviceSample &s)
{
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    if (s.values.size() < 7)
        return pose;
    Eigen::Quaterniond q(s.values[3], s.values[4], s.values[5], s.values[6]);
    if (q.norm() < 1e-9)
        return pose;
    pose.linear() = q.normalized().toRotationMatrix();
    pose.translation() = Eigen::Vector3d(s.values[0], s.values[1], s.values[2]);
    return pose;
}

void TrackerClutch::engage(const Eigen::Isometry3d &tracker, const Eigen::Isometry3d &wrist)
{
    m_tracker0 = tracker;
    m_wrist0 = wrist;
    m_engaged = true;
}

Eigen::Isometry3d TrackerClutch::wrist(const Eigen::Isometry3d &tracker) const
{
    if (!m_engaged)
        return m_wrist0;
    const Eigen::Matrix3d &c = m_reference;
    Eigen::Isometry3d w = m_wrist0;
    w.translation() += c * (tracker.translation() - m_tracker0.translation()) * m_scale;
    const Eigen::Matrix3d turn = c * (tracker.linear() * m_tracker0.linear().transpose()) * c.transpose();
    w.linear() = Eigen::Quaterniond(turn * m_wrist0.linear()).normalized().toRotationMatrix();
    return w;
}

std::vector<double> shapedSixDof(const std::vector<double> &axes, double deadZone, bool dominantAxis)
{
    std::vector<double> out = axes;
    for (double &v : out)
        if (!std::isfinite(v) || std::abs(v) <= deadZone)
            v = 0.0;
    if (dominantAxis && !out.empty()) {
        const auto big
            = std::max_element(out.begin(), out.end(), [](double a, double b) { return std::abs(a) < std::abs(b); });
        for (auto it = out.begin(); it != out.end(); ++it)
            if (it != big)
                *it = 0.0;
    }
    return out;
}

Eigen::Matrix3d spacenavToCamera()
{
    return Eigen::Vector3d(1.0, 1.0, -1.0).asDiagonal();
}

Eigen::VectorXd GloveCalibration::bends(const DeviceSample &sample) const
{
    Eigen::VectorXd b = Eigen::VectorXd::Zero(Eigen::Index(sensors.size()));
    for (std::size_t i = 0; i < sensors.size() && i < sample.values.size(); ++i) {
        const double span = fist[i] - open[i];
        b[Eigen::Index(i)] = std::abs(span) < 1e-12 ? 0.0 : std::clamp((sample.values[i] - open[i]) / span, 0.0, 1.0);
    }
    return b;
}

Eigen::VectorXd GloveCalibration::jointValues(const DeviceSample &sample) const
{
    const Eigen::VectorXd t = sensorToJoint * bends(sample);
    Eigen::VectorXd q(t.size());
    for (Eigen::Index j = 0; j < t.size(); ++j) {
        const std::size_t k = std::size_t(j);
        q[j] = lower[k] + std::clamp(t[j], 0.0, 1.0) * (upper[k] - lower[k]);
    }
    return q;
}

std::string GloveCalibration::problem() const
{
    if (sensors.empty() || joints.empty())
        return "the calibration has no sensors or no joints";
    if (open.size() != sensors.size() || fist.size() != sensors.size())
        return "the calibration needs an open and a fist value for every sensor";
    if (lower.size() != joints.size() || upper.size() != joints.size())
        return "the calibration needs a range for every joint";
    if (sensorToJoint.rows() != Eigen::Index(joints.size()) || sensorToJoint.cols() != Eigen::Index(sensors.size()))
        return "the calibration's matrix must have a row per joint and a column per sensor";
    if (!sensorToJoint.allFinite())
        return "the calibration's matrix must be finite";
    return {};
}

GloveCalibration defaultGloveCalibration(const std::vector<std::string> &sensors, double rawOpen, double rawFist,
    const std::vector<std::string> &joints, const std::vector<double> &lower, const std::vector<double> &upper)
{
    GloveCalibration c;
    c.sensors = sensors;
    c.open.assign(sensors.size(), rawOpen);
    c.fist.assign(sensors.size(), rawFist);
    c.joints = joints;
    c.lower = lower;
    c.upper = upper;
    c.sensorToJoint = Eigen::MatrixXd::Zero(Eigen::Index(joints.size()), Eigen::Index(sensors.size()));
    if (!sensors.empty())
        for (std::size_t j = 0; j < joints.size(); ++j) {
            const std::size_t s = std::min(sensors.size() - 1,
                std::size_t(std::lround(double(j) * double(sensors.size()) / double(joints.size()))));
            c.sensorToJoint(Eigen::Index(j), Eigen::Index(s)) = 1.0;
        }
    return c;
}

GloveCalibration loadGloveCalibration(const std::filesystem::path &file)
{
    std::ifstream in(file);
    const std::string where = file.string();
    if (!in)
        throw model::LoadError(where, 0, 0, "cannot open the glove calibration");
    GloveCalibration c;
    std::vector<std::vector<double>> rows;
    std::string line;
    int number = 0;
    auto fail = [&](const std::string &s) { throw model::LoadError(where, number, 1, s); };
    while (std::getline(in, line)) {
        ++number;
        std::istringstream f(line);
        std::string key;
        if (!(f >> key) || key[0] == '#')
            continue;
        if (number == 1 && key != "graspwright-glove-calibration")
            fail("not a glove calibration (its first line must be \"graspwright-glove-calibration 1\")");
        if (key == "graspwright-glove-calibration")
            continue;
        if (key == "hand" || key == "user") {
            std::string value;
            std::getline(f >> std::ws, value);
            (key == "hand" ? c.hand : c.user) = value;
        } else if (key == "sensor") {
            std::string name;
            double open = 0, fist = 0;
            if (!(f >> name >> open >> fist))
                fail("a sensor line is: sensor NAME OPEN FIST");
            c.sensors.push_back(name);
            c.open.push_back(open);
            c.fist.push_back(fist);
        } else if (key == "joint") {
            std::string name;
            double lo = 0, hi = 0;
            if (!(f >> name >> lo >> hi))
                fail("a joint line is: joint NAME LOWER UPPER WEIGHT...");
            std::vector<double> row;
            for (double w; f >> w;)
                row.push_back(w);
            if (row.size() != c.sensors.size())
                fail("joint " + name + " has " + std::to_string(row.size()) + " weights for "
                    + std::to_string(c.sensors.size()) + " sensors");
            c.joints.push_back(name);
            c.lower.push_back(lo);
            c.upper.push_back(hi);
            rows.push_back(std::move(row));
        } else {
            fail("unknown line '" + key + "' (hand, user, sensor, joint)");
        }
    }
    c.sensorToJoint.resize(Eigen::Index(rows.size()), Eigen::Index(c.sensors.size()));
    for (std::size_t j = 0; j < rows.size(); ++j)
        for (std::size_t s = 0; s < rows[j].size(); ++s)
            c.sensorToJoint(Eigen::Index(j), Eigen::Index(s)) = rows[j][s];
    if (const std::string p = c.problem(); !p.empty())
        throw model::LoadError(where, number, 1, p);
    return c;
}

void saveGloveCalibration(const GloveCalibration &c, const std::filesystem::path &file)
{
    std::string out = "graspwright-glove-calibration 1\nhand " + c.hand + "\nuser " + c.user + "\n";
    char n[64];
    for (std::size_t s = 0; s < c.sensors.size(); ++s) {
        std::snprintf(n, sizeof n, " %.9g %.9g\n", c.open[s], c.fist[s]);
        out += "sensor " + c.sensors[s] + n;
    }
    for (std::size_t j = 0; j < c.joints.size(); ++j) {
        std::snprintf(n, sizeof n, " %.9g %.9g", c.lower[j], c.upper[j]);
        out += "joint " + c.joints[j] + n;
        for (Eigen::Index s = 0; s < c.sensorToJoint.cols(); ++s) {
            std::snprintf(n, sizeof n, " %.9g", c.sensorToJoint(Eigen::Index(j), s));
            out += n;
        }
        out += "\n";
    }
    model::writeFileAtomically(file, out);
}

} // namespace gw::devices
