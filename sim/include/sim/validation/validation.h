#pragma once

#include "model/grasp/grasp.h"
#include "sim/physics/grasp_closing.h"

#include <Eigen/Geometry>

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace gw::model {
struct GraspObject;
struct Hand;
} // namespace gw::model

namespace gw::sim {

/// Which ways gravity pulls in a validation.
enum class GravityDirections {
    /// The standard: gravity along each of the object's six axes in turn (-z, +z, +x, -x, +y, -y),
    /// each in its own physics world, as a robot that turns the grasp meets it. The shake runs in
    /// the first (-z, the paper's lift).
    Six,
    /// The paper's single lift: `gravity` alone, then the shake.
    Down,
};

/// How a grasp is validated. The simulation runs in the hand's frame: the hand stays put and
/// lifting and shaking appear as a change of the gravity the object feels (g minus the hand's
/// acceleration), which for a hand that translates is the same physics.
struct ValidationOptions {
    double step = 1e-3;             ///< seconds (1 kHz)
    double settle = 0.3;            ///< seconds of squeezing without gravity, the object resting in the fingers
    double lift = 0.3;              ///< seconds over which gravity comes in: the lift
    double hold = 1.0;              ///< seconds holding under the full weight (each direction)
    double shakeAcceleration = 3.0; ///< peak acceleration of the shake, m/s^2
    double shakeFrequency = 2.0;    ///< Hz
    double shakeDuration = 0.5;     ///< seconds of shaking along each of x, y and z in turn
    /// A joint pushes a contact (is torque controlled) when it moves the contact into the object at
    /// least this fraction as fast as the finger's strongest joint does; the others hold position.
    double pushingJoint = 0.2;
    double padStiffness = 0.0; ///< N/m of the fingers' pads (0: rigid)
    /// N/m at each contact of the fingers' impedance once the squeeze has settled: the pushing
    /// joints keep their torque and gain a spring toward where they settled, so that a finger
    /// resists being pushed away (0: pure torque control, the fingers follow the object anywhere).
    double fingerStiffness = 2000.0;
    double torsion = 0.0; ///< soft-finger torsion of the hand's contacts, metres (SimulationOptions::torsionalFriction)
    /// A contact that carries on average more than this many times what the hand presses with (its
    /// fingers' maximum forces summed) and the object's weight together fails the run: no finger
    /// pushes so hard, so the physics is pushing apart links that overlap the object, and the object
    /// is wedged between them, not held (0: no check).
    double wedgedForce = 10.0;
    double translationTolerance = 0.01;             ///< metres
    double rotationTolerance = 0.17453292519943295; ///< radians (10 degrees)
    bool stopAtFailure = false;                     ///< end the run when the verdict has fallen (a search's candidates)
    double sampleInterval = 0.05;                   ///< seconds between the drift samples kept (every step is checked)
    /// World frame. With GravityDirections::Down the direction and size of gravity; with Six, its
    /// size alone.
    Eigen::Vector3d gravity{ 0.0, 0.0, -9.81 };
    GravityDirections directions = GravityDirections::Six;
    /// The axes (columns, world frame) along which the six directions pull; empty: the object's own
    /// axes at the pose it is validated at. A study sets the nominal object's, so that gravity stays
    /// where it was while the object is turned.
    std::optional<Eigen::Matrix3d> gravityFrame;
    /// Worker threads for the directions, each with its own physics world. With stopAtFailure the
    /// directions run one after another, and the first that fails ends the validation.
    int jobs = 2;
};

/// One direction of gravity a validation runs in: its name ("-z", "+x", ..., "down"), the gravity
/// (world frame, m/s^2) and whether the shake follows the hold.
struct GravityDirection {
    std::string name;
    Eigen::Vector3d gravity = Eigen::Vector3d::Zero();
    bool shake = false;
};

/// The directions a validation with these options runs in, for an object at `objectPose`.
std::vector<GravityDirection> gravityDirections(const ValidationOptions &options, const Eigen::Isometry3d &objectPose);

/// One contact of the grasp as the validation saw it.
struct ContactTrace {
    int finger = -1; ///< as in FoundContact: -1 the palm
    int link = -1;
    double commandedForce = 0.0; ///< newtons: what the finger's motor was limited to press with
    struct Sample {
        double time = 0.0;        ///< seconds
        double normalForce = 0.0; ///< newtons the physics reports through this contact
        double slip = 0.0;        ///< metres the link's contact point moved over the object since settling
    };
    std::vector<Sample> samples; ///< one per drift sample
    double meanForce = 0.0;      ///< newtons, over the steps from settling to the end (or the drop)
    double maxSlip = 0.0;        ///< metres
    /// When the contact was lost for good (no touch for 20 ms from then on), seconds; empty when
    /// it held to the end.
    std::optional<double> lostAt;
};

/// A phase of the validation: settle, lift, hold, shake x, shake y, shake z.
struct ValidationPhase {
    std::string name;
    double start = 0.0, end = 0.0; ///< seconds
    double maxTranslation = 0.0;   ///< metres, within the phase
    double maxRotation = 0.0;      ///< radians
    bool reached = false;          ///< the run got into this phase
};

/// One frame of the run for a replay: the hand's joints and the object's pose in the hand (the
/// hand base's frame), every drift sample.
struct ValidationFrame {
    double time = 0.0;
    Eigen::VectorXd q;
    Eigen::Isometry3d object = Eigen::Isometry3d::Identity(); ///< world frame (the hand stays put)
};

/// The run in one direction of gravity.
struct ValidationRun {
    std::string direction; ///< GravityDirection::name
    Eigen::Vector3d gravity = Eigen::Vector3d::Zero();
    bool passed = false;
    std::string reason;          ///< why it failed
    double maxTranslation = 0.0; ///< metres, of the object relative to the hand
    double maxRotation = 0.0;    ///< radians
    std::vector<model::DriftSample> drift;
    std::vector<ContactTrace> contacts; ///< one per contact given, in that order
    std::vector<ValidationPhase> phases;
    std::vector<ValidationFrame> frames; ///< at the drift samples, the first at the start
    std::string failedPhase;             ///< the phase in which the verdict fell, empty when passed
    Eigen::VectorXd squeezed;            ///< the hand's joints when the squeeze had settled
    double simulatedSeconds = 0.0;
    int steps = 0;
};

/// A validation: the verdict over every direction, and each direction's run. The fields it shares
/// with ValidationRun are the shown run's (the first direction that failed, else the first),
/// except the verdict (passed, reason: which direction failed and why; the largest drift over all
/// directions) and the cost (simulated seconds and steps over all directions).
struct ValidationResult : ValidationRun {
    std::vector<ValidationRun> directions; ///< in the order of gravityDirections; those that ran
    int shown = 0;                         ///< which of `directions` the shared fields are
    bool cancelled = false;
};

/// Total simulated time of a validation with these options.
double validationDuration(const ValidationOptions &options);

/// Holds the grasp `q` (hand base `handBase`, object at `objectPose`, world frame) in a Bullet
/// simulation: each finger in contact presses its contact with the force `forces[i]` (newtons, on
/// the object, world frame: force refinement's answer) under torque control, tau = J^T f, on the
/// joints that move the contact into the object; its other joints and every other finger hold
/// position. The object is held still while the fingers squeeze (settle), then let go as gravity
/// comes in (lift); then hold and shake, and measure the object's drift from its pose in the hand
/// at the end of settling. `progress` (0..1) may return false to cancel.
ValidationResult validateGrasp(const model::Hand &hand, const Eigen::Isometry3d &handBase, const Eigen::VectorXd &q,
    const std::vector<FoundContact> &contacts, const std::vector<Eigen::Vector3d> &forces,
    const model::GraspObject &object, const Eigen::Isometry3d &objectPose, const ValidationOptions &options = {},
    const std::function<bool(double)> &progress = {});

/// The same with normal forces alone (newtons, one per contact): f = n F.
ValidationResult validateGrasp(const model::Hand &hand, const Eigen::Isometry3d &handBase, const Eigen::VectorXd &q,
    const std::vector<FoundContact> &contacts, const std::vector<double> &normalForces,
    const model::GraspObject &object, const Eigen::Isometry3d &objectPose, const ValidationOptions &options = {},
    const std::function<bool(double)> &progress = {});

/// The record a grasp keeps of a validation.
model::ValidationRecord validationRecord(const ValidationResult &result, const ValidationOptions &options);

} // namespace gw::sim
