#pragma once

#include "scene/scene_view.h"

#include <Eigen/Geometry>

#include <osg/Group>

#include <utility>
#include <vector>

namespace gw::scene {

/// Spheres for draggable handles, drawn over everything; `highlighted` (-1: none) in a brighter colour.
osg::ref_ptr<osg::Node> makeHandles(const std::vector<Eigen::Vector3d> &positions, double radius, int highlighted);
/// Contact points with normal lines of `length` metres.
osg::ref_ptr<osg::Node> makeContacts(const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> &contacts,
                                     double length);
/// Contact forces as arrows ending at their contacts (`metresPerNewton` long per newton) over
/// translucent friction cones (half-angle atan(`friction`), `coneHeight` metres tall).
osg::ref_ptr<osg::Node> makeForces(const std::vector<ForceArrow> &forces, double metresPerNewton, double friction,
                                   double coneHeight);
/// Coordinate frames as red, green and blue axes of `length` metres.
osg::ref_ptr<osg::Node> makeFrames(const std::vector<Eigen::Isometry3d> &frames, double length);

} // namespace gw::scene
