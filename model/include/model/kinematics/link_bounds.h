#pragma once

#include <Eigen/Geometry>

namespace gw::model {

struct Link;

/// Extends `box` by the bounds of a link's visual geometry in the link frame; false when the link
/// has none.
bool visualBounds(const Link &link, Eigen::AlignedBox3d &box);

} // namespace gw::model
