#pragma once
// What the hand's detection (hand.cpp) and its description file (hand_file.cpp) share.

#include "model/bodies/hand.h"

#include <vector>

namespace gw::model::detail {

/// The far end of a tip link: where the line from the link's origin through the centre of its
/// geometry leaves the geometry's bounds.
Eigen::Vector3d farEnd(const Link &link);
/// The joints' links from below `palm` down to `tip`, empty when `tip` is not below `palm`.
std::vector<int> chainBetween(const KinematicModel &m, int palm, int tip);
/// Pads face the middle of the hand: each finger's normal points from its contact toward the mean
/// of all contacts, at the neutral configuration.
void estimateNormals(Hand &hand);

} // namespace gw::model::detail
