#include "collision_shapes.h"

#include "model/kinematic_model.h"

namespace gw::sim {

static btTransform toBullet(const Eigen::Isometry3d &pose)
{
    const Eigen::Matrix3d r = pose.linear();
    const Eigen::Vector3d t = pose.translation();
    return btTransform(btMatrix3x3(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0),
                           r(2, 1), r(2, 2)),
        btVector3(t.x(), t.y(), t.z()));
}

ShapeSet makeLinkShape(const model::Link &link)
{
    ShapeSet set;
    const auto &geometries = link.collisions.empty() ? link.visuals : link.collisions;
    if (geometries.empty())
        return set;
    auto compound = std::make_unique<btCompoundShape>();
    for (const model::Geometry &g : geometries) {
        std::unique_ptr<btCollisionShape> shape;
        switch (g.kind) {
        case model::Geometry::Kind::Box:
            shape = std::make_unique<btBoxShape>(
                btVector3(g.boxSize.x() / 2, g.boxSize.y() / 2, g.boxSize.z() / 2));
            break;
        case model::Geometry::Kind::Cylinder:
            shape = std::make_unique<btCylinderShapeZ>(btVector3(g.radius, g.radius, g.length / 2));
            break;
        case model::Geometry::Kind::Sphere:
            shape = std::make_unique<btSphereShape>(g.radius);
            break;
        case model::Geometry::Kind::Mesh: {
            auto hull = std::make_unique<btConvexHullShape>();
            for (const Eigen::Vector3f &p : g.mesh->positions)
                hull->addPoint(btVector3(p.x() * g.meshScale.x(), p.y() * g.meshScale.y(),
                                   p.z() * g.meshScale.z()),
                    false);
            hull->recalcLocalAabb();
            hull->optimizeConvexHull();
            shape = std::move(hull);
            break;
        }
        }
        shape->setMargin(0.0005);
        compound->addChildShape(toBullet(g.origin), shape.get());
        set.shapes.push_back(std::move(shape));
    }
    set.compound = compound.get();
    set.shapes.push_back(std::move(compound));
    return set;
}

} // namespace gw::sim
