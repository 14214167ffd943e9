// Meshes as real URDFs use them: PLY, a very large STL, '/' in link names, a package path that wins.
#include "model/bodies/object.h"
#include "model/io/urdf_import.h"

#include "scratch.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <numbers>

#include <unistd.h>

using namespace gw::model;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string &name)
{
    return gw::test::scratchFolder("mesh_" + name);
}

void writeUrdf(
    const fs::path &file, const std::string &linkName, const std::string &mesh, const std::string &scale = "1 1 1")
{
    std::ofstream(file) << "<robot name=\"r\"><link name=\"" << linkName << "\"><visual><geometry><mesh filename=\""
                        << mesh << "\" scale=\"" << scale << "\"/></geometry></visual></link></robot>\n";
}

TEST(MeshFormats, AsciiPlyTetrahedron)
{
    const fs::path dir = scratch("ply");
    std::ofstream(dir / "tet.ply")
        << "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
           "property float z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n"
           "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
    writeUrdf(dir / "tet.urdf", "tet", "tet.ply", "0.1 0.1 0.1");
    const GraspObject tet = loadObject(dir / "tet.urdf");
    ASSERT_EQ(tet.meshes.size(), 1u);
    EXPECT_EQ(tet.model->links()[0].visuals[0].mesh->triangleCount(), 4u);
    EXPECT_NEAR(tet.measures.volume, 0.001 / 6.0, 1e-12); // the URDF scale applies: 0.1^3 / 6
}

TEST(MeshFormats, LargeBinaryStlAndSlashInLinkName)
{
    // An icosphere of 327,680 faces (real URDFs ship 268k-face meshes), written as binary STL.
    const fs::path dir = scratch("large");
    std::vector<std::array<Eigen::Vector3f, 3>> tris;
    const float t = (1.0f + std::sqrt(5.0f)) / 2.0f;
    const Eigen::Vector3f v[12] = { { -1, t, 0 }, { 1, t, 0 }, { -1, -t, 0 }, { 1, -t, 0 }, { 0, -1, t }, { 0, 1, t },
        { 0, -1, -t }, { 0, 1, -t }, { t, 0, -1 }, { t, 0, 1 }, { -t, 0, -1 }, { -t, 0, 1 } };
    const int f[20][3] = { { 0, 11, 5 }, { 0, 5, 1 }, { 0, 1, 7 }, { 0, 7, 10 }, { 0, 10, 11 }, { 1, 5, 9 },
        { 5, 11, 4 }, { 11, 10, 2 }, { 10, 7, 6 }, { 7, 1, 8 }, { 3, 9, 4 }, { 3, 4, 2 }, { 3, 2, 6 }, { 3, 6, 8 },
        { 3, 8, 9 }, { 4, 9, 5 }, { 2, 4, 11 }, { 6, 2, 10 }, { 8, 6, 7 }, { 9, 8, 1 } };
    for (const auto &face : f)
        tris.push_back({ v[face[0]].normalized(), v[face[1]].normalized(), v[face[2]].normalized() });
    for (int level = 0; level < 7; ++level) {
        std::vector<std::array<Eigen::Vector3f, 3>> next;
        next.reserve(tris.size() * 4);
        for (const auto &[a, b, c] : tris) {
            const Eigen::Vector3f ab = (a + b).normalized(), bc = (b + c).normalized(), ca = (c + a).normalized();
            next.push_back({ a, ab, ca });
            next.push_back({ b, bc, ab });
            next.push_back({ c, ca, bc });
            next.push_back({ ab, bc, ca });
        }
        tris = std::move(next);
    }
    ASSERT_EQ(tris.size(), 327680u);
    {
        std::ofstream out(dir / "sphere.stl", std::ios::binary);
        char header[80] = {};
        out.write(header, 80);
        const std::uint32_t n = static_cast<std::uint32_t>(tris.size());
        out.write(reinterpret_cast<const char *>(&n), 4);
        for (const auto &tri : tris) {
            const Eigen::Vector3f normal = (tri[1] - tri[0]).cross(tri[2] - tri[0]).normalized();
            out.write(reinterpret_cast<const char *>(normal.data()), 12);
            for (const auto &p : tri)
                out.write(reinterpret_cast<const char *>(p.data()), 12);
            const std::uint16_t attribute = 0;
            out.write(reinterpret_cast<const char *>(&attribute), 2);
        }
    }
    writeUrdf(dir / "sphere.urdf", "ball/shell", "sphere.stl", "0.05 0.05 0.05");
    const GraspObject ball = loadObject(dir / "sphere.urdf");
    EXPECT_EQ(ball.model->links()[0].name, "ball/shell");
    EXPECT_EQ(ball.model->links()[0].visuals[0].mesh->triangleCount(), 327680u);
    EXPECT_NEAR(ball.measures.volume / (4.0 / 3.0 * std::numbers::pi * 0.05 * 0.05 * 0.05), 1.0, 1e-4);
}

TEST(MeshFormats, PackagePathComesBeforeTheFoldersAboveTheUrdf)
{
    // Two copies of package "shapes": one beside the URDF, one on the package path. The path wins.
    const fs::path dir = scratch("package");
    fs::create_directories(dir / "robot/shapes/meshes");
    fs::create_directories(dir / "elsewhere/shapes/meshes");
    const std::string ply
        = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
          "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
    std::ofstream(dir / "robot/shapes/meshes/tri.ply") << ply;
    std::ofstream(dir / "elsewhere/shapes/meshes/tri.ply") << ply;
    writeUrdf(dir / "robot/r.urdf", "base", "package://shapes/meshes/tri.ply");
    EXPECT_EQ(importUrdf(dir / "robot/r.urdf").meshes.at(0).file, (dir / "robot/shapes/meshes/tri.ply").string());
    const PackagePath path({ dir / "elsewhere" });
    EXPECT_EQ(
        importUrdf(dir / "robot/r.urdf", path).meshes.at(0).file, (dir / "elsewhere/shapes/meshes/tri.ply").string());
}

} // namespace
