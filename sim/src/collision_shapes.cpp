#include "collision_shapes.h"

#include "bullet_convert.h"

#include "model/kinematic_model.h"
#include "model/kinematics.h"

#include <algorithm>
#include <cstdint>
#include <cmath>

namespace gw::sim {

/// A hull of many vertices (a scanned ball has thousands) costs every support query of GJK a pass
/// over all of them. Keep the vertices that are extreme along 256 evenly spread directions: for a
/// sphere that departs from the surface by 0.6 % of the radius (0.13 mm on a golf ball).
static std::unique_ptr<btConvexHullShape> simplifiedHull(std::unique_ptr<btConvexHullShape> hull)
{
    constexpr int kDirections = 256;
    if (hull->getNumPoints() <= kDirections / 2)
        return hull;
    std::vector<int> kept;
    const double golden = 3.14159265358979323846 * (3.0 - std::sqrt(5.0));
    for (int i = 0; i < kDirections; ++i) {
        const double z = 1.0 - 2.0 * (i + 0.5) / kDirections;
        const double r = std::sqrt(1.0 - z * z);
        const btVector3 dir(r * std::cos(golden * i), r * std::sin(golden * i), z);
        int best = 0;
        double most = -1e300;
        for (int p = 0; p < hull->getNumPoints(); ++p) {
            const double s = hull->getUnscaledPoints()[p].dot(dir);
            if (s > most) {
                most = s;
                best = p;
            }
        }
        if (std::find(kept.begin(), kept.end(), best) == kept.end())
            kept.push_back(best);
    }
    auto simple = std::make_unique<btConvexHullShape>();
    for (int p : kept)
        simple->addPoint(hull->getUnscaledPoints()[p], false);
    simple->recalcLocalAabb();
    return simple;
}

/// The vertices of each connected piece of a mesh (triangles that share vertices), scaled; pieces of
/// fewer than four vertices go with their neighbours into one last part.
static std::vector<std::vector<Eigen::Vector3d>> meshParts(const model::TriangleMesh &mesh, const Eigen::Vector3d &scale)
{
    std::vector<std::uint32_t> parent(mesh.positions.size());
    for (std::uint32_t i = 0; i < parent.size(); ++i)
        parent[i] = i;
    auto find = [&](std::uint32_t i) {
        while (parent[i] != i)
            i = parent[i] = parent[parent[i]];
        return i;
    };
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3)
        for (int k = 1; k < 3; ++k)
            parent[find(mesh.indices[t + k])] = find(mesh.indices[t]);
    std::vector<int> partOf(mesh.positions.size(), -1);
    std::vector<std::vector<Eigen::Vector3d>> parts;
    for (std::uint32_t i = 0; i < parent.size(); ++i) {
        const std::uint32_t root = find(i);
        if (partOf[root] < 0) {
            partOf[root] = static_cast<int>(parts.size());
            parts.emplace_back();
        }
        parts[partOf[root]].push_back(mesh.positions[i].cast<double>().cwiseProduct(scale));
    }
    std::vector<std::vector<Eigen::Vector3d>> out;
    std::vector<Eigen::Vector3d> small;
    for (auto &p : parts) {
        if (p.size() >= 4)
            out.push_back(std::move(p));
        else
            small.insert(small.end(), p.begin(), p.end());
    }
    if (small.size() >= 4 || out.empty())
        out.push_back(std::move(small));
    if (out.size() > 512) // a visual mesh in many pieces: not a decomposition, one hull
        return { [&] {
            std::vector<Eigen::Vector3d> all;
            for (auto &p : out)
                all.insert(all.end(), p.begin(), p.end());
            return all;
        }() };
    return out;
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
            // A mesh made of separate pieces (a convex decomposition, as V-HACD writes for the YCB
            // mug) becomes one hull per piece; a single piece becomes its hull.
            // It is a decomposition when its pieces are convex: nearly all their vertices lie on their
            // hulls. The pieces of a CAD mesh (the SDH's fingers come in 55 to 68) are not, and are
            // better served, and far faster, by one hull.
            const std::vector<std::vector<Eigen::Vector3d>> parts = meshParts(*g.mesh, g.meshScale);
            std::vector<std::unique_ptr<btConvexHullShape>> hulls;
            std::size_t vertices = 0, onHulls = 0;
            for (const auto &part : parts) {
                std::size_t kept = 0;
                hulls.push_back(makeHull(part, &kept));
                vertices += part.size();
                onHulls += kept;
            }
            if (parts.size() == 1 || onHulls < 0.9 * vertices) {
                std::vector<Eigen::Vector3d> all;
                for (const auto &part : parts)
                    all.insert(all.end(), part.begin(), part.end());
                shape = parts.size() == 1 ? std::move(hulls.front()) : makeHull(all);
                break;
            }
            for (auto &hull : hulls) {
                hull->setMargin(kShapeMargin);
                compound->addChildShape(toBullet(g.origin), hull.get());
                set.shapes.push_back(std::move(hull));
            }
            continue;
        }
        }
        shape->setMargin(kShapeMargin);
        compound->addChildShape(toBullet(g.origin), shape.get());
        set.shapes.push_back(std::move(shape));
    }
    set.compound = compound.get();
    set.shapes.push_back(std::move(compound));
    return set;
}

ShapeSet makeModelShape(const model::KinematicModel &model, const Eigen::Isometry3d &frame)
{
    model::KinematicState state(model);
    model::forwardKinematics(model, state, model.neutralConfiguration());
    ShapeSet set;
    auto compound = std::make_unique<btCompoundShape>();
    for (std::size_t l = 0; l < model.links().size(); ++l) {
        ShapeSet part = makeLinkShape(model.links()[l]);
        if (!part.compound)
            continue;
        compound->addChildShape(toBullet(frame.inverse() * state.linkPoses[l]), part.compound);
        for (auto &s : part.shapes)
            set.shapes.push_back(std::move(s));
    }
    if (compound->getNumChildShapes() == 0)
        return set;
    set.compound = compound.get();
    set.shapes.push_back(std::move(compound));
    return set;
}

std::vector<Eigen::Vector3d> linkPoints(const model::Link &link)
{
    std::vector<Eigen::Vector3d> points;
    const auto &geometries = link.collisions.empty() ? link.visuals : link.collisions;
    for (const model::Geometry &g : geometries) {
        switch (g.kind) {
        case model::Geometry::Kind::Box:
            for (int c = 0; c < 8; ++c)
                points.push_back(g.origin * Eigen::Vector3d((c & 1 ? 0.5 : -0.5) * g.boxSize.x(),
                                                            (c & 2 ? 0.5 : -0.5) * g.boxSize.y(),
                                                            (c & 4 ? 0.5 : -0.5) * g.boxSize.z()));
            break;
        case model::Geometry::Kind::Cylinder:
        case model::Geometry::Kind::Sphere:
            for (int i = 0; i < 32; ++i) {
                const double a = 2.0 * 3.14159265358979323846 * i / 32;
                for (double z : { -1.0, 0.0, 1.0 }) {
                    const double h = g.kind == model::Geometry::Kind::Sphere ? z * g.radius : z * g.length / 2;
                    const double r = g.kind == model::Geometry::Kind::Sphere ? std::sqrt(1.0 - z * z) * g.radius : g.radius;
                    points.push_back(g.origin * Eigen::Vector3d(r * std::cos(a), r * std::sin(a), h));
                }
            }
            break;
        case model::Geometry::Kind::Mesh:
            if (g.mesh)
                for (const Eigen::Vector3f &p : g.mesh->positions)
                    points.push_back(g.origin * Eigen::Vector3d(p.cast<double>().cwiseProduct(g.meshScale)));
            break;
        }
    }
    return points;
}

std::unique_ptr<btConvexHullShape> makeHull(const std::vector<Eigen::Vector3d> &points, std::size_t *hullVertices)
{
    auto hull = std::make_unique<btConvexHullShape>();
    for (const Eigen::Vector3d &p : points)
        hull->addPoint(btVector3(p.x(), p.y(), p.z()), false);
    hull->recalcLocalAabb();
    hull->optimizeConvexHull();
    if (hullVertices)
        *hullVertices = static_cast<std::size_t>(hull->getNumPoints());
    return simplifiedHull(std::move(hull));
}

} // namespace gw::sim
