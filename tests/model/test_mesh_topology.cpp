// Which meshes may be drawn with back faces culled: closed, consistently oriented, facing out.
#include "model/geometry/mesh.h"

#include <gtest/gtest.h>

#include <filesystem>

using namespace gw::model;
namespace fs = std::filesystem;

namespace {

/// The unit cube, each face two triangles counter-clockwise seen from outside.
TriangleMesh cube()
{
    TriangleMesh m;
    for (int i = 0; i < 8; ++i) {
        const float x = (i == 1 || i == 2 || i == 5 || i == 6), y = (i == 2 || i == 3 || i == 6 || i == 7), z = i >= 4;
        m.positions.emplace_back(x, y, z);
        m.normals.push_back(Eigen::Vector3f(x - 0.5f, y - 0.5f, z - 0.5f).normalized());
    }
    m.indices = { 0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4, 3, 7, 6, 3, 6, 2, 0, 4, 7, 0, 7, 3, 1, 2, 6, 1,
        6, 5 };
    return m;
}

void removeTriangle(TriangleMesh &m, std::size_t t)
{
    m.indices.erase(m.indices.begin() + long(3 * t), m.indices.begin() + long(3 * t + 3));
}

TEST(MeshTopology, ClosedOutwardCube)
{
    EXPECT_TRUE(isClosedOutward(cube()));
}

TEST(MeshTopology, InsideOutCubeIsNot)
{
    TriangleMesh m = cube();
    for (std::size_t t = 0; t < m.triangleCount(); ++t)
        std::swap(m.indices[3 * t + 1], m.indices[3 * t + 2]);
    EXPECT_FALSE(isClosedOutward(m));
}

TEST(MeshTopology, OneFlippedTriangleIsNot)
{
    TriangleMesh m = cube();
    std::swap(m.indices[7], m.indices[8]); // the top's first triangle
    EXPECT_FALSE(isClosedOutward(m));
}

TEST(MeshTopology, AHoleIsNot)
{
    TriangleMesh m = cube();
    removeTriangle(m, 3);
    EXPECT_FALSE(isClosedOutward(m));
}

TEST(MeshTopology, AnOpenTubeIsNot)
{
    // Without top and bottom the missing caps' areas cancel: only the open edges tell.
    TriangleMesh m = cube();
    removeTriangle(m, 3);
    removeTriangle(m, 2);
    removeTriangle(m, 1);
    removeTriangle(m, 0);
    EXPECT_FALSE(isClosedOutward(m));
}

TEST(MeshTopology, SeamCopiesOfAVertexAreOneVertex)
{
    // As assimp loads a cube with a normal per face: every face has its own four vertices.
    const TriangleMesh shared = cube();
    TriangleMesh m;
    for (std::size_t t = 0; t < shared.triangleCount(); ++t)
        for (int k = 0; k < 3; ++k) {
            m.positions.push_back(shared.positions[shared.indices[3 * t + k]]);
            m.normals.push_back(shared.normals[shared.indices[3 * t + k]]);
            m.indices.push_back(std::uint32_t(m.indices.size()));
        }
    EXPECT_TRUE(isClosedOutward(m));
}

TEST(MeshTopology, TJunctionsOfACadExportStillClose)
{
    // The top is split at the middle of its front edge; the front face is not.
    TriangleMesh m = cube();
    m.positions.emplace_back(0.5f, 0.0f, 1.0f); // vertex 8
    m.normals.emplace_back(0.0f, -1.0f, 0.0f);
    removeTriangle(m, 3);
    removeTriangle(m, 2);
    m.indices.insert(m.indices.end(), { 4, 8, 7, 8, 5, 6, 8, 6, 7 });
    EXPECT_TRUE(isClosedOutward(m));
    // ... and a gap where the split vertex sits off the edge is a hole.
    m.positions[8].y() = 0.01f;
    EXPECT_FALSE(isClosedOutward(m));
}

TEST(MeshTopology, RealHandAndObjectMeshes)
{
    const fs::path data = GW_SHARED_DATA;
    const fs::path allegro = data / "hands/allegro_hand/allegro_hand_description/meshes";
    if (!fs::exists(allegro))
        GTEST_SKIP() << "no shared data at " << data;
    int meshes = 0;
    for (const auto &entry : fs::directory_iterator(allegro)) {
        EXPECT_TRUE(isClosedOutward(*loadMesh(entry.path()))) << entry.path().filename();
        ++meshes;
    }
    EXPECT_EQ(meshes, 13);
    // The YCB scan, with its vertices split at texture seams.
    EXPECT_TRUE(isClosedOutward(*loadMesh(data / "objects/tomato_soup_can_ycb005/textured_simple_reoriented.obj")));
}

} // namespace
