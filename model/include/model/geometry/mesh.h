#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <vector>

namespace gw::model {

/// A triangle mesh in metres, in the frame of the file it came from (after the file's own unit).
struct TriangleMesh {
    std::vector<Eigen::Vector3f> positions;
    std::vector<Eigen::Vector3f> normals; ///< one per position, unit length
    std::vector<std::uint32_t> indices;   ///< three per triangle

    std::size_t triangleCount() const { return indices.size() / 3; }
    /// Axis-aligned bounds {min, max}; both zero for an empty mesh.
    std::pair<Eigen::Vector3f, Eigen::Vector3f> bounds() const;
};

/// True when the mesh bounds a solid and its triangles face out of it, so that from outside only
/// front faces can ever be seen and back faces may be culled: no edge runs the same way in two
/// triangles, every edge is matched by edges running the other way (the split edges of a CAD
/// export's T-junctions count as matched), and the enclosed volume is positive. Copies of a position
/// (assimp splits vertices at normal and texture seams) count as one vertex.
bool isClosedOutward(const TriangleMesh &mesh);

/// Loads every mesh of a file (STL, OBJ, DAE with its unit, glTF/GLB, PLY, ...) through assimp into
/// one triangle mesh, node transforms applied. Throws LoadError naming the file on failure.
std::shared_ptr<const TriangleMesh> loadMesh(const std::filesystem::path &file);

} // namespace gw::model
