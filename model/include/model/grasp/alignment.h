#pragma once

#include <Eigen/Geometry>

#include <span>

namespace gw::model {

/// The paper's grasp frame of a 3-contact fingertip grasp (§III.B.3): origin P1, X along P1P2, Y toward
/// the palm (the part of P1->palm orthogonal to X), Z = X x Y. Points in any one frame, metres. Throws
/// std::invalid_argument when P1 and P2 coincide or the palm lies on the line P1P2.
Eigen::Isometry3d graspFrame(const Eigen::Vector3d &p1, const Eigen::Vector3d &p2, const Eigen::Vector3d &palm);

/// The geometry centre C_h of a 3-contact grasp: eq. (1), cylindrical, 1/4 P1 + 1/4 P2 + 1/2 P3;
/// eq. (2), spherical, 1/3 (P1 + P2 + P3).
Eigen::Vector3d cylindricalCentre(const Eigen::Vector3d &p1, const Eigen::Vector3d &p2, const Eigen::Vector3d &p3);
Eigen::Vector3d sphericalCentre(const Eigen::Vector3d &p1, const Eigen::Vector3d &p2, const Eigen::Vector3d &p3);

/// The rigid transform T minimising sum |T p_i - q_i|^2 (Kabsch, with a proper rotation). Needs at
/// least one pair; with fewer than three non-collinear points the rotation keeps the best it can
/// determine. Throws std::invalid_argument "expected N, got M" when the counts differ.
Eigen::Isometry3d alignPoints(std::span<const Eigen::Vector3d> from, std::span<const Eigen::Vector3d> to);

enum class AlignmentKind { Cylindrical, Spherical };

/// Where the hand's base must go so that a 3-contact grasp meets an object: C_h on the object's centre;
/// for a cylindrical grasp also X along the object's longest principal axis (the sign nearer the
/// current X) with Y turned as little as possible, for a spherical one the orientation kept.
/// `base` is the hand's current base pose in the world; the contacts and the palm point are in the
/// world frame; `objectAxes` has the object's principal axes (world frame) as columns, longest first.
Eigen::Isometry3d alignHandBase(AlignmentKind kind, const Eigen::Isometry3d &base, const Eigen::Vector3d &p1,
    const Eigen::Vector3d &p2, const Eigen::Vector3d &p3, const Eigen::Vector3d &palm,
    const Eigen::Vector3d &objectCentre, const Eigen::Matrix3d &objectAxes);

} // namespace gw::model
