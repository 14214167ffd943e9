#pragma once

#include "sim/refinement.h"

namespace gw::sim {

/// Position refinement, force refinement and validation of one candidate: what refineGrasp does
/// when the candidate passes or no search is wanted.
RefinementResult refineCandidate(const GraspGeometry &geometry, const Eigen::Isometry3d &handBase,
    const Eigen::VectorXd &preshape, const Eigen::VectorXd &closed,
    const Eigen::Isometry3d &objectPose, const RefinementOptions &options,
    const RefinementProgress &progress);

} // namespace gw::sim
