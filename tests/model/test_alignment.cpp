// Alignment (paper §III.B.3, eq. 1 and 2) against hand-computed cases, and least-squares correspondence.
#include "model/grasp/alignment.h"

#include <gtest/gtest.h>

#include <numbers>

using namespace gw::model;

namespace {

const Eigen::Vector3d P1(0, 0, 0), P2(2, 0, 0), P3(1, -1, 0), Palm(1, 3, 0);

TEST(Alignment, GraspFrameAxes)
{
    const Eigen::Isometry3d f = graspFrame(P1, P2, Palm);
    EXPECT_TRUE(f.translation().isApprox(P1));
    EXPECT_TRUE(f.linear().col(0).isApprox(Eigen::Vector3d::UnitX()));
    EXPECT_TRUE(f.linear().col(1).isApprox(Eigen::Vector3d::UnitY())); // toward the palm
    EXPECT_TRUE(f.linear().col(2).isApprox(Eigen::Vector3d::UnitZ()));
    // Y is the part of P1->palm orthogonal to X: a palm off to the side along X changes nothing
    EXPECT_TRUE(graspFrame(P1, P2, Eigen::Vector3d(7, 3, 0)).linear().isApprox(f.linear()));
    EXPECT_THROW(graspFrame(P1, P1, Palm), std::invalid_argument);
    EXPECT_THROW(graspFrame(P1, P2, Eigen::Vector3d(5, 0, 0)), std::invalid_argument);
}

TEST(Alignment, GeometryCentres)
{
    // eq. (1): 1/4 P1 + 1/4 P2 + 1/2 P3 = (0 + 0.5 + 0.5, -0.5, 0)
    EXPECT_TRUE(cylindricalCentre(P1, P2, P3).isApprox(Eigen::Vector3d(1, -0.5, 0)));
    // eq. (2): (P1 + P2 + P3) / 3
    EXPECT_TRUE(sphericalCentre(P1, P2, P3).isApprox(Eigen::Vector3d(1, -1.0 / 3, 0)));
}

TEST(Alignment, CylindricalPutsXOnTheObjectAxisAndTheCentreOnTheObject)
{
    Eigen::Matrix3d axes;
    axes.col(0) = Eigen::Vector3d(1, 0, 1).normalized(); // the longest axis, 45 degrees from the hand's X
    axes.col(1) = Eigen::Vector3d::UnitY();
    axes.col(2) = axes.col(0).cross(axes.col(1));
    const Eigen::Vector3d centre(5, 5, 5);
    const Eigen::Isometry3d base
        = alignHandBase(AlignmentKind::Cylindrical, Eigen::Isometry3d::Identity(), P1, P2, P3, Palm, centre, axes);
    EXPECT_TRUE((base * cylindricalCentre(P1, P2, P3)).isApprox(centre));
    EXPECT_TRUE((base.linear() * Eigen::Vector3d::UnitX()).isApprox(axes.col(0)));              // X onto the axis
    EXPECT_TRUE((base.linear() * Eigen::Vector3d::UnitY()).isApprox(Eigen::Vector3d::UnitY())); // Y kept
    // the object's axis given the other way round gives the same grasp, not a flipped hand
    const Eigen::Isometry3d flipped
        = alignHandBase(AlignmentKind::Cylindrical, Eigen::Isometry3d::Identity(), P1, P2, P3, Palm, centre, -axes);
    EXPECT_TRUE(flipped.isApprox(base));
}

TEST(Alignment, SphericalKeepsTheOrientation)
{
    Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
    base.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix();
    base.translation() = Eigen::Vector3d(0.1, 0.2, 0.3);
    // contacts given in the world, where the current base put them
    const Eigen::Vector3d a = base * P1, b = base * P2, c = base * P3, palm = base * Palm;
    const Eigen::Isometry3d out = alignHandBase(
        AlignmentKind::Spherical, base, a, b, c, palm, Eigen::Vector3d(1, 2, 3), Eigen::Matrix3d::Identity());
    EXPECT_TRUE(out.linear().isApprox(base.linear()));
    EXPECT_TRUE((out * base.inverse() * sphericalCentre(a, b, c)).isApprox(Eigen::Vector3d(1, 2, 3)));
}

TEST(Alignment, PointCorrespondenceRecoversARigidMotion)
{
    Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
    motion.linear() = Eigen::AngleAxisd(1.1, Eigen::Vector3d(0.2, -0.5, 0.8).normalized()).toRotationMatrix();
    motion.translation() = Eigen::Vector3d(-0.3, 0.05, 0.4);
    const std::vector<Eigen::Vector3d> from{ { 0, 0, 0 }, { 0.1, 0, 0 }, { 0, 0.05, 0 }, { 0.02, 0.03, 0.07 } };
    std::vector<Eigen::Vector3d> to;
    for (const auto &p : from)
        to.push_back(motion * p);
    EXPECT_TRUE(alignPoints(from, to).isApprox(motion, 1e-12));
    try {
        alignPoints(from, std::span(to).first(3));
        FAIL();
    } catch (const std::invalid_argument &e) {
        EXPECT_STREQ(e.what(), "alignPoints: point counts: expected 4, got 3");
    }
}

} // namespace
