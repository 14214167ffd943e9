#pragma once
// The search's geometry (refinement/grasp_search.cpp): the object's points, how far it reaches
// around an axis, and GraspIt!'s approach to contact along a placement's approach.

#include "sim/physics/grasp_closing.h"

#include <Eigen/Geometry>

#include <optional>
#include <vector>

namespace gw::sim {

/// The points of the object's collision geometry (its links at their neutral poses), world frame.
std::vector<Eigen::Vector3d> objectPoints(const model::GraspObject &object, const Eigen::Isometry3d &pose);

/// How far the object reaches from the line through `centre` along `axis` within `halfWidth` of
/// the centre along it: the radius a wrap as wide as the hand closes on (the bundled barbell's 8 mm
/// shaft, not its 30 mm weights). 0 when no point is there.
double reachAround(const std::vector<Eigen::Vector3d> &points, const Eigen::Vector3d &centre,
    const Eigen::Vector3d &axis, double halfWidth);

/// How far the hand at `q`, placed at `placed`, must move along its approach `toward` (unit) for
/// its palm (every link of no finger) to stand `clearance` from the object, by conservative steps;
/// negative: back, where it stands inside. `objectReach` is the farthest any point of the object
/// lies from `centre`. Empty when the palm passes beside the object (search_geometry.cpp).
std::optional<double> moveToContact(const GraspGeometry &g, const Eigen::Isometry3d &placed, const Eigen::VectorXd &q,
    const Eigen::Vector3d &toward, const Eigen::Isometry3d &objectPose, const Eigen::Vector3d &centre,
    double objectReach, double clearance);

} // namespace gw::sim
