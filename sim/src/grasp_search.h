#pragma once

#include "sim/refinement.h"

namespace gw::sim {

/// Position refinement, force refinement and validation of one candidate: what refineGrasp does
/// when the candidate passes or no search is wanted.
RefinementResult refineCandidate(const GraspGeometry &geometry, const Eigen::Isometry3d &handBase,
    const Eigen::VectorXd &preshape, const Eigen::VectorXd &closed,
    const Eigen::Isometry3d &objectPose, const RefinementOptions &options,
    const RefinementProgress &progress);

/// Whole-hand force control of a refined grasp (RefinementOptions::wholeHand): the thumb pushes
/// with its refined force, at least minimumActiveForce; the verdict goes to r.wholeHand and r.log.
void runWholeHand(RefinementResult &r, const GraspGeometry &geometry, const Eigen::Isometry3d &objectPose,
    const RefinementOptions &options);

} // namespace gw::sim
