// Objects: measures of primitives and meshes against closed forms, surface and mass from descriptions.
#include "model/bodies/object.h"
#include "model/core/errors.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>

#include <unistd.h>

using namespace gw::model;
namespace fs = std::filesystem;
constexpr double kPi = std::numbers::pi;

namespace {

const fs::path kObjects = fs::path(GW_RESOURCES) / "objects";

TEST(Object, PenIsMeasuredAsItsParts)
{
    const GraspObject pen = loadObject(kObjects / "pen/pen.gwobject.xml");
    EXPECT_EQ(pen.name, "pen");
    EXPECT_EQ(pen.surface.friction, 0.4);
    EXPECT_FALSE(pen.surface.soft);
    const double r = 0.005, barrel = kPi * r * r * 0.14, cap = kPi * (1.05 * r) * (1.05 * r) * 0.03;
    EXPECT_NEAR(pen.measures.volume, barrel + cap, 1e-15);
    EXPECT_NEAR(pen.measures.extents[0], 0.14, 1e-12); // longest: along the pen
    EXPECT_NEAR(pen.measures.extents[1], 2 * 1.05 * r, 1e-12);
    EXPECT_NEAR(std::abs(pen.measures.principalAxes.col(0).z()), 1.0, 1e-12);
    EXPECT_NEAR(pen.measures.principalAxes.determinant(), 1.0, 1e-12);
    EXPECT_EQ(pen.mass.mass, 0.015);
    EXPECT_EQ(pen.mass.source, "given");
    // a slender rod: I about a transverse axis ~ m l^2 / 12, far above the axial one
    EXPECT_GT(pen.mass.inertia(0, 0), 10 * pen.mass.inertia(2, 2));
}

TEST(Object, GolfBallMeshMatchesTheSphere)
{
    const GraspObject ball = loadObject(kObjects / "golf_ball/golf_ball.gwobject.xml");
    const double r = 0.02135;
    ASSERT_EQ(ball.meshes.size(), 2u); // visual and collision both name the STL
    // an icosphere of 1280 faces inscribed in the sphere: within 1% of the sphere's volume and area
    EXPECT_NEAR(ball.measures.volume / (4.0 / 3.0 * kPi * r * r * r), 1.0, 0.01);
    EXPECT_NEAR(ball.measures.area / (4 * kPi * r * r), 1.0, 0.01);
    EXPECT_LT(ball.measures.centroid.norm(), 1e-6);
    EXPECT_NEAR(ball.measures.extents[0], 2 * r, 2e-4);
    EXPECT_NEAR(ball.mass.mass, 0.0459, 1e-15);
    // a solid sphere: I = 2/5 m r^2
    EXPECT_NEAR(ball.mass.inertia(1, 1) / (0.4 * 0.0459 * r * r), 1.0, 0.02);
}

TEST(Object, MassSources)
{
    EXPECT_EQ(loadObject(kObjects / "barbell/barbell.gwobject.xml").mass.source, "urdf");
    EXPECT_EQ(loadObject(kObjects / "barbell/barbell.gwobject.xml").mass.mass, 0.5);
    const GraspObject box = loadObject(kObjects / "hinged_box/hinged_box.urdf");
    EXPECT_TRUE(box.isArticulated());
    EXPECT_NEAR(box.measures.volume, 0.12 * 0.08 * 0.055 + 0.12 * 0.08 * 0.005, 1e-15);
    EXPECT_NEAR(box.measures.bounds.max().z(), 0.06, 1e-12);
}

TEST(Object, SoftSurfaceNeedsAStiffness)
{
    const GraspObject ball = loadObject(kObjects / "tennis_ball/tennis_ball.gwobject.xml");
    EXPECT_TRUE(ball.surface.soft);
    EXPECT_EQ(ball.surface.stiffness, 20000.0);
    const fs::path file = kObjects / "tennis_ball" / ("soft_" + std::to_string(::getpid()) + ".gwobject.xml");
    std::ofstream(file)
        << "<?xml version=\"1.0\"?>\n<objectDescription xmlns=\"http://graspwright.org/xml/1\" "
           "version=\"1\" href=\"tennis_ball.urdf\">\n  <surface softness=\"soft\"/>\n</objectDescription>\n";
    try {
        loadObject(file);
        fs::remove(file);
        FAIL();
    } catch (const LoadError &e) {
        fs::remove(file);
        EXPECT_EQ(std::string(e.what()), file.string() + ":3:29: a soft surface needs a stiffness in N/m.");
    }
}

TEST(Object, ScissorsAreArticulated)
{
    const GraspObject s = loadObject(kObjects / "scissors/scissors.urdf");
    EXPECT_EQ(s.model->nq(), 1);
    EXPECT_EQ(s.mass.mass, 0.06);
}

TEST(Object, YcbSoupCanFromItsConvexParts)
{
    const fs::path urdf = fs::path(GW_SHARED_DATA) / "objects/tomato_soup_can_ycb005/model.urdf";
    if (!fs::exists(urdf))
        GTEST_SKIP() << "shared data not found: " << urdf;
    const GraspObject can = loadObject(urdf);
    // 68 mm x 102 mm: a cylinder's volume within 10% (the convex parts are approximate)
    EXPECT_NEAR(can.measures.extents[0], 0.102, 0.004);
    EXPECT_NEAR(can.measures.extents[1], 0.068, 0.004);
    EXPECT_NEAR(can.measures.volume / (kPi * 0.034 * 0.034 * 0.102), 1.0, 0.1);
    EXPECT_EQ(can.mass.source, "urdf");
    EXPECT_NEAR(can.mass.mass, 0.349, 1e-12);
}

} // namespace
