// The nearest-facet epsilon against full hulls computed here with qhull directly: over L1 on random
// grasps of 3 to 14 contacts, over L-infinity against the explicit Minkowski sum, and with a warm
// start along a sequence of small moves.
#include "sim/quality/grasp_quality.h"

#include "quality_reference.h"

#include <gtest/gtest.h>

#include <cmath>
#include <ostream>
#include <random>

using gw::sim::Contact;
using gw::sim::evaluateGrasp;
using gw::sim::QualityOptions;
using gw::test::defaultFrame;
using gw::test::independentEpsilon;
using gw::test::randomGrasp;

namespace {

/// The full hull's epsilon of the grasp's L1 space, 0 without force closure.
double fullHullEpsilon(const std::vector<Contact> &c, const QualityOptions &o, bool closure)
{
    const auto [center, r] = defaultFrame(c);
    const auto w = gw::sim::primitiveWrenches(c, o.friction, o.coneEdges, center, r);
    return closure ? std::max(0.0, independentEpsilon(w)) : 0.0;
}

struct Sizes {
    int contacts;
    int grasps;
};

void PrintTo(const Sizes &s, std::ostream *out)
{
    *out << s.contacts << " contacts, " << s.grasps << " grasps";
}

class RandomGrasps : public ::testing::TestWithParam<Sizes> { };

TEST_P(RandomGrasps, EpsilonL1AgreesWithTheFullHull)
{
    const auto [m, grasps] = GetParam();
    std::mt19937 rng(11 + m);
    int closures = 0;
    for (int i = 0; i < grasps; ++i) {
        const std::vector<Contact> c = randomGrasp(m, rng);
        QualityOptions o;
        o.friction = i % 2 ? 0.6 : 0.2; // low friction leaves some grasps open
        o.volume = false;
        o.linf = false;
        const auto q = evaluateGrasp(c, o);
        const double reference = fullHullEpsilon(c, o, q.forceClosure);
        EXPECT_NEAR(q.epsilonL1, reference, 1e-9 * reference) << m << " contacts, grasp " << i;
        EXPECT_EQ(q.volumeL1, 0.0);
        closures += q.forceClosure;
        if (i < 2) { // the full-hull path, taken when the volume is asked for, agrees too
            o.volume = true;
            const auto full = evaluateGrasp(c, o);
            EXPECT_NEAR(full.epsilonL1, reference, 1e-9 * reference);
            EXPECT_EQ(full.volumeL1 > 0.0, full.graspMatrixRank == 6 && m >= 3);
        }
    }
    EXPECT_GT(closures, 0);
    if (m <= 4) {
        EXPECT_LT(closures, grasps); // open grasps, epsilon 0, are among them
    }
}

INSTANTIATE_TEST_SUITE_P(Contacts, RandomGrasps,
    ::testing::Values(Sizes{ 3, 40 }, Sizes{ 4, 40 }, Sizes{ 6, 20 }, Sizes{ 8, 10 }, Sizes{ 14, 3 }));

TEST(EpsilonLinf, AgreesWithTheExplicitMinkowskiSum)
{
    std::mt19937 rng(17);
    int positive = 0, closures = 0;
    for (int trial = 0; trial < 40; ++trial) {
        const int k = trial % 2 ? 6 : 4; // 216 or 64 points in the explicit sum
        const std::vector<Contact> c = randomGrasp(3, rng);
        QualityOptions o;
        o.friction = 0.8;
        o.coneEdges = k;
        o.volume = false;
        const auto q = evaluateGrasp(c, o);
        ASSERT_TRUE(q.epsilonLinf);
        const auto [center, r] = defaultFrame(c);
        const auto w = gw::sim::primitiveWrenches(c, o.friction, k, center, r);
        const Eigen::MatrixXd sum = gw::test::minkowskiSum(w, k);
        const double reference = q.forceClosure ? std::max(0.0, independentEpsilon(sum)) : 0.0;
        EXPECT_NEAR(*q.epsilonLinf, reference, 1e-9 * reference) << trial;
        // Each contact may push with up to unit force, so the L-infinity space holds the L1 space:
        // positive exactly when the grasp is in force closure, and never below epsilon L1.
        EXPECT_EQ(reference > 0.0, q.forceClosure) << trial;
        EXPECT_GE(*q.epsilonLinf, q.epsilonL1 - 1e-12) << trial;
        positive += reference > 0.0;
        closures += q.forceClosure;
    }
    EXPECT_GT(positive, 5);
    EXPECT_LT(closures, 40); // grasps without force closure (epsilon 0) are among them
}

TEST(EpsilonLinf, TwoContactsSpanFiveDimensionsAndGiveZero)
{
    std::mt19937 rng(19);
    for (int trial = 0; trial < 5; ++trial) {
        std::vector<Contact> c = randomGrasp(2, rng);
        c[1] = gw::test::onSphere(-c[0].point, 0.03); // antipodal: closest to closing
        QualityOptions o;
        o.friction = 1.0;
        const auto q = evaluateGrasp(c, o);
        ASSERT_TRUE(q.epsilonLinf);
        EXPECT_EQ(*q.epsilonLinf, 0.0);
        const auto w = gw::sim::primitiveWrenches(c, 1.0, 8, q.center, q.torqueScale);
        // The explicit sum has no 6-D hull: the twist about the line through the contacts.
        EXPECT_TRUE(std::isnan(independentEpsilon(gw::test::minkowskiSum(w, 8))));
    }
}

TEST(EpsilonLinf, SixContactsLieBetweenAnInnerHullAndTheSupport)
{
    std::mt19937 rng(23);
    int computed = 0;
    for (int trial = 0; trial < 6; ++trial) {
        const std::vector<Contact> c = randomGrasp(6, rng);
        QualityOptions o;
        o.friction = 0.8;
        o.volume = false;
        const auto q = evaluateGrasp(c, o);
        ASSERT_TRUE(q.epsilonLinf);
        if (!q.forceClosure || *q.epsilonLinf == 0.0)
            continue;
        ++computed;
        const auto [center, r] = defaultFrame(c);
        const auto w = gw::sim::primitiveWrenches(c, o.friction, o.coneEdges, center, r);
        // Inner: the hull of the sum's support points along 300 directions; outer: the smallest
        // support value along 5000.
        std::mt19937 directions(5);
        Eigen::MatrixXd inner(6, 300);
        double outer = std::numeric_limits<double>::infinity();
        for (int s = 0; s < 5000; ++s) {
            const auto u = gw::test::randomDirection(directions);
            const auto p = gw::test::sumSupportPoint(w, o.coneEdges, u);
            outer = std::min(outer, u.dot(p));
            if (s < 300)
                inner.col(s) = p;
        }
        EXPECT_GE(*q.epsilonLinf, independentEpsilon(inner) - 1e-12) << trial;
        EXPECT_LE(*q.epsilonLinf, outer + 1e-12) << trial;
        EXPECT_GT(*q.epsilonLinf, 0.5 * outer) << trial;
    }
    EXPECT_GT(computed, 0);
}

class WarmStart : public ::testing::TestWithParam<double> { };

TEST_P(WarmStart, GivesTheColdValuesAlongSmallMoves)
{
    std::mt19937 rng(29);
    std::normal_distribution<double> g;
    std::vector<Contact> c = randomGrasp(8, rng);
    QualityOptions o;
    o.volume = false;
    o.linfMaxContacts = 8;
    gw::sim::QualityWarmStart warm;
    // Stale content only costs time: directions from elsewhere, facets naming points not there.
    warm.l1.assign(3, Eigen::Matrix<double, 6, 1>::Constant(1e3));
    warm.l1Facets.assign(2, { 0, 1, 2, 3, 4, 9 });
    for (int step = 0; step < 12; ++step) {
        for (Contact &x : c) { // a step of refinement: each contact slides about GetParam() m
            const Eigen::Vector3d u = (x.point + GetParam() * Eigen::Vector3d(g(rng), g(rng), g(rng))).normalized();
            x = gw::test::onSphere(u, 0.03);
        }
        const auto cold = evaluateGrasp(c, o);
        const auto warmed = evaluateGrasp(c, o, warm);
        ASSERT_TRUE(cold.forceClosure);
        EXPECT_NEAR(warmed.epsilonL1, cold.epsilonL1, 1e-12 * cold.epsilonL1) << step;
        EXPECT_NEAR(*warmed.epsilonLinf, *cold.epsilonLinf, 1e-12 * *cold.epsilonLinf) << step;
        EXPECT_FALSE(warm.l1.empty());
        EXPECT_FALSE(warm.l1Facets.empty());
        const auto w = gw::sim::primitiveWrenches(c, o.friction, o.coneEdges, cold.center, cold.torqueScale);
        EXPECT_NEAR(warmed.epsilonL1, independentEpsilon(w), 1e-9 * cold.epsilonL1) << step;
    }
}

// 0.01 mm keeps the inner hull's shape from step to step (it is reused without qhull), 0.3 mm
// changes it (the search runs from the last hull's directions).
INSTANTIATE_TEST_SUITE_P(Steps, WarmStart, ::testing::Values(1e-5, 3e-4));

} // namespace
