#include "model/geometry/mesh.h"

#include "model/core/errors.h"
#include "model/core/limits.h"

#include <Eigen/Geometry>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

namespace gw::model {

std::pair<Eigen::Vector3f, Eigen::Vector3f> TriangleMesh::bounds() const
{
    if (positions.empty())
        return { Eigen::Vector3f::Zero(), Eigen::Vector3f::Zero() };
    Eigen::Vector3f lo = positions.front(), hi = positions.front();
    for (const auto &p : positions) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    return { lo, hi };
}

static void appendNode(const aiScene &scene, const aiNode &node, const aiMatrix4x4 &parent, TriangleMesh &out)
{
    const aiMatrix4x4 transform = parent * node.mTransformation;
    aiMatrix3x3 normalTransform(transform);
    normalTransform.Inverse().Transpose();
    for (unsigned m = 0; m < node.mNumMeshes; ++m) {
        const aiMesh &mesh = *scene.mMeshes[node.mMeshes[m]];
        if (!(mesh.mPrimitiveTypes & aiPrimitiveType_TRIANGLE))
            continue;
        const auto base = static_cast<std::uint32_t>(out.positions.size());
        for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
            const aiVector3D p = transform * mesh.mVertices[v];
            out.positions.emplace_back(p.x, p.y, p.z);
            aiVector3D n = mesh.mNormals ? normalTransform * mesh.mNormals[v] : aiVector3D(0, 0, 1);
            n.NormalizeSafe();
            out.normals.emplace_back(n.x, n.y, n.z);
        }
        for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
            const aiFace &face = mesh.mFaces[f];
            if (face.mNumIndices != 3)
                continue;
            for (unsigned k = 0; k < 3; ++k)
                out.indices.push_back(base + face.mIndices[k]);
        }
    }
    for (unsigned c = 0; c < node.mNumChildren; ++c)
        appendNode(scene, *node.mChildren[c], transform, out);
}

std::shared_ptr<const TriangleMesh> loadMesh(const std::filesystem::path &file)
{
    limits::checkRegularFile(file, limits::kMeshFileBytes); // a FIFO or a device would never end
    Assimp::Importer importer;
    // Keep the file's own up axis: URDF meshes are in the link frame as written (as ROS loads
    // them).
    importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
    const aiScene *scene = importer.ReadFile(file.string(),
        aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_GenSmoothNormals | aiProcess_SortByPType);
    if (!scene || !scene->mRootNode)
        throw LoadError(file.string(), std::string("cannot read the mesh: ") + importer.GetErrorString());
    auto mesh = std::make_shared<TriangleMesh>();
    appendNode(*scene, *scene->mRootNode, aiMatrix4x4(), *mesh);
    if (mesh->indices.empty())
        throw LoadError(file.string(), "the mesh has no triangles");
    if (mesh->positions.size() > limits::kMeshVertices)
        throw LoadError(file.string(),
            "the mesh has " + std::to_string(mesh->positions.size()) + " vertices, more than the "
                + std::to_string(limits::kMeshVertices) + " a mesh may have (docs/file-formats.md, Limits)");
    for (std::size_t v = 0; v < mesh->positions.size(); ++v)
        if (!mesh->positions[v].allFinite())
            throw LoadError(file.string(), "vertex " + std::to_string(v + 1) + " of the mesh is not finite");
    double area = 0.0;
    for (std::size_t t = 0; t + 2 < mesh->indices.size(); t += 3) {
        const Eigen::Vector3d a = mesh->positions[mesh->indices[t]].cast<double>();
        const Eigen::Vector3d b = mesh->positions[mesh->indices[t + 1]].cast<double>() - a;
        const Eigen::Vector3d c = mesh->positions[mesh->indices[t + 2]].cast<double>() - a;
        area += b.cross(c).norm();
    }
    if (!(area > 0.0))
        throw LoadError(file.string(), "the mesh's triangles have no area (every one is degenerate)");
    return mesh;
}

} // namespace gw::model
