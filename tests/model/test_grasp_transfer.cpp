// Grasp transfer (model/grasp/grasp_transfer.h) and the algorithm registry (model/grasp/grasp_algorithm.h):
// the frames a symmetric object allows, carrying and projecting contacts onto a new surface,
// interpolation on SE(3), and seeding by shape class.
#include "model/bodies/hand.h"
#include "model/grasp/grasp_algorithm.h"
#include "model/grasp/grasp_template.h"
#include "model/grasp/grasp_transfer.h"
#include "model/kinematics/kinematics.h"
#include "model/kinematics/pose.h"

#include "shape_families.h"

#include <gtest/gtest.h>

using namespace gw::model;
using gw::testing::makeMember;
using gw::testing::MemberOptions;

namespace {

const Hand &trident()
{
    static const Hand hand = loadHand(GW_RESOURCES "/hands/trident/trident.gwhand.xml");
    return hand;
}

TransferTarget targetOf(const GraspObject &o)
{
    KinematicState s(*o.model);
    forwardKinematics(*o.model, s, o.model->neutralConfiguration());
    return { o.measures, sampleSurfacePoints(*o.model, s, 4096, 7u) };
}

} // namespace

TEST(GraspTransfer, FramesFollowTheObjectsSymmetry)
{
    ShapeMeasures m;
    m.extents = { 0.3, 0.2, 0.1 };
    EXPECT_EQ(principalFrames(m).size(), 4u); // sign flips only
    m.extents = { 0.3, 0.1, 0.1 };
    EXPECT_EQ(principalFrames(m).size(), 8u); // and the two equal axes swapped
    m.extents = { 0.1, 0.1, 0.1 };
    EXPECT_EQ(principalFrames(m).size(), 24u); // every proper rotation of the cube
    for (const PrincipalFrame &f : principalFrames(m))
        EXPECT_NEAR(f.axes.determinant(), 1.0, 1e-12) << f.label;
    EXPECT_EQ(principalFrames(m).front().label, "x+ y+ z+");
}

TEST(GraspTransfer, SeedingPicksTheAlgorithmOfTheShapeClass)
{
    EXPECT_EQ(graspAlgorithms(),
        (std::vector<std::string>{ "parallel-antipodal", "fingertip-spherical", "whole-hand-thumb-active",
            "fingertip-cylindrical", "template" }));
    const GraspTemplate seed(trident());
    std::mt19937 rng(1);
    auto algorithmFor = [&](const std::string &family) {
        return seed.place(makeMember(family, rng, MemberOptions::exact()).object.measures).algorithm;
    };
    EXPECT_EQ(algorithmFor("sphere"), "fingertip-spherical");
    EXPECT_EQ(algorithmFor("pen"), "fingertip-cylindrical");
    EXPECT_EQ(algorithmFor("bowl"), "whole-hand-thumb-active");
    const Hand gripper = loadHand(GW_RESOURCES "/hands/parallel_gripper/parallel_gripper.urdf");
    EXPECT_EQ(GraspTemplate(gripper).place(makeMember("pen", rng, MemberOptions::exact()).object.measures).algorithm,
        "parallel-antipodal");
    // An unknown name replays as a template.
    EXPECT_EQ(graspAlgorithm("grasp-o-matic").name(), "template");
}

// A grasp of a cylinder, carried to a rotated, mirrored, remeshed cylinder of another size, lands
// its contacts on the new surface.
TEST(GraspTransfer, ContactsLandOnTheNewSurface)
{
    std::mt19937 rng(2);
    const GraspObject from = makeMember("cylinder", rng, MemberOptions::exact()).object;
    MemberOptions moved;
    moved.noise = 0.001;
    const GraspObject to = makeMember("cylinder", rng, moved).object;
    const Grasp g = GraspTemplate(trident()).place(from.measures);
    ASSERT_EQ(g.contacts.size(), 3u);
    const TransferSource source{ g, from.measures, 0.1, "from" };
    const TransferTarget target = targetOf(to);
    const TransferResult r = transferGrasp(std::span(&source, 1), target);
    EXPECT_EQ(r.entries, std::vector<std::string>{ "from" });
    EXPECT_EQ(r.grasp.provenance.method, "retrieved");
    ASSERT_EQ(r.grasp.contacts.size(), 3u);
    for (const GraspContact &c : r.grasp.contacts) {
        double nearest = INFINITY;
        for (const SurfacePoint &p : target.surface)
            nearest = std::min(nearest, (p.point - c.point).norm());
        EXPECT_LT(nearest, 1e-12);
        EXPECT_NEAR(c.normal.norm(), 1.0, 1e-9);
    }
    // The wrist keeps its place relative to the object's principal frame, scaled per axis (the two
    // equal axes of a cylinder may swap: the distance from the axis is what stays).
    const Eigen::Vector3d before
        = from.measures.principalAxes.transpose() * (g.wrist.translation() - from.measures.centroid);
    const Eigen::Vector3d after
        = to.measures.principalAxes.transpose() * (r.grasp.wrist.translation() - to.measures.centroid);
    EXPECT_NEAR(std::abs(after[0]), std::abs(before[0] * r.scale[0]), 1e-6);
    EXPECT_NEAR(std::hypot(after[1], after[2]), std::hypot(before[1] * r.scale[1], before[2] * r.scale[2]), 1e-3);
}

TEST(GraspTransfer, InterpolationIsLinearInTranslationAndSphericalInRotation)
{
    Grasp a, b;
    a.wrist = Eigen::Isometry3d::Identity();
    b.wrist = Eigen::Isometry3d::Identity();
    b.wrist.translation() = Eigen::Vector3d(0.2, 0.0, 0.1);
    b.wrist.linear() = Eigen::AngleAxisd(1.2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    a.joints = { { "j1", 0.0 }, { "j2", 1.0 } };
    b.joints = { { "j1", 1.0 } };
    const Grasp m = interpolateGrasps(a, b, 0.25);
    EXPECT_TRUE(m.wrist.translation().isApprox(Eigen::Vector3d(0.05, 0.0, 0.025), 1e-12));
    EXPECT_NEAR(Eigen::AngleAxisd(m.wrist.linear()).angle(), 0.3, 1e-9);
    EXPECT_NEAR(m.joints.at("j1"), 0.25, 1e-12);
    EXPECT_NEAR(m.joints.at("j2"), 1.0, 1e-12); // only a has it
    EXPECT_TRUE(interpolateGrasps(a, b, 0.0).wrist.isApprox(a.wrist));
    EXPECT_TRUE(interpolateGrasps(a, b, 1.0).wrist.isApprox(b.wrist));
}

// Two near sources are blended by inverse distance; a far one is left out.
TEST(GraspTransfer, NearMatchesAreInterpolatedByInverseDistance)
{
    std::mt19937 rng(4);
    const GraspObject a = makeMember("capsule", rng, MemberOptions::exact()).object;
    const GraspObject b = makeMember("capsule", rng, MemberOptions::exact()).object;
    const Grasp g = GraspTemplate(trident()).place(a.measures);
    const std::vector<TransferSource> sources{ { g, a.measures, 0.1, "a" }, { g, b.measures, 0.12, "b" },
        { g, b.measures, 0.3, "far" } };
    const TransferResult r = transferGrasp(sources, targetOf(b));
    EXPECT_EQ(r.entries, (std::vector<std::string>{ "a", "b" }));
    ASSERT_EQ(r.weights.size(), 2u);
    EXPECT_NEAR(r.weights[0], (1 / 0.1) / (1 / 0.1 + 1 / 0.12), 1e-12);
    EXPECT_NEAR(r.weights[0] + r.weights[1], 1.0, 1e-12);
}

TEST(GraspTransfer, TheHandsApertureLimitsTheScale)
{
    std::mt19937 rng(6);
    const GraspObject small = makeMember("sphere", rng, MemberOptions::exact()).object;
    const Grasp g = GraspTemplate(trident()).place(small.measures);
    auto mesh = std::make_shared<TriangleMesh>(*small.model->links()[0].collisions[0].mesh);
    for (Eigen::Vector3f &p : mesh->positions)
        p *= 5.0f;
    const GraspObject big = gw::testing::meshObject(mesh, "big");
    const TransferSource source{ g, small.measures, 0.1, "small" };
    TransferOptions options;
    options.aperture = 0.12;
    const TransferResult r = transferGrasp(std::span(&source, 1), targetOf(big), options);
    double span = 0;
    const Grasp carried = carryGrasp(g, small.measures, big.measures, big.measures.principalAxes, r.scale);
    for (const GraspContact &x : carried.contacts)
        for (const GraspContact &y : carried.contacts)
            span = std::max(span, (x.point - y.point).norm());
    EXPECT_NEAR(span, 0.12, 1e-9);
    EXPECT_LT(r.scale.maxCoeff(), 5.0);
}
