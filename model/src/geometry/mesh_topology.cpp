#include "model/geometry/mesh.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

namespace gw::model {

namespace {

struct PositionHash {
    std::size_t operator()(const Eigen::Vector3f &p) const
    {
        std::size_t h = 0;
        for (int i = 0; i < 3; ++i)
            h = h * 1000003u ^ std::bit_cast<std::uint32_t>(p[i] + 0.0f); // +0.0f: -0 and 0 alike
        return h;
    }
};

std::uint64_t edgeKey(std::uint32_t from, std::uint32_t to)
{
    return (std::uint64_t(from) << 32) | to;
}

/// Vertex ids with copies of one position merged.
std::vector<std::uint32_t> weldedIds(const TriangleMesh &mesh)
{
    std::unordered_map<Eigen::Vector3f, std::uint32_t, PositionHash> ids;
    ids.reserve(mesh.positions.size());
    std::vector<std::uint32_t> id(mesh.positions.size());
    for (std::size_t i = 0; i < mesh.positions.size(); ++i)
        id[i] = ids.try_emplace(mesh.positions[i], std::uint32_t(i)).first->second;
    return id;
}

/// Whether the open edge from -> to is covered by open edges running the other way along it: the
/// other side of a T-junction splits it where this side does not.
bool coveredByOpposites(const TriangleMesh &mesh, std::pair<std::uint32_t, std::uint32_t> edge,
    const std::vector<std::pair<std::uint32_t, std::uint32_t>> &open, double tolerance)
{
    const Eigen::Vector3d p = mesh.positions[edge.first].cast<double>();
    const Eigen::Vector3d d = mesh.positions[edge.second].cast<double>() - p;
    const double length = d.norm();
    if (length <= tolerance)
        return true;
    const Eigen::Vector3d dir = d / length;
    auto offLine = [&](const Eigen::Vector3d &x) { return ((x - p) - (x - p).dot(dir) * dir).norm() > tolerance; };
    double covered = 0;
    for (const auto &[from, to] : open) {
        const Eigen::Vector3d a = mesh.positions[from].cast<double>(), b = mesh.positions[to].cast<double>();
        if ((b - a).dot(dir) >= 0 || offLine(a) || offLine(b))
            continue;
        const double ta = (a - p).dot(dir), tb = (b - p).dot(dir);
        covered += std::max(0.0, std::min(length, ta) - std::max(0.0, tb)); // ta > tb: it runs backwards
    }
    return covered >= length - tolerance;
}

} // namespace

bool isClosedOutward(const TriangleMesh &mesh)
{
    if (mesh.triangleCount() < 4)
        return false;
    const std::vector<std::uint32_t> id = weldedIds(mesh);
    std::unordered_map<std::uint64_t, std::uint32_t> edges; // directed edge -> triangles using it
    edges.reserve(3 * mesh.triangleCount());
    double volume = 0;
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
        const std::uint32_t v[3]
            = { id[mesh.indices[3 * t]], id[mesh.indices[3 * t + 1]], id[mesh.indices[3 * t + 2]] };
        if (v[0] == v[1] || v[1] == v[2] || v[2] == v[0])
            continue; // degenerate: bounds nothing
        for (int k = 0; k < 3; ++k)
            if (++edges[edgeKey(v[k], v[(k + 1) % 3])] > 1)
                return false; // two triangles run one edge the same way: not one consistent
                              // orientation
        const Eigen::Vector3d a = mesh.positions[v[0]].cast<double>(), b = mesh.positions[v[1]].cast<double>(),
                              c = mesh.positions[v[2]].cast<double>();
        volume += a.dot(b.cross(c)) / 6.0;
    }
    if (!(volume > 0))
        return false;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> open;
    for (const auto &entry : edges) {
        const auto from = std::uint32_t(entry.first >> 32), to = std::uint32_t(entry.first);
        if (!edges.contains(edgeKey(to, from)))
            open.emplace_back(from, to);
    }
    constexpr std::size_t kMaxOpenEdges = 4096; // checked pairwise; more than this is a mesh with holes
    if (open.size() > kMaxOpenEdges)
        return false;
    const auto [lo, hi] = mesh.bounds();
    const double tolerance = 1e-5 * double((hi - lo).norm());
    return std::all_of(
        open.begin(), open.end(), [&](const auto &edge) { return coveredByOpposites(mesh, edge, open, tolerance); });
}

} // namespace gw::model
