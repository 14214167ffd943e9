// The collision shapes the simulation builds from meshes: their support queries (which GJK asks a
// dozen times a contact, every step) climb the hull's edges, and must answer what a pass over every
// vertex answers. A mesh's hulls are computed once and kept by mesh and scale.
#include "physics/collision_shapes.h"

#include "model/bodies/hand.h"
#include "model/bodies/object.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <random>

using namespace gw;

namespace {

const std::filesystem::path kResources(GW_RESOURCES);
const std::filesystem::path kShared(GW_SHARED_DATA);

/// The farthest any of the hull's points reaches along d: what Bullet's own hull answers.
double farthestAlong(const btConvexHullShape &hull, const btVector3 &d)
{
    double most = -1e300;
    for (int p = 0; p < hull.getNumPoints(); ++p)
        most = std::max(most, hull.getScaledPoint(p).dot(d));
    return most;
}

/// Directions: random ones, the axes, and the edges and corners between the cells of directions the
/// climb starts from (the cube's faces cut in 8 x 8).
std::vector<btVector3> directions(int random)
{
    std::vector<btVector3> out;
    std::mt19937 rng(7);
    std::normal_distribution<double> n;
    for (int i = 0; i < random; ++i)
        out.emplace_back(n(rng), n(rng), n(rng));
    for (int a = 0; a < 3; ++a)
        for (double s : { -1.0, 1.0 }) {
            btVector3 d(0, 0, 0);
            d[a] = s;
            out.push_back(d);
            for (double u : { -1.0, -0.25, 0.0, 0.75, 1.0 }) {
                btVector3 e = d;
                e[(a + 1) % 3] = u;
                e[(a + 2) % 3] = -u;
                out.push_back(e);
            }
        }
    return out;
}

/// Every hull child of a link's shape answers each direction as the pass over its points does.
void expectExactSupport(const model::Link &link, int *hulls)
{
    sim::ShapeSet set = sim::makeLinkShape(link);
    ASSERT_NE(set.compound, nullptr) << link.name;
    for (int c = 0; c < set.compound->getNumChildShapes(); ++c) {
        const auto *hull = dynamic_cast<const btConvexHullShape *>(set.compound->getChildShape(c));
        if (!hull)
            continue;
        ++*hulls;
        EXPECT_LE(hull->getNumPoints(), 256) << link.name;
        for (const btVector3 &d : directions(2000)) {
            const btVector3 s = hull->localGetSupportVertexWithoutMarginNonVirtual(d);
            const double want = farthestAlong(*hull, d);
            EXPECT_NEAR(s.dot(d), want, 1e-12 * (1.0 + std::abs(want)))
                << link.name << " along " << d.x() << " " << d.y() << " " << d.z();
        }
    }
}

model::Link meshLink(std::vector<Eigen::Vector3f> positions, std::vector<std::uint32_t> indices)
{
    auto mesh = std::make_shared<model::TriangleMesh>();
    mesh->positions = std::move(positions);
    mesh->indices = std::move(indices);
    model::Geometry g;
    g.kind = model::Geometry::Kind::Mesh;
    g.mesh = mesh;
    model::Link link;
    link.name = "made";
    link.collisions.push_back(g);
    return link;
}

} // namespace

TEST(HullShapes, TheScannedGolfBallsHullAnswersSupportQueriesAsAPassOverEveryVertex)
{
    const model::GraspObject ball = model::loadObject(kResources / "objects/golf_ball/golf_ball.urdf");
    int hulls = 0;
    for (const model::Link &link : ball.model->links())
        if (!link.collisions.empty())
            expectExactSupport(link, &hulls);
    EXPECT_EQ(hulls, 1);
}

TEST(HullShapes, TheSharedHandsAndObjectsHullsAnswerSupportQueriesExactly)
{
    const std::filesystem::path sdh = kShared / "hands/schunk_sdh/schunk_description/urdf/sdh/sdh_expanded.urdf";
    const std::filesystem::path mug = kShared / "objects/mug_ycb025/model.urdf";
    if (!std::filesystem::exists(sdh) || !std::filesystem::exists(mug))
        GTEST_SKIP() << "the shared hands and objects are not beside the project (" << kShared << ")";
    const model::Hand hand = model::loadHand(sdh);
    const model::GraspObject object = model::loadObject(mug);
    int hulls = 0;
    for (const model::Link &link : hand.model->links())
        if (!link.collisions.empty() || !link.visuals.empty())
            expectExactSupport(link, &hulls);
    const int handHulls = hulls;
    EXPECT_GE(handHulls, 10);
    for (const model::Link &link : object.model->links())
        if (!link.collisions.empty())
            expectExactSupport(link, &hulls);
    EXPECT_GT(hulls - handHulls, 1) << "the mug comes as a convex decomposition: one hull a piece";
}

TEST(HullShapes, ABoxMeshWithItsFlatFacesAndAFlatMeshAnswerExactly)
{
    // A cube: every face direction is a tie between four vertices.
    std::vector<Eigen::Vector3f> cube;
    for (int c = 0; c < 8; ++c)
        cube.emplace_back(c & 1 ? 0.02f : -0.02f, c & 2 ? 0.01f : -0.01f, c & 4 ? 0.03f : -0.03f);
    const std::vector<std::uint32_t> cubeFaces{ 0, 1, 3, 0, 3, 2, 4, 6, 7, 4, 7, 5, 0, 4, 5, 0, 5, 1, 2, 3, 7, 2, 7, 6,
        0, 2, 6, 0, 6, 4, 1, 5, 7, 1, 7, 3 };
    int hulls = 0;
    expectExactSupport(meshLink(cube, cubeFaces), &hulls);
    // A square in a plane: no volume, no graph to climb; the queries pass over its vertices.
    expectExactSupport(
        meshLink({ { 0, 0, 0 }, { 0.01f, 0, 0 }, { 0.01f, 0.01f, 0 }, { 0, 0.01f, 0 } }, { 0, 1, 2, 0, 2, 3 }), &hulls);
    EXPECT_EQ(hulls, 2);
}

TEST(HullShapes, ADirectionOfZeroOrNotANumberGetsAPointOfTheHull)
{
    const model::GraspObject ball = model::loadObject(kResources / "objects/golf_ball/golf_ball.urdf");
    sim::ShapeSet set = sim::makeLinkShape(ball.model->links().at(static_cast<std::size_t>(ball.model->rootLink())));
    ASSERT_NE(set.compound, nullptr);
    const auto *hull = dynamic_cast<const btConvexHullShape *>(set.compound->getChildShape(0));
    ASSERT_NE(hull, nullptr);
    for (const btVector3 &d : { btVector3(0, 0, 0), btVector3(std::nan(""), 0, 1) }) {
        const btVector3 s = hull->localGetSupportVertexWithoutMarginNonVirtual(d);
        EXPECT_TRUE(std::isfinite(s.x()) && std::isfinite(s.y()) && std::isfinite(s.z()));
        EXPECT_LT(s.length(), 0.03); // on the 21 mm ball
    }
}

TEST(HullShapes, TheSameMeshGivesTheSameHullAndAtAnotherScaleItsOwn)
{
    const model::GraspObject ball = model::loadObject(kResources / "objects/golf_ball/golf_ball.urdf");
    const model::Link &link = ball.model->links().at(static_cast<std::size_t>(ball.model->rootLink()));
    sim::ShapeSet first = sim::makeLinkShape(link), second = sim::makeLinkShape(link);
    const auto *a = dynamic_cast<const btConvexHullShape *>(first.compound->getChildShape(0));
    const auto *b = dynamic_cast<const btConvexHullShape *>(second.compound->getChildShape(0));
    ASSERT_TRUE(a && b);
    ASSERT_EQ(a->getNumPoints(), b->getNumPoints());
    for (int p = 0; p < a->getNumPoints(); ++p)
        EXPECT_EQ(a->getUnscaledPoints()[p], b->getUnscaledPoints()[p]);
    // The same vertices at another scale are another hull.
    model::Link bigger = link;
    for (model::Geometry &g : bigger.collisions)
        g.meshScale *= 2.0;
    sim::ShapeSet scaled = sim::makeLinkShape(bigger);
    const auto *c = dynamic_cast<const btConvexHullShape *>(scaled.compound->getChildShape(0));
    ASSERT_NE(c, nullptr);
    EXPECT_NEAR(farthestAlong(*c, btVector3(1, 0, 0)), 2.0 * farthestAlong(*a, btVector3(1, 0, 0)), 1e-6);
}
