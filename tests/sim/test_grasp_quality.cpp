// Grasp quality against analytic cases, and epsilon against an independent hull and the support
// function of the wrench hull.
#include "sim/quality/grasp_quality.h"

#include "quality_reference.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <numbers>
#include <random>

using gw::sim::Contact;
using gw::sim::evaluateGrasp;
using gw::sim::QualityOptions;
using gw::test::independentEpsilon;
using gw::test::onSphere;
using gw::test::smallestSupport;

namespace {

TEST(GraspQuality, ConeEdgesFollowTheConvention)
{
    const std::vector<Contact> c{ { Eigen::Vector3d(0, 0, 0.1), Eigen::Vector3d::UnitZ() } };
    const auto w = gw::sim::primitiveWrenches(c, 0.5, 4, Eigen::Vector3d::Zero(), 0.1);
    // n = z: |n_x| and |n_y| tie, x comes first: t1 = z x x = y, t2 = z x y = -x
    const Eigen::Vector3d f0 = w.col(0).head<3>(), f1 = w.col(1).head<3>(), t0 = w.col(0).tail<3>();
    EXPECT_TRUE(f0.isApprox(Eigen::Vector3d(0, 0.5, 1)));
    EXPECT_TRUE(f1.isApprox(Eigen::Vector3d(-0.5, 0, 1)));
    // torque (p - c) x f / r
    EXPECT_TRUE(t0.isApprox(Eigen::Vector3d(0, 0, 0.1).cross(Eigen::Vector3d(0, 0.5, 1)) / 0.1));
}

TEST(GraspQuality, ThreeContactsWithFrictionCloseWithoutDoNot)
{
    const std::vector<Contact> c{ onSphere({ 1, 0, 0 }), onSphere({ -0.5, 0.8660254037844386, 0 }),
        onSphere({ -0.5, -0.8660254037844386, 0 }) };
    QualityOptions o;
    o.friction = 0.5;
    const auto q = evaluateGrasp(c, o);
    EXPECT_TRUE(q.forceClosure);
    EXPECT_EQ(q.graspMatrixRank, 6);
    EXPECT_GT(q.epsilonL1, 0.1);
    ASSERT_TRUE(q.epsilonLinf);
    EXPECT_GE(*q.epsilonLinf, q.epsilonL1); // the L-infinity space holds the L1 one
    EXPECT_NEAR(q.torqueScale, 0.02, 1e-15);

    o.friction = 0.0;
    const auto frictionless = evaluateGrasp(c, o);
    EXPECT_FALSE(frictionless.forceClosure); // three frictionless contacts never close
    EXPECT_EQ(frictionless.epsilonL1, 0.0);
}

TEST(GraspQuality, TwoAntipodalPointContactsCannotResistTwist)
{
    // With friction they resist every force and every torque but the twist about the line through
    // them: hard point contacts have no torsional friction, so this is not force closure.
    const std::vector<Contact> c{ onSphere({ 1, 0, 0 }), onSphere({ -1, 0, 0 }) };
    QualityOptions o;
    o.friction = 1.0;
    const auto q = evaluateGrasp(c, o);
    EXPECT_FALSE(q.forceClosure);
    EXPECT_EQ(q.epsilonL1, 0.0);
}

class SymmetricGrasp : public ::testing::TestWithParam<int> { };

TEST_P(SymmetricGrasp, EpsilonMatchesAnIndependentHull)
{
    std::vector<Contact> c;
    if (GetParam() == 6) {
        for (int a = 0; a < 3; ++a)
            for (double s : { 1.0, -1.0 })
                c.push_back(onSphere(s * Eigen::Vector3d::Unit(a)));
    } else {
        for (const Eigen::Vector3d &d : { Eigen::Vector3d(1, 1, 1), Eigen::Vector3d(1, -1, -1),
                 Eigen::Vector3d(-1, 1, -1), Eigen::Vector3d(-1, -1, 1) })
            c.push_back(onSphere(d));
    }
    QualityOptions o;
    o.friction = 0.4;
    const auto q = evaluateGrasp(c, o);
    ASSERT_TRUE(q.forceClosure);
    const auto w = gw::sim::primitiveWrenches(c, 0.4, 8, q.center, q.torqueScale);
    EXPECT_NEAR(q.epsilonL1, independentEpsilon(w), 1e-12);
    EXPECT_LE(q.epsilonL1, smallestSupport(w, 20000) + 1e-12);
    QualityOptions fast = o; // epsilon by the nearest-facet search on a degenerate, symmetric set
    fast.volume = false;
    fast.linf = false;
    EXPECT_NEAR(evaluateGrasp(c, fast).epsilonL1, independentEpsilon(w), 1e-12);
    ASSERT_TRUE(q.epsilonLinf); // up to 6 contacts
    EXPECT_GT(*q.epsilonLinf, 0.0);
    const auto w4 = gw::sim::primitiveWrenches(c, 0.4, 4, q.center, q.torqueScale);
    o.coneEdges = 4;
    o.linfMaxContacts = 5;
    const auto q4 = evaluateGrasp(c, o);
    ASSERT_EQ(q4.epsilonLinf.has_value(), GetParam() <= 5);
    if (GetParam() == 4) { // 256 points in the explicit Minkowski sum of 4-edge cones
        EXPECT_NEAR(*q4.epsilonLinf, independentEpsilon(gw::test::minkowskiSum(w4, 4)), 1e-12);
    }
}

INSTANTIATE_TEST_SUITE_P(Contacts, SymmetricGrasp, ::testing::Values(4, 6));

TEST(GraspQuality, LinearProgrammeAgreesWithTheHull)
{
    std::mt19937 rng(5);
    std::normal_distribution<double> g;
    int closures = 0;
    for (int trial = 0; trial < 60; ++trial) {
        std::vector<Contact> c;
        for (int i = 0; i < 4; ++i)
            c.push_back(onSphere({ g(rng), g(rng), g(rng) }));
        QualityOptions o;
        o.friction = 0.3;
        o.linf = false;
        const auto q = evaluateGrasp(c, o);
        EXPECT_EQ(q.forceClosure, q.epsilonL1 > 0.0) << trial;
        closures += q.forceClosure;
    }
    EXPECT_GT(closures, 5); // both answers occur
    EXPECT_LT(closures, 55);
}

TEST(GraspQuality, BadInputIsNamed)
{
    const std::vector<Contact> c{ { Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 2) } };
    try {
        evaluateGrasp(c);
        FAIL();
    } catch (const std::invalid_argument &e) {
        EXPECT_STREQ(e.what(), "grasp quality: the normal of contact 0 is not unit length");
    }
    QualityOptions o;
    o.coneEdges = 2;
    EXPECT_THROW(evaluateGrasp(std::vector<Contact>{ onSphere({ 1, 0, 0 }) }, o), std::invalid_argument);
}

} // namespace
