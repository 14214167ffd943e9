#pragma once

#include "scene/scene_view.h"

#include <Eigen/Geometry>

#include <osg/Geode>
#include <osg/Group>
#include <osg/MatrixTransform>

#include <utility>
#include <vector>

namespace gw::scene {

/// Spheres for draggable handles, drawn over everything, the highlighted one brighter. Built once
/// for a count and a radius: a drag only moves them, with no new geometry to tessellate and upload.
class Handles {
public:
    Handles(std::size_t count, double radius);
    osg::Node *node() const { return m_group.get(); }
    std::size_t count() const { return m_at.size(); }
    double radius() const { return m_radius; }
    /// Moves handle i to positions[i] (positions.size() == count()); `highlighted` -1 for none.
    void place(const std::vector<Eigen::Vector3d> &positions, int highlighted);

private:
    osg::ref_ptr<osg::Group> m_group;
    osg::ref_ptr<osg::Geode> m_normal, m_bright;
    std::vector<osg::ref_ptr<osg::MatrixTransform>> m_at;
    double m_radius;
};
/// Contact points with normal lines of `length` metres.
osg::ref_ptr<osg::Node> makeContacts(
    const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> &contacts, double length);
/// Contact forces as arrows ending at their contacts (`metresPerNewton` long per newton) over
/// translucent friction cones (half-angle atan(`friction`), `coneHeight` metres tall).
osg::ref_ptr<osg::Node> makeForces(
    const std::vector<ForceArrow> &forces, double metresPerNewton, double friction, double coneHeight);
/// Coordinate frames as red, green and blue axes of `length` metres.
osg::ref_ptr<osg::Node> makeFrames(const std::vector<Eigen::Isometry3d> &frames, double length);

} // namespace gw::scene
