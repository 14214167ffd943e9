#pragma once

#include "model/bodies/hand.h"
#include "model/bodies/object.h"
#include "model/grasp/grasp.h"
#include "sim/refinement/refinement.h"

#include <Eigen/Geometry>

#include <stdexcept>

namespace gw::app {

/// A stored grasp that names a joint the hand does not actuate; the caller says where the grasp
/// came from (a file, an entry of a database).
class GraspInputError : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

/// What sim::refineGrasp starts from for a stored grasp.
struct RefinementInputs {
    Eigen::Isometry3d handBase = Eigen::Isometry3d::Identity(); ///< the grasp's wrist, object frame
    Eigen::VectorXd start;                                      ///< the configuration the fingers close from
    Eigen::VectorXd closed;                                     ///< the configuration they close toward
};

/// A refinement of a stored grasp: sim::refineGrasp's result and the friction it was judged with.
struct RefinedGrasp {
    sim::RefinementResult result;
    double friction = 0.0;
};

/// The inputs of a stored grasp (object frame: the object at the origin). The fingers close from
/// the hand's neutral configuration with the grasp's named preshape and its path's "preshape"
/// waypoint applied (its joints when it names neither), toward its path's "close" waypoint, else
/// toward the hand's "closed" preshape (its upper limits without one) in the joints that bring the
/// fingertips nearer the object's centroid. Throws GraspInputError for a joint the hand does not
/// actuate, std::invalid_argument for a preshape it does not have.
RefinementInputs refinementInputs(const model::Hand &hand, const model::GraspObject &object, const model::Grasp &grasp);

/// Refines and validates a stored grasp on its object (object frame) and, unless cancelled,
/// writes the result into it (sim::storeRefinement: wrist, joints, contacts and forces, quality,
/// validation, provenance "refined"; the hand's name when the grasp names none). Whole-hand force
/// control runs for a grasp of type "whole-hand". Each call builds its own geometry and physics
/// world, so calls on different threads are independent.
RefinedGrasp refineStoredGrasp(const model::Hand &hand, const model::GraspObject &object, model::Grasp &grasp,
    const sim::RefinementOptions &options, const sim::RefinementProgress &progress = {});

} // namespace gw::app
