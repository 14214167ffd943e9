#pragma once

#include "devices/input_device.h"

#include <Eigen/Geometry>

#include <filesystem>
#include <string>
#include <vector>

namespace gw::devices {

/// The tracker's pose of a sample (position in metres, quaternion w x y z); identity for a sample
/// that is not a tracker's.
Eigen::Isometry3d trackerPose(const DeviceSample &sample);

/// A tracker drives the wrist through a clutch: while engaged, the wrist moves by the tracker's
/// motion since the clutch engaged (turned into the world by the reference rotation, translation
/// scaled), so the supervisor's hand can start anywhere; released, the wrist stays.
class TrackerClutch {
public:
    /// The tracker's frame in the world (the reference calibration): identity by default.
    void setReference(const Eigen::Matrix3d &trackerToWorld) { m_reference = trackerToWorld; }
    void setScale(double scale) { m_scale = scale; }
    void engage(const Eigen::Isometry3d &tracker, const Eigen::Isometry3d &wrist);
    void release() { m_engaged = false; }
    bool engaged() const { return m_engaged; }
    /// The wrist for the tracker at `tracker` (the wrist it engaged with when released).
    Eigen::Isometry3d wrist(const Eigen::Isometry3d &tracker) const;

private:
    bool m_engaged = false;
    Eigen::Matrix3d m_reference = Eigen::Matrix3d::Identity();
    double m_scale = 1.0;
    Eigen::Isometry3d m_tracker0 = Eigen::Isometry3d::Identity(), m_wrist0 = Eigen::Isometry3d::Identity();
};

/// A 6-DOF mouse's axes with its dead zone and dominant-axis mode: values within the dead zone read
/// 0; in dominant-axis mode only the largest of the six stays.
std::vector<double> shapedSixDof(const std::vector<double> &axes, double deadZone, bool dominantAxis);

/// spacenavd's axes (x right, y up, z away from the user; rotations alike) in a right-handed camera
/// frame (x right, y up, z toward the viewer).
Eigen::Matrix3d spacenavToCamera();

/// A glove's calibration for one hand and one user: the raw value of each sensor with the hand open
/// and in a fist, and a joints-by-sensors matrix from the sensors' bend (0 open, 1 fist) to each
/// joint's place in its range (0 lower limit, 1 upper), so coupled joints and synergies are rows
/// with several entries.
struct GloveCalibration {
    std::string hand, user;
    std::vector<std::string> sensors; ///< the glove's channel names
    std::vector<double> open, fist;   ///< raw values, one per sensor
    std::vector<std::string> joints;  ///< the hand's actuated joints the rows drive
    std::vector<double> lower, upper; ///< each joint's range (radians or metres)
    Eigen::MatrixXd sensorToJoint;    ///< joints.size() x sensors.size()

    /// Each sensor's bend, 0 open to 1 fist (clamped).
    Eigen::VectorXd bends(const DeviceSample &sample) const;
    /// The joints' values for a sample, within their ranges.
    Eigen::VectorXd jointValues(const DeviceSample &sample) const;
    /// Empty when it can be used, else why not.
    std::string problem() const;
};

/// A calibration that maps the glove's sensors onto the joints in order (joint j from sensor
/// round(j * sensors / joints)), with open and fist at the sensors' usual extremes (`rawOpen`,
/// `rawFist`); capture both to replace them.
GloveCalibration defaultGloveCalibration(const std::vector<std::string> &sensors, double rawOpen, double rawFist,
    const std::vector<std::string> &joints, const std::vector<double> &lower, const std::vector<double> &upper);

/// The profile file (text): hand, user, sensors with open and fist, joints with their ranges and
/// their row of the matrix. Throws model::LoadError naming the file and line.
GloveCalibration loadGloveCalibration(const std::filesystem::path &file);
void saveGloveCalibration(const GloveCalibration &calibration, const std::filesystem::path &file);

} // namespace gw::devices
