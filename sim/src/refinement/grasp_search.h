#pragma once

#include "sim/quality/force_optimization.h"
#include "sim/refinement/refinement.h"

#include "model/kinematics/kinematic_state.h"

namespace gw::sim {

/// Position refinement, force refinement and validation of one candidate: what refineGrasp does
/// when the candidate passes or no search is wanted.
RefinementResult refineCandidate(const GraspGeometry &geometry, const Eigen::Isometry3d &handBase,
    const Eigen::VectorXd &preshape, const Eigen::VectorXd &closed, const Eigen::Isometry3d &objectPose,
    const RefinementOptions &options, const RefinementProgress &progress);

/// How good a closing is for the searches: force closure first, then epsilon; short of closure,
/// more contacts are better. A hand that starts inside the object (deeper than a millimetre) is
/// penalised by how deep.
double closingScore(const ClosingResult &closing, const GraspQuality &quality);

/// The force refinement's problem for a grasp's contacts: the fingers' weights and limits, and the
/// object's weight in every direction of gravity the validation judges (or the one, for
/// GravityDirections::Down) as the wrenches to balance.
ForceProblem weightProblem(const model::Hand &hand, const model::GraspObject &object,
    const std::vector<FoundContact> &contacts, const Eigen::Isometry3d &objectPose, const RefinementOptions &options,
    double friction);

/// What the fingers' forces can hold, for ranking the search's candidates: 2 when forces within
/// the fingers' limits balance the object's weight in every direction the validation judges, 1 when
/// only with gravity along the first (the paper's lift), else 0.
double weightScore(const GraspGeometry &geometry, const std::vector<FoundContact> &contacts,
    const Eigen::Isometry3d &objectPose, const RefinementOptions &options, double friction);

/// The centroid of points (zero for none).
Eigen::Vector3d centroid(const std::vector<Eigen::Vector3d> &points);

/// The hand's approach at `state` (forward kinematics done, world frame): from the palm toward the
/// fingertips' centroid, or the base's z axis where they coincide.
Eigen::Vector3d approachDirection(const model::Hand &hand, const model::KinematicState &state);

/// Whole-hand force control of a refined grasp (RefinementOptions::wholeHand): the thumb pushes
/// with its refined force, at least minimumActiveForce; the verdict goes to r.wholeHand and r.log.
void runWholeHand(RefinementResult &r, const GraspGeometry &geometry, const Eigen::Isometry3d &objectPose,
    const RefinementOptions &options);

} // namespace gw::sim
