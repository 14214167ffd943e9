#pragma once

// The inertia the simulation gives a body: a centre-of-mass frame with principal axes, and a link's
// inertia checked against what its geometry can hold (internal to sim/).

#include "model/kinematics/kinematic_model.h"

#include <Eigen/Geometry>

namespace gw::sim {

/// A link's centre-of-mass frame with principal axes, and the diagonal inertia in it. Links that
/// are nearly massless get a small mass so that the articulated solver stays well conditioned.
struct InertialFrame {
    Eigen::Isometry3d frame = Eigen::Isometry3d::Identity(); ///< in the link frame
    double mass = 0.0;
    Eigen::Vector3d inertia = Eigen::Vector3d::Zero();
};

/// The frame and diagonal inertia of `mass` with `inertia` (in `origin`'s axes) at `origin`.
InertialFrame principal(double mass, const Eigen::Isometry3d &origin, const Eigen::Matrix3d &inertia);

/// The link's inertial as the simulation takes it: the file's, unless no body within the link's
/// collision geometry could have it. Then that of a solid box of the geometry's bounds, at their
/// centre, with the file's mass. No body could have a centre of mass outside the bounds, an
/// inertia whose trace is above twice the mass times the squared distance of the geometry's
/// farthest point (a gram's fingertip given 1e-3 kg m^2 turns like a flywheel and pushes the object
/// long after it should stop), or one below a tenth of the solid box's (a phalanx's mass gathered
/// in a point: Bullet's solver no longer resolves its contact with an object a thousand times
/// heavier at the contact).
model::Inertial plausibleInertial(const model::Link &link);

} // namespace gw::sim
