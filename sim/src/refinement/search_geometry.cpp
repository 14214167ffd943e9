// The search's geometry (refinement/grasp_search.cpp): the object's points, how far it reaches
// around an axis, and GraspIt!'s approach to contact along a placement's approach.
#include "refinement/search_geometry.h"

#include "physics/collision_shapes.h"

#include "model/bodies/hand.h"
#include "model/bodies/object.h"
#include "model/kinematics/kinematics.h"

#include <algorithm>
#include <cmath>

namespace gw::sim {

std::vector<Eigen::Vector3d> objectPoints(const model::GraspObject &object, const Eigen::Isometry3d &pose)
{
    const model::KinematicModel &m = *object.model;
    model::KinematicState state(m);
    state.base = pose;
    model::forwardKinematics(m, state, m.neutralConfiguration());
    std::vector<Eigen::Vector3d> out;
    for (std::size_t l = 0; l < m.links().size(); ++l)
        for (const Eigen::Vector3d &p : linkPoints(m.links()[l]))
            out.push_back(model::linkWorldPose(state, static_cast<int>(l)) * p);
    return out;
}

double reachAround(const std::vector<Eigen::Vector3d> &points, const Eigen::Vector3d &centre,
    const Eigen::Vector3d &axis, double halfWidth)
{
    double reach = 0.0;
    for (const Eigen::Vector3d &p : points) {
        const Eigen::Vector3d v = p - centre;
        const double along = v.dot(axis);
        if (std::abs(along) <= halfWidth)
            reach = std::max(reach, (v - along * axis).norm());
    }
    return reach;
}

/// How far the hand at `q`, placed at `placed`, must move along its approach `toward` (unit, toward
/// the object) for its palm (every link of no finger) to stand `clearance` from the object:
/// GraspIt!'s approach to contact, the fingers left to the closing (one that starts inside opens
/// back to the surface). Positive: forward, from where it stands; negative: back, from outside
/// the object's and the hand's bounds where the palm is inside. Both advance by conservative steps
/// (a translation moves every point of the hand by its length, so a step as long as the nearest
/// distance passes through nothing) and stop where the palm first comes within the clearance.
/// `objectReach` is the farthest any point of the object lies from `centre` (world frame). Empty
/// when moving forward the palm passes beside the object within twice that.
std::optional<double> moveToContact(const GraspGeometry &g, const Eigen::Isometry3d &placed, const Eigen::VectorXd &q,
    const Eigen::Vector3d &toward, const Eigen::Isometry3d &objectPose, const Eigen::Vector3d &centre,
    double objectReach, double clearance)
{
    const model::KinematicModel &m = *g.hand().model;
    model::KinematicState state(m);
    state.base = placed;
    model::forwardKinematics(m, state, q);
    auto palm = [&](std::size_t l) { return g.hasShape(static_cast<int>(l)) && g.fingerOf(static_cast<int>(l)) < 0; };
    auto nearest = [&](double along) {
        double d = 1e300;
        for (std::size_t l = 0; l < m.links().size(); ++l)
            if (palm(l))
                d = std::min(d,
                    g.distance(static_cast<int>(l),
                        Eigen::Translation3d(along * toward) * model::linkWorldPose(state, static_cast<int>(l)),
                        objectPose));
        return d;
    };
    double along = 0.0, limit = 2.0 * objectReach;
    if (nearest(0.0) < clearance) {
        // From where the palm's bounds and the object's, both about the centre, cannot meet.
        double handRadius = 0.0;
        for (std::size_t l = 0; l < m.links().size(); ++l)
            if (palm(l))
                for (const Eigen::Vector3d &p : linkPoints(m.links()[l]))
                    handRadius
                        = std::max(handRadius, (model::linkWorldPose(state, static_cast<int>(l)) * p - centre).norm());
        along = -(handRadius + objectReach + clearance);
        limit = 0.0;
        if (nearest(along) < clearance)
            return std::nullopt; // no geometry to go by (a palm without points)
    }
    for (int i = 0; i < 200 && along <= limit; ++i) {
        const double d = nearest(along);
        if (d <= clearance + 1e-4)
            return along;
        along += d - clearance;
    }
    return std::nullopt;
}

} // namespace gw::sim
