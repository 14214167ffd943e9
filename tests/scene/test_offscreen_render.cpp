// Offscreen rendering of the bundled scene, compared against a baseline picture.
#include "scene/image.h"
#include "scene/offscreen_renderer.h"
#include "scene/scene_view.h"

#include "model/bodies/object.h"
#include "model/bodies/world.h"
#include "model/geometry/mesh.h"
#include "model/kinematics/kinematics.h"

#include "scratch.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sched.h>
#include <unistd.h>

using namespace gw;
namespace fs = std::filesystem;

namespace {

const std::string kBaseline = std::string(GW_TESTS_SOURCE) + "/scene/baselines/bundled_scene.png";
constexpr int kWidth = 480, kHeight = 360;

// Tolerances for Mesa llvmpipe on other CPUs: a few pixels of edges may differ, the picture may
// not.
constexpr double kMaxMeanDifference = 1.5;
constexpr double kMaxFractionDifferent = 0.01;

class OffscreenRender : public ::testing::Test {
protected:
    void SetUp() override
    {
        std::string error;
        renderer = scene::OffscreenRenderer::create(&error);
        ASSERT_TRUE(renderer) << error;
        const std::string file = std::string(GW_RESOURCES) + "/samples/pen_grasp.gwworld.xml";
        world = model::instantiateWorld(model::readWorld(file), file);
        ASSERT_TRUE(world.hand);
    }

    void populate(scene::SceneView &view, bool withHand)
    {
        using Role = scene::SceneView::Role;
        if (withHand)
            view.addBody(world.hand->model, world.hand->state, Role::Hand);
        for (const auto &b : world.objects)
            view.addBody(b.model, b.state, Role::Object);
        for (const auto &b : world.environment)
            view.addBody(b.model, b.state, Role::Environment);
        view.resize(kWidth, kHeight);
    }

    /// The bundled scene from the sample's default camera (framing hand and object), with or
    /// without the hand.
    scene::Image render(bool withHand)
    {
        scene::SceneView framing;
        populate(framing, true);
        framing.viewAll(scene::SceneView::NamedView::Iso);
        Eigen::Vector3d eye, center, up;
        framing.cameraLookAt(eye, center, up);

        scene::SceneView view;
        populate(view, withHand);
        view.lookAt(eye, center, up);
        std::string error;
        scene::Image image = renderer->render(view, &error);
        EXPECT_FALSE(image.isNull()) << error;
        return image;
    }

    std::unique_ptr<scene::OffscreenRenderer> renderer;
    model::World world;
};

TEST_F(OffscreenRender, ContextIsMesaWithoutDisplay)
{
    EXPECT_EQ(std::getenv("DISPLAY"), nullptr);
    const std::string gl = renderer->glDescription();
    EXPECT_NE(gl.find("Compatibility"), std::string::npos) << gl;
}

TEST_F(OffscreenRender, BundledSceneMatchesBaseline)
{
    const scene::Image image = render(true);
    ASSERT_EQ(image.width, kWidth);
    ASSERT_EQ(image.height, kHeight);
    const std::string actual = std::string(::testing::TempDir()) + "bundled_scene_actual.png";
    ASSERT_TRUE(scene::writePng(image, actual));
    if (std::getenv("GW_UPDATE_BASELINES")) {
        std::filesystem::create_directories(std::filesystem::path(kBaseline).parent_path());
        ASSERT_TRUE(scene::writePng(image, kBaseline));
        GTEST_SKIP() << "baseline written: " << kBaseline;
    }
    std::string error;
    const scene::Image baseline = scene::readPng(kBaseline, &error);
    ASSERT_FALSE(baseline.isNull()) << kBaseline << ": " << error;
    const auto diff = scene::compareImages(image, baseline);
    EXPECT_LE(diff.meanAbsolute, kMaxMeanDifference) << "see " << actual;
    EXPECT_LE(diff.fractionDifferent, kMaxFractionDifferent) << "see " << actual;
}

TEST_F(OffscreenRender, MissingHandFailsTheComparison)
{
    std::string error;
    const scene::Image baseline = scene::readPng(kBaseline, &error);
    ASSERT_FALSE(baseline.isNull()) << kBaseline << ": " << error;
    const scene::Image withoutHand = render(false);
    const auto diff = scene::compareImages(withoutHand, baseline);
    // The hand covers a good part of the picture: without it the comparison must fail clearly.
    EXPECT_GT(diff.fractionDifferent, 10 * kMaxFractionDifferent);
}

TEST_F(OffscreenRender, JointMotionChangesThePicture)
{
    const scene::Image open = render(true);
    Eigen::VectorXd q = world.hand->state.q;
    q.setConstant(0.0);
    model::forwardKinematics(*world.hand->model, world.hand->state, q);
    const scene::Image opened = render(true);
    EXPECT_GT(scene::compareImages(open, opened).fractionDifferent, 0.005);
}

// Closed meshes are drawn with back faces culled; a mirroring scale in the URDF turns a mesh's
// winding round, so it must look exactly like the mesh mirrored in its own vertices.
TEST(CulledMeshes, AMirroringScaleLooksLikeTheMirroredMesh)
{
    const fs::path dir = gw::test::scratchRoot() / "mirror";
    fs::create_directories(dir);
    const char *vertices = "v 0 0 0\nv 0.05 0 0\nv 0 0.05 0\nv 0 0 0.05\n";
    const char *mirroredVertices = "v 0 0 0\nv -0.05 0 0\nv 0 0.05 0\nv 0 0 0.05\n";
    std::ofstream(dir / "tet.obj") << vertices << "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
    std::ofstream(dir / "mirrored.obj") << mirroredVertices << "f 1 2 3\nf 1 4 2\nf 1 3 4\nf 2 4 3\n";
    auto urdf = [&](const std::string &name, const std::string &mesh, const std::string &scale) {
        std::ofstream(dir / name) << "<robot name=\"t\"><link name=\"t\"><visual><geometry><mesh filename=\"" << mesh
                                  << "\" scale=\"" << scale << "\"/></geometry></visual></link></robot>\n";
        return dir / name;
    };
    auto draw = [](const fs::path &file) {
        const model::GraspObject object = model::loadObject(file);
        EXPECT_TRUE(model::isClosedOutward(*object.model->links().front().visuals.front().mesh));
        model::KinematicState state(*object.model);
        model::forwardKinematics(*object.model, state, Eigen::VectorXd::Zero(object.model->nq()));
        scene::SceneView view;
        view.addBody(object.model, state, scene::SceneView::Role::Object);
        view.setGridVisible(false);
        view.resize(kWidth, kHeight);
        view.lookAt({ 0.12, -0.15, 0.1 }, { 0, 0.015, 0.015 }, { 0, 0, 1 });
        std::string error;
        auto renderer = scene::OffscreenRenderer::create(&error);
        EXPECT_TRUE(renderer) << error;
        return renderer->render(view, &error);
    };
    const scene::Image scaled = draw(urdf("scaled.urdf", "tet.obj", "-1 1 1"));
    const scene::Image mirrored = draw(urdf("mirrored.urdf", "mirrored.obj", "1 1 1"));
    ASSERT_FALSE(scaled.isNull());
    const auto diff = scene::compareImages(scaled, mirrored);
    EXPECT_LE(diff.fractionDifferent, 0.002) << diff.meanAbsolute;
    // ... and the picture is not empty: the tetrahedron covers a good part of it.
    const scene::Image empty = [&] {
        scene::SceneView view;
        view.setGridVisible(false);
        view.resize(kWidth, kHeight);
        std::string error;
        return scene::OffscreenRenderer::create(&error)->render(view, &error);
    }();
    EXPECT_GT(scene::compareImages(scaled, empty).fractionDifferent, 0.05);
    fs::remove_all(dir);
}

// OSG pins a single-threaded viewer's thread to the first core unless told not to. The view lives on
// the GUI thread, so the pin would reach every thread started later: Mesa's rasterisers (llvmpipe
// then counts one core and draws at half speed) and the refinement worker.
TEST(SceneViewThreads, LeavesTheThreadsCoresAlone)
{
    cpu_set_t before, after;
    ASSERT_EQ(sched_getaffinity(0, sizeof before, &before), 0);
    {
        scene::SceneView view;
        std::string error;
        auto renderer = scene::OffscreenRenderer::create(&error);
        ASSERT_TRUE(renderer) << error;
        view.resize(64, 48);
        ASSERT_FALSE(renderer->render(view, &error).isNull()) << error;
    }
    ASSERT_EQ(sched_getaffinity(0, sizeof after, &after), 0);
    EXPECT_EQ(CPU_COUNT(&after), CPU_COUNT(&before));
    EXPECT_TRUE(CPU_EQUAL(&after, &before));
}

} // namespace
