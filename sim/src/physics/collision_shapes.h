#pragma once

#include <btBulletCollisionCommon.h>

#include <Eigen/Geometry>

#include <memory>
#include <vector>

namespace gw::model {
class KinematicModel;
struct Link;
} // namespace gw::model

namespace gw::sim {

/// The collision margin of every link shape, metres: Bullet's contacts begin this far out.
inline constexpr double kShapeMargin = 0.0005;

/// Owns the Bullet shapes made for one body (Bullet's shapes do not own their children).
struct ShapeSet {
    std::vector<std::unique_ptr<btCollisionShape>> shapes;
    btCompoundShape *compound = nullptr; ///< the body's shape, one child per collision geometry
};

/// The collision shape of a link: boxes, cylinders (along z) and spheres as Bullet primitives,
/// meshes as the convex hull of their scaled vertices. Returns a set with compound == nullptr when
/// the link has no collision geometry.
ShapeSet makeLinkShape(const model::Link &link);

/// The shape of a whole model at its neutral configuration: every link's shape at its link pose,
/// expressed in `frame` (a frame of the model's root). compound == nullptr when no link has one.
ShapeSet makeModelShape(
    const model::KinematicModel &model, const Eigen::Isometry3d &frame = Eigen::Isometry3d::Identity());

/// Points of a link's collision geometry (visual where it has none), link frame: mesh vertices
/// (scaled), box corners, points around cylinders and spheres.
std::vector<Eigen::Vector3d> linkPoints(const model::Link &link);

/// The convex hull of points, kept to at most 256 vertices, whose support queries climb its edges.
std::unique_ptr<btConvexHullShape> makeHull(const std::vector<Eigen::Vector3d> &points);

} // namespace gw::sim
