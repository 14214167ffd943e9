#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <optional>
#include <vector>

namespace gw::model {

struct Hand;

/// A configuration in which the hand closes around a sphere: every fingertip on the sphere, the
/// thumb opposite the other fingers (a hand without a thumb: the fingertips around the centre), and
/// the palm clear of the sphere. The hand-aware templates of the refinement search are made from
/// these: the open hand around a sphere wider than the object, closing toward one narrower.
struct Enclosure {
    Eigen::VectorXd q;                                   ///< the configuration
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();    ///< the sphere's centre, hand base frame
    Eigen::Vector3d approach = Eigen::Vector3d::UnitZ(); ///< unit, from the palm toward the centre
    Eigen::Vector3d opposition
        = Eigen::Vector3d::UnitX(); ///< unit, normal to the approach: other fingers toward the thumb
    double residual = 0.0;          ///< root mean square of the fingertips' distances from the sphere, metres
};

/// The fingers whose tips oppose the others: the thumbs, or for a hand without one its first
/// finger when it has two; empty for a thumbless hand of three or more fingers.
std::vector<int> opposingFingers(const Hand &hand);

/// The fingers of a pinch: the opposing fingers and the `count` other fingers whose tips are
/// nearest theirs at the neutral configuration (all of them for a count beyond their number).
std::vector<int> pinchFingers(const Hand &hand, int count);

/// Solves for the enclosure of a sphere of `radius` metres by damped least squares over the
/// configuration (within the joint limits) and the centre, from `start`, staying near it where the
/// fingertips allow. `fingers` are the fingers on the sphere (all when empty); the others keep to
/// `start`. With `centre`, the sphere's centre is that point (hand base frame) and only the
/// configuration moves: how the closing target around the centre of an open enclosure is found.
Enclosure encloseSphere(const Hand &hand, double radius, const Eigen::VectorXd &start,
    const std::vector<int> &fingers = {}, const std::optional<Eigen::Vector3d> &centre = std::nullopt);

/// The same around a cylinder of `radius` whose axis runs along `axis` (hand base frame): every
/// fingertip `radius` from the axis, the thumb across it from the others: a power wrap. The
/// centre is then the point of the axis amid the fingertips. Without `centre` it is solved also from
/// the fingers curled 35 % and 60 % of the way to their upper limits, and the closest fit is kept:
/// from straight fingers the solver settles on every fingertip on one side of the cylinder.
Enclosure encloseCylinder(const Hand &hand, double radius, const Eigen::Vector3d &axis, const Eigen::VectorXd &start,
    const std::vector<int> &fingers = {}, const std::optional<Eigen::Vector3d> &centre = std::nullopt);

/// The direction across a hand's fingers at `q` (hand base frame): from knuckle to knuckle of the
/// two fingers (not thumbs) farthest apart, the axis of the cylinder the hand wraps. None for a
/// hand with fewer than two such fingers.
std::optional<Eigen::Vector3d> axisAcrossFingers(const Hand &hand, const Eigen::VectorXd &q);

} // namespace gw::model
