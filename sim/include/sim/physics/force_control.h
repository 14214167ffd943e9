#pragma once

#include "sim/physics/grasp_simulation.h"

#include <Eigen/Geometry>

#include <vector>

namespace gw::model {
struct GraspObject;
struct Hand;
} // namespace gw::model

namespace gw::sim {

/// Whole-hand force control (paper SIII.C.2 and SIII.D): one finger (the thumb) is active and
/// torque controlled so that its touch sensor reads the desired force; the other fingers and the
/// palm hold their position, so their passive contacts balance the active force and the object's
/// weight.
struct ForceControlOptions {
    double step = 1e-3;              ///< seconds
    double duration = 1.5;           ///< seconds simulated
    double integralGain = 20.0;      ///< newtons of command per newton-second of error
    double skin = 0.0;               ///< touch sensors' skin beyond the pads, metres
    double sensorStiffness = 2000.0; ///< N/m
    Eigen::Vector3d gravity{ 0.0, 0.0, -9.81 };
    double forceTolerance = 0.05; ///< the grasp holds when the mean reading is this near the target (fraction)
    double restSpeed = 0.005;     ///< ... and the object ends slower than this, m/s
};

struct ForceControlResult {
    int active = -1; ///< the finger that pushed (an index of Hand::fingers)
    double targetForce = 0.0;
    double activeReading = 0.0;              ///< the active finger's sensors (summed) at the end, newtons
    double meanActiveReading = 0.0;          ///< over the last third of the run
    std::vector<double> passiveReadings;     ///< every other finger's and the palm's sensors at the end
    double drift = 0.0;                      ///< of the object from its start, metres
    double finalSpeed = 0.0;                 ///< of the object, m/s
    std::vector<SimulationContact> contacts; ///< at the end
    bool holds = false;                      ///< the active reading reached the target and the object came to rest
};

/// The finger the whole-hand controller drives: the one marked as the thumb, else one named so,
/// else the last; -1 for a hand without fingers.
int activeFinger(const model::Hand &hand);

/// Runs the whole-hand controller: finger `active` (an index of Hand::fingers) pushes with
/// `force` newtons measured by its touch sensor, the others hold `q`.
ForceControlResult holdWholeHand(const model::Hand &hand, const Eigen::Isometry3d &handBase, const Eigen::VectorXd &q,
    const model::GraspObject &object, const Eigen::Isometry3d &objectPose, int active, double force,
    const ForceControlOptions &options = {});

} // namespace gw::sim
