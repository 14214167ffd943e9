// Grasp quality against analytic cases, and epsilon against an independent estimate from the support
// function of the wrench hull.
#include "sim/grasp_quality.h"

#include <gtest/gtest.h>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include <Eigen/Geometry>

#include <numbers>
#include <random>

using gw::sim::Contact;
using gw::sim::QualityOptions;
using gw::sim::evaluateGrasp;

namespace {

/// A contact on a sphere of radius r about the origin, its normal pointing to the centre.
Contact onSphere(const Eigen::Vector3d &direction, double r = 0.02)
{
    const Eigen::Vector3d u = direction.normalized();
    return {r * u, -u};
}

TEST(GraspQuality, ConeEdgesFollowTheConvention)
{
    const std::vector<Contact> c{{Eigen::Vector3d(0, 0, 0.1), Eigen::Vector3d::UnitZ()}};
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
    const std::vector<Contact> c{onSphere({1, 0, 0}), onSphere({-0.5, 0.8660254037844386, 0}),
                                 onSphere({-0.5, -0.8660254037844386, 0})};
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
    const std::vector<Contact> c{onSphere({1, 0, 0}), onSphere({-1, 0, 0})};
    QualityOptions o;
    o.friction = 1.0;
    const auto q = evaluateGrasp(c, o);
    EXPECT_FALSE(q.forceClosure);
    EXPECT_EQ(q.epsilonL1, 0.0);
}

/// Epsilon computed here, apart from the library: qhull's reentrant C interface called directly with
/// other options (exact arithmetic checks, no triangulation), then the distance from the origin to every
/// facet's hyperplane recomputed from its normal and one of its vertices.
double independentEpsilon(const Eigen::Matrix<double, 6, Eigen::Dynamic> &w)
{
    std::vector<coordT> coordinates(w.data(), w.data() + w.size());
    qhT context;
    qhT *qh = &context;
    FILE *quiet = std::fopen("/dev/null", "w");
    qh_zero(qh, quiet);
    char options[] = "qhull Qx";
    double epsilon = std::numeric_limits<double>::infinity();
    if (qh_new_qhull(qh, 6, static_cast<int>(w.cols()), coordinates.data(), False, options, nullptr, quiet) == 0) {
        facetT *facet;
        FORALLfacets {
            const vertexT *v = static_cast<vertexT *>(facet->vertices->e[0].p);
            double d = 0.0;
            for (int i = 0; i < 6; ++i)
                d += facet->normal[i] * v->point[i];
            epsilon = std::min(epsilon, d);
        }
    }
    qh_freeqhull(qh, !qh_ALL);
    int curlong = 0, totlong = 0;
    qh_memfreeshort(qh, &curlong, &totlong);
    std::fclose(quiet);
    return epsilon;
}

/// From outside: epsilon is at most the support value max_j u . w_j in every direction u.
double smallestSupport(const Eigen::Matrix<double, 6, Eigen::Dynamic> &w, int samples)
{
    std::mt19937 rng(3);
    std::normal_distribution<double> g;
    double best = std::numeric_limits<double>::infinity();
    for (int s = 0; s < samples; ++s) {
        Eigen::Matrix<double, 6, 1> u;
        for (int i = 0; i < 6; ++i)
            u[i] = g(rng);
        u.normalize();
        best = std::min(best, (u.transpose() * w).maxCoeff());
    }
    return best;
}

class SymmetricGrasp : public ::testing::TestWithParam<int> {};

TEST_P(SymmetricGrasp, EpsilonMatchesAnIndependentHull)
{
    std::vector<Contact> c;
    if (GetParam() == 6) {
        for (int a = 0; a < 3; ++a)
            for (double s : {1.0, -1.0})
                c.push_back(onSphere(s * Eigen::Vector3d::Unit(a)));
    } else {
        for (const Eigen::Vector3d &d : {Eigen::Vector3d(1, 1, 1), Eigen::Vector3d(1, -1, -1), Eigen::Vector3d(-1, 1, -1),
                                         Eigen::Vector3d(-1, -1, 1)})
            c.push_back(onSphere(d));
    }
    QualityOptions o;
    o.friction = 0.4;
    const auto q = evaluateGrasp(c, o);
    ASSERT_TRUE(q.forceClosure);
    const auto w = gw::sim::primitiveWrenches(c, 0.4, 8, q.center, q.torqueScale);
    EXPECT_NEAR(q.epsilonL1, independentEpsilon(w), 1e-12);
    EXPECT_LE(q.epsilonL1, smallestSupport(w, 20000) + 1e-12);
    EXPECT_FALSE(q.epsilonLinf); // more contacts than the L-infinity hull is computed for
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
            c.push_back(onSphere({g(rng), g(rng), g(rng)}));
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
    const std::vector<Contact> c{{Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 2)}};
    try {
        evaluateGrasp(c);
        FAIL();
    } catch (const std::invalid_argument &e) {
        EXPECT_STREQ(e.what(), "grasp quality: the normal of contact 0 is not unit length");
    }
    QualityOptions o;
    o.coneEdges = 2;
    EXPECT_THROW(evaluateGrasp(std::vector<Contact>{onSphere({1, 0, 0})}, o), std::invalid_argument);
}

} // namespace
