#pragma once

#include "model/grasp/grasp.h"
#include "sim/physics/force_control.h"
#include "sim/physics/grasp_closing.h"
#include "sim/quality/force_optimization.h"
#include "sim/quality/grasp_quality.h"
#include "sim/validation/validation.h"

#include <Eigen/Geometry>

#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace gw::sim {

/// The refinement manager's settings (paper SIII.C).
struct RefinementOptions {
    int coneEdges = 8;              ///< k of the linearised friction cones (quality and forces)
    std::optional<double> friction; ///< default: the object's surface friction
    /// Soft fingers: the radius of the patch a pad presses into the object, metres. Quality, force
    /// refinement and validation all give each contact torsional friction 3 pi / 16 mu a about its
    /// normal (torsionalFriction()); 0 makes them point contacts with friction.
    double padRadius = 0.005;
    int maxIterations = 30;                    ///< position refinement: pattern-search moves at most
    double translationStep = 0.004;            ///< metres, first step of the wrist and palm offset
    double rotationStep = 0.06;                ///< radians, first step of the wrist about the object
    double jointStep = 0.08;                   ///< radians or metres, first step of the spread joints
    double minimumStep = 0.125;                ///< stop when steps have shrunk to this fraction
    double maxForceAngle = 1.5707963267948966; ///< force refinement: radians from the normal
    ClosingOptions closing;
    bool validate = true;
    ValidationOptions validation;
    /// A whole-hand grasp (paper SIII.C.2): after force refinement the thumb pushes by force
    /// control with its refined force (at least `minimumActiveForce`), the fingers and palm hold.
    bool wholeHand = false;
    double minimumActiveForce = 1.0; ///< newtons
    ForceControlOptions wholeHandControl;
    /// When the grasp fails validation, try others until one passes (SearchOptions).
    bool search = true;
    int searchJobs = 2;         ///< worker threads, each candidate with its own physics world
    int searchBatch = 4;        ///< candidates validated together: the result does not depend on jobs
    int searchValidations = 32; ///< candidates validated at most (those not simulated do not count)
    int searchIterations = 10;  ///< pattern-search moves of each candidate's position refinement
    /// Metres: a grasp whose refined contacts reach deeper into the object is not validated
    /// (RefinementResult::notValidated). The search's candidates: 2 mm, and they do not count
    /// against searchValidations.
    double maxPenetration = std::numeric_limits<double>::infinity();
};

/// One grasp the search refined and validated.
struct SearchAttempt {
    std::string what; ///< how it was made from the grasp given: "as given", "palm 3 mm back", ...
    bool passed = false;
    std::string reason; ///< why it failed validation
    int contacts = 0;
    bool forceClosure = false;
    double epsilon = 0.0;     ///< L1, after its position refinement
    double translation = 0.0; ///< metres, the validation's largest drift
};

/// What refinement did: before and after, the grasp it ends with, the forces and the validation.
struct RefinementResult {
    bool cancelled = false;
    GraspQuality before;
    GraspQuality after;
    int contactsBefore = 0;
    Eigen::Isometry3d handBase = Eigen::Isometry3d::Identity(); ///< refined, world frame
    Eigen::VectorXd preshape;                                   ///< refined start of the closing
    Eigen::VectorXd closed;                                     ///< what the closing moved toward
    Eigen::VectorXd q;                                          ///< closed onto the object
    std::vector<FoundContact> contacts;                         ///< world frame
    ForceSolution forces;                                       ///< per contact, on the object, world frame
    std::optional<ValidationResult> validation;
    std::string notValidated;                    ///< why validation was skipped (RefinementOptions::maxPenetration)
    std::optional<ForceControlResult> wholeHand; ///< with RefinementOptions::wholeHand
    int evaluations = 0;                         ///< closings tried
    std::vector<SearchAttempt> attempts;         ///< the search's validations in order, the grasp given first
    int chosen = 0;                              ///< which attempt this result is
    std::vector<std::string> log;                ///< one line per stage, for people
};

/// Reports progress (0..1) and the stage; returning false cancels.
using RefinementProgress = std::function<bool(double, const std::string &)>;

/// Position refinement, force refinement and validation of a grasp; when the result fails
/// validation (and RefinementOptions::search), a search over other grasps near it -- palm offsets
/// along the approach (the paper's 3 mm revision), rolls about the approach, tilts of the approach,
/// the spread joints, and approaches along the object's principal axes -- closed and scored by
/// epsilon, the best refined and validated a batch at a time in worker threads, until one passes.
/// The passing grasp with the largest epsilon (then the least drift) is returned; when none
/// passes, the grasp given. Deterministic: the same for any number of jobs and whatever the calling
/// thread did before (each grasp refines on a thread of its own: the solvers keep state per thread).
///
/// For each grasp, with `geometry`'s object fixed at `objectPose`: the fingers close from `preshape` toward `closed`
/// until they touch; then a pattern search over small wrist moves (translations, the palm offset along the approach,
/// rotations about the object's centre) and the spread joints (those the closing does not move) re-closes and keeps
/// what reaches force closure and raises epsilon, halving its steps when nothing helps. Forces
/// balance the object's weight (paper eq. 3-6) and the validation lifts and shakes it.
RefinementResult refineGrasp(const GraspGeometry &geometry, const Eigen::Isometry3d &handBase,
    const Eigen::VectorXd &preshape, const Eigen::VectorXd &closed, const Eigen::Isometry3d &objectPose,
    const RefinementOptions &options = {}, const RefinementProgress &progress = {});

/// Where to close toward from `start`: `closed` in every coordinate that brings the fingertips
/// nearer to `objectCentre` (world frame), `start` in the others (spread joints such as the SDH's
/// knuckle, which turn the fingers about the palm but do not close them).
Eigen::VectorXd closingTarget(const model::Hand &hand, const Eigen::Isometry3d &handBase, const Eigen::VectorXd &start,
    const Eigen::VectorXd &closed, const Eigen::Vector3d &objectCentre);

/// The contacts of a closing as quality contacts.
std::vector<Contact> qualityContacts(const std::vector<FoundContact> &contacts);

/// The record a grasp keeps of a quality evaluation with this friction and cone.
model::GraspQualityRecord qualityRecord(const GraspQuality &quality, double friction, int coneEdges);

/// Writes a refinement into a grasp: wrist and contacts in the object frame, joints by name, the
/// forces, the quality and validation records; provenance "refined".
void storeRefinement(const RefinementResult &result, const model::Hand &hand, const Eigen::Isometry3d &objectPose,
    const RefinementOptions &options, double friction, model::Grasp &grasp);

/// Moves each finger's contact `distance` metres out of the object along its normal by
/// differential inverse kinematics on that finger's joints (how a grasp is "opened by 2 cm").
Eigen::VectorXd openedGrasp(const model::Hand &hand, const Eigen::Isometry3d &handBase, const Eigen::VectorXd &q,
    const std::vector<FoundContact> &contacts, double distance);

} // namespace gw::sim
