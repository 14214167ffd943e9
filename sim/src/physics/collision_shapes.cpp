#include "physics/collision_shapes.h"

#include "physics/bullet_convert.h"

#include "model/kinematics/kinematic_model.h"
#include "model/kinematics/kinematics.h"

#include <LinearMath/btConvexHullComputer.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <mutex>
#include <tuple>

namespace gw::sim {

namespace {

/// The vertices of a hull and what its support queries need: each vertex's neighbours on the hull
/// and, for each of 6 x 8 x 8 cells of directions (the faces of a cube), the vertex farthest along
/// the cell's centre. Built once per mesh and shared, read-only, by every shape made from it.
struct HullGraph {
    static constexpr int kCells = 8;
    std::vector<btVector3> points;
    std::vector<int> offsets; ///< neighbours of point i: neighbours[offsets[i] .. offsets[i + 1])
    std::vector<int> neighbours;
    std::vector<int> start; ///< one vertex a cell; empty when the hull is flat or degenerate

    static int cellOf(const btVector3 &d)
    {
        const btVector3 a = d.absolute();
        const int axis = a.x() >= a.y() ? (a.x() >= a.z() ? 0 : 2) : (a.y() >= a.z() ? 1 : 2);
        const int u = (axis + 1) % 3, v = (axis + 2) % 3;
        auto bin = [&](int k) {
            const int b = static_cast<int>((d[k] / a[axis] + 1.0) * 0.5 * kCells);
            return std::clamp(b, 0, kCells - 1);
        };
        return ((2 * axis + (d[axis] < 0.0 ? 1 : 0)) * kCells + bin(u)) * kCells + bin(v);
    }

    int farthest(const btVector3 &d, bool onHullOnly) const
    {
        int best = 0;
        double most = -1e300;
        for (int p = 0; p < static_cast<int>(points.size()); ++p) {
            if (onHullOnly && offsets[p] == offsets[p + 1])
                continue;
            const double s = points[p].dot(d);
            if (s > most) {
                most = s;
                best = p;
            }
        }
        return best;
    }

    /// The vertex farthest along d: from its cell's vertex uphill along the hull's edges. On a convex
    /// polytope a vertex no neighbour of which is farther is the farthest of all.
    int support(const btVector3 &d) const
    {
        if (start.empty())
            return farthest(d, false);
        int at = start[static_cast<std::size_t>(cellOf(d))];
        double most = points[at].dot(d);
        for (;;) {
            int next = -1;
            for (int k = offsets[at]; k < offsets[at + 1]; ++k) {
                const double s = points[neighbours[k]].dot(d);
                if (s > most) {
                    most = s;
                    next = neighbours[k];
                }
            }
            if (next < 0)
                return at;
            at = next;
        }
    }
};

/// A convex hull that answers GJK's support queries by climbing its vertex graph (a dozen dot
/// products) instead of Bullet's pass over every vertex: on the SDH closing on the golf ball those
/// passes were a third of the validation's time. Its own shape type sends Bullet's non-virtual
/// support dispatch to the override.
class HullShape final : public btConvexHullShape {
public:
    explicit HullShape(std::shared_ptr<const HullGraph> graph)
        : m_graph(std::move(graph))
    {
        for (const btVector3 &p : m_graph->points)
            addPoint(p, false);
        recalcLocalAabb();
        m_shapeType = CUSTOM_POLYHEDRAL_SHAPE_TYPE;
    }

    btVector3 localGetSupportingVertexWithoutMargin(const btVector3 &dir) const override
    {
        if (m_graph->points.empty())
            return btVector3(0, 0, 0);
        const btVector3 d = dir * m_localScaling;
        if (!(d.length2() > 0.0) || !std::isfinite(d.length2()))
            return getScaledPoint(0);
        return getScaledPoint(m_graph->support(d));
    }

    const char *getName() const override { return "ClimbingHull"; }

private:
    std::shared_ptr<const HullGraph> m_graph;
};

/// The hull of points, kept to at most 256 vertices, with its graph.
/// A hull of many vertices (a scanned ball has thousands) costs every support query a pass over all
/// of them, and each of its contacts more work in the solver. Keep the vertices that are extreme along
/// 256 evenly spread directions: for a sphere that departs from the surface by 0.6 % of the radius
/// (0.13 mm on a golf ball).
std::shared_ptr<const HullGraph> hullGraph(const std::vector<Eigen::Vector3d> &input, std::size_t *hullVertices)
{
    std::vector<btVector3> points;
    points.reserve(input.size());
    for (const Eigen::Vector3d &p : input)
        points.emplace_back(p.x(), p.y(), p.z());
    auto graph = std::make_shared<HullGraph>();
    if (points.empty())
        return graph;
    btConvexHullComputer exact;
    exact.compute(&points[0].x(), sizeof(btVector3), static_cast<int>(points.size()), 0.0, 0.0);
    std::vector<btVector3> &hull = graph->points;
    for (int i = 0; i < exact.vertices.size(); ++i)
        hull.push_back(exact.vertices[i]);
    if (hullVertices)
        *hullVertices = hull.size();
    constexpr int kDirections = 256;
    if (static_cast<int>(hull.size()) > kDirections / 2) {
        std::vector<int> kept;
        const double golden = 3.14159265358979323846 * (3.0 - std::sqrt(5.0));
        for (int i = 0; i < kDirections; ++i) {
            const double z = 1.0 - 2.0 * (i + 0.5) / kDirections;
            const double r = std::sqrt(1.0 - z * z);
            const int best = graph->farthest(btVector3(r * std::cos(golden * i), r * std::sin(golden * i), z), false);
            if (std::find(kept.begin(), kept.end(), best) == kept.end())
                kept.push_back(best);
        }
        std::vector<btVector3> simple;
        for (int p : kept)
            simple.push_back(hull[static_cast<std::size_t>(p)]);
        hull = std::move(simple);
    }

    // The graph: the edges of the kept vertices' hull, each vertex's neighbours in a row.
    btConvexHullComputer edges;
    edges.compute(&hull[0].x(), sizeof(btVector3), static_cast<int>(hull.size()), 0.0, 0.0);
    const int n = static_cast<int>(hull.size());
    graph->offsets.assign(static_cast<std::size_t>(n) + 1, 0);
    if (edges.vertices.size() < 4 || edges.original_vertex_index.size() != edges.vertices.size())
        return graph; // flat or degenerate: support queries pass over every vertex
    std::vector<std::vector<int>> adjacent(static_cast<std::size_t>(n));
    for (int e = 0; e < edges.edges.size(); ++e) {
        const int from = edges.original_vertex_index[edges.edges[e].getSourceVertex()];
        const int to = edges.original_vertex_index[edges.edges[e].getTargetVertex()];
        adjacent[static_cast<std::size_t>(from)].push_back(to);
    }
    for (int i = 0; i < n; ++i) {
        graph->offsets[static_cast<std::size_t>(i)] = static_cast<int>(graph->neighbours.size());
        graph->neighbours.insert(graph->neighbours.end(), adjacent[i].begin(), adjacent[i].end());
    }
    graph->offsets[static_cast<std::size_t>(n)] = static_cast<int>(graph->neighbours.size());
    constexpr int k = HullGraph::kCells;
    graph->start.resize(6 * k * k);
    for (int face = 0; face < 6; ++face)
        for (int i = 0; i < k; ++i)
            for (int j = 0; j < k; ++j) {
                btVector3 d(0, 0, 0);
                const int axis = face / 2;
                d[axis] = face % 2 ? -1.0 : 1.0;
                d[(axis + 1) % 3] = -1.0 + (2.0 * i + 1.0) / k;
                d[(axis + 2) % 3] = -1.0 + (2.0 * j + 1.0) / k;
                graph->start[static_cast<std::size_t>((face * k + i) * k + j)] = graph->farthest(d, true);
            }
    return graph;
}

/// The hulls of a mesh geometry: one, or one per piece of a convex decomposition.
struct MeshHulls {
    std::vector<std::shared_ptr<const HullGraph>> parts;
    bool decomposition = false;
};

/// The vertices of each connected piece of a mesh (triangles that share vertices), scaled; pieces of
/// fewer than four vertices go with their neighbours into one last part.
std::vector<std::vector<Eigen::Vector3d>> meshParts(const model::TriangleMesh &mesh, const Eigen::Vector3d &scale)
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

// A mesh made of separate pieces (a convex decomposition, as V-HACD writes for the YCB mug) becomes
// one hull per piece; a single piece becomes its hull. It is a decomposition when its pieces are
// convex: nearly all their vertices lie on their hulls. The pieces of a CAD mesh (the SDH's fingers
// come in 55 to 68) are not, and are better served, and far faster, by one hull.
std::shared_ptr<const MeshHulls> computeMeshHulls(const model::TriangleMesh &mesh, const Eigen::Vector3d &scale)
{
    auto out = std::make_shared<MeshHulls>();
    const std::vector<std::vector<Eigen::Vector3d>> parts = meshParts(mesh, scale);
    std::size_t vertices = 0, onHulls = 0;
    for (const auto &part : parts) {
        std::size_t kept = 0;
        out->parts.push_back(hullGraph(part, &kept));
        vertices += part.size();
        onHulls += kept;
    }
    out->decomposition = parts.size() > 1 && onHulls >= 0.9 * vertices;
    if (!out->decomposition && parts.size() > 1) {
        std::vector<Eigen::Vector3d> all;
        for (const auto &part : parts)
            all.insert(all.end(), part.begin(), part.end());
        out->parts = { hullGraph(all, nullptr) };
    }
    return out;
}

/// A mesh's hulls, computed once for as long as the mesh lives: every validation and every worker
/// builds its world anew, and the hull of a scanned object's thousands of vertices was a sixth of
/// a validation's time.
std::shared_ptr<const MeshHulls> meshHulls(
    const std::shared_ptr<const model::TriangleMesh> &mesh, const Eigen::Vector3d &scale)
{
    struct Entry {
        std::weak_ptr<const model::TriangleMesh> mesh;
        std::shared_ptr<const MeshHulls> hulls;
    };
    using Key = std::tuple<const model::TriangleMesh *, double, double, double>;
    static std::mutex mutex;
    static std::map<Key, Entry> cache;
    const Key key{ mesh.get(), scale.x(), scale.y(), scale.z() };
    {
        std::lock_guard lock(mutex);
        const auto it = cache.find(key);
        if (it != cache.end() && !it->second.mesh.expired())
            return it->second.hulls;
    }
    std::shared_ptr<const MeshHulls> hulls = computeMeshHulls(*mesh, scale);
    std::lock_guard lock(mutex);
    std::erase_if(cache, [](const auto &e) { return e.second.mesh.expired(); });
    cache[key] = Entry{ mesh, hulls };
    return hulls;
}

} // namespace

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
            shape = std::make_unique<btBoxShape>(btVector3(g.boxSize.x() / 2, g.boxSize.y() / 2, g.boxSize.z() / 2));
            break;
        case model::Geometry::Kind::Cylinder:
            shape = std::make_unique<btCylinderShapeZ>(btVector3(g.radius, g.radius, g.length / 2));
            break;
        case model::Geometry::Kind::Sphere:
            shape = std::make_unique<btSphereShape>(g.radius);
            break;
        case model::Geometry::Kind::Mesh: {
            if (!g.mesh)
                continue;
            const std::shared_ptr<const MeshHulls> hulls = meshHulls(g.mesh, g.meshScale);
            if (!hulls->decomposition) {
                shape = std::make_unique<HullShape>(hulls->parts.front());
                break;
            }
            for (const auto &graph : hulls->parts) {
                auto hull = std::make_unique<HullShape>(graph);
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
                points.push_back(g.origin
                    * Eigen::Vector3d((c & 1 ? 0.5 : -0.5) * g.boxSize.x(), (c & 2 ? 0.5 : -0.5) * g.boxSize.y(),
                        (c & 4 ? 0.5 : -0.5) * g.boxSize.z()));
            break;
        case model::Geometry::Kind::Cylinder:
        case model::Geometry::Kind::Sphere:
            for (int i = 0; i < 32; ++i) {
                const double a = 2.0 * 3.14159265358979323846 * i / 32;
                for (double z : { -1.0, 0.0, 1.0 }) {
                    const double h = g.kind == model::Geometry::Kind::Sphere ? z * g.radius : z * g.length / 2;
                    const double r
                        = g.kind == model::Geometry::Kind::Sphere ? std::sqrt(1.0 - z * z) * g.radius : g.radius;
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

std::unique_ptr<btConvexHullShape> makeHull(const std::vector<Eigen::Vector3d> &points)
{
    return std::make_unique<HullShape>(hullGraph(points, nullptr));
}

} // namespace gw::sim
