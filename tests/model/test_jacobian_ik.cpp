// Jacobians against finite differences, and IK round trips: targets from FK of random
// configurations, solved from another start.
#include "model/io/urdf_import.h"
#include "model/kinematics/inverse_kinematics.h"
#include "model/kinematics/jacobian.h"
#include "model/kinematics/kinematics.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <random>

using namespace gw::model;
namespace fs = std::filesystem;

namespace {

std::shared_ptr<const KinematicModel> load(const std::string &relative, bool shared)
{
    const fs::path file = shared ? fs::path(GW_SHARED_DATA) / "hands" / relative : fs::path(GW_RESOURCES) / relative;
    if (!fs::exists(file))
        return nullptr;
    return importUrdf(file).model;
}

Eigen::VectorXd randomWithinLimits(const KinematicModel &m, std::mt19937 &rng)
{
    Eigen::VectorXd q(m.nq());
    const Eigen::VectorXd lo = m.lowerLimits(), hi = m.upperLimits();
    for (int i = 0; i < q.size(); ++i)
        q[i] = std::uniform_real_distribution<double>(
            std::isfinite(lo[i]) ? lo[i] : -3, std::isfinite(hi[i]) ? hi[i] : 3)(rng);
    return q;
}

void expectJacobianMatchesFiniteDifferences(const KinematicModel &m, int link, const Eigen::Vector3d &point)
{
    std::mt19937 rng(7);
    KinematicState s(m);
    for (int trial = 0; trial < 20; ++trial) {
        const Eigen::VectorXd q = randomWithinLimits(m, rng);
        forwardKinematics(m, s, q);
        const auto jac = linkJacobian(m, s, link, point);
        const Eigen::Isometry3d pose0 = s.linkPoses[link];
        const double h = 1e-7;
        for (int c = 0; c < m.nq(); ++c) {
            Eigen::VectorXd qh = q;
            qh[c] += h;
            KinematicState sh(m);
            forwardKinematics(m, sh, qh);
            const Eigen::Vector3d dp = (sh.linkPoses[link] * point - pose0 * point) / h;
            const Eigen::AngleAxisd dr(sh.linkPoses[link].linear() * pose0.linear().transpose());
            const Eigen::Vector3d dw = dr.axis() * dr.angle() / h;
            EXPECT_NEAR((jac.block<3, 1>(0, c) - dp).norm(), 0.0, 1e-6) << "linear, column " << c;
            EXPECT_NEAR((jac.block<3, 1>(3, c) - dw).norm(), 0.0, 1e-6) << "angular, column " << c;
        }
    }
}

TEST(Jacobian, TridentFingertipMatchesFiniteDifferences)
{
    const auto m = load("hands/trident/trident.urdf", false);
    // finger 2's base turns through the mimic of the knuckle: its column is the mimic's
    expectJacobianMatchesFiniteDifferences(*m, m->linkIndex("finger_2_tip"), Eigen::Vector3d(0.003, -0.002, 0.001));
    expectJacobianMatchesFiniteDifferences(*m, m->linkIndex("thumb_tip"), Eigen::Vector3d::Zero());
}

TEST(Jacobian, FloatingAndPlanarJointsMatchFiniteDifferences)
{
    KinematicModel m;
    Link a, b, c;
    a.name = "a";
    b.name = "b";
    c.name = "c";
    m.addLink(a);
    m.addLink(b);
    m.addLink(c);
    Joint free;
    free.name = "free";
    free.type = JointType::Floating;
    free.parentLink = 0;
    free.childLink = 1;
    free.origin.translation() = Eigen::Vector3d(0.1, 0.2, 0.3);
    m.addJoint(free);
    Joint planar;
    planar.name = "planar";
    planar.type = JointType::Planar;
    planar.axis = Eigen::Vector3d(0, 1, 1).normalized();
    planar.parentLink = 1;
    planar.childLink = 2;
    m.addJoint(planar);
    m.finalize();
    ASSERT_EQ(m.nq(), 9);
    expectJacobianMatchesFiniteDifferences(m, 2, Eigen::Vector3d(0.05, -0.02, 0.1));
}

struct Hand {
    const char *file;
    bool shared;
};

class IkRoundTrip : public ::testing::TestWithParam<Hand> { };

TEST_P(IkRoundTrip, ThousandRandomFingertipTargets)
{
    const auto m = load(GetParam().file, GetParam().shared);
    if (!m)
        GTEST_SKIP() << "not found: " << GetParam().file;
    const std::vector<int> tips = m->leafLinks();
    std::mt19937 rng(2026);
    KinematicState s(*m);
    int successes = 0;
    double worst = 0.0;
    const int cases = 1000;
    for (int i = 0; i < cases; ++i) {
        forwardKinematics(*m, s, randomWithinLimits(*m, rng));
        std::vector<IkTarget> targets;
        for (int tip : tips)
            targets.push_back({ tip, Eigen::Vector3d::Zero(), s.linkPoses[tip].translation(), std::nullopt });
        const IkResult r = solveIk(*m, randomWithinLimits(*m, rng), targets);
        const double residual = *std::max_element(r.residuals.begin(), r.residuals.end());
        successes += r.success && residual <= 1e-4;
        worst = std::max(worst, residual);
    }
    EXPECT_GE(successes, 990) << "worst residual " << worst << " m";
    RecordProperty("successes", successes);
}

INSTANTIATE_TEST_SUITE_P(Hands, IkRoundTrip,
    ::testing::Values(Hand{ "hands/trident/trident.urdf", false },
        Hand{ "allegro_hand/allegro_hand_description/allegro_hand_description_right.urdf", true },
        Hand{ "schunk_sdh/schunk_description/urdf/sdh/sdh_expanded.urdf", true }),
    [](const auto &info) {
        return std::string(info.index == 0 ? "Trident" : info.index == 1 ? "Allegro" : "SchunkSdh");
    });

TEST(Ik, WrongStartSizeAndBadTargetsAreRefused)
{
    const auto m = load("hands/trident/trident.urdf", false);
    try {
        solveIk(*m, Eigen::VectorXd::Zero(3), {});
        FAIL();
    } catch (const std::invalid_argument &e) {
        EXPECT_STREQ(e.what(), "solveIk: start configuration size: expected 7, got 3");
    }
    std::vector<IkTarget> nan{ { m->linkIndex("thumb_tip"), Eigen::Vector3d::Zero(),
        Eigen::Vector3d(std::nan(""), 0, 0), std::nullopt } };
    try {
        solveIk(*m, Eigen::VectorXd::Zero(7), nan);
        FAIL();
    } catch (const std::invalid_argument &e) {
        EXPECT_STREQ(e.what(), "solveIk: the target for link 'thumb_tip' is not finite");
    }
}

TEST(Ik, UnreachableTargetReportsItsResidual)
{
    const auto m = load("hands/trident/trident.urdf", false);
    const int thumb = m->linkIndex("thumb_tip");
    std::vector<IkTarget> far{ { thumb, Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 1.0), std::nullopt } };
    IkOptions options;
    options.restarts = 2;
    const IkResult r = solveIk(*m, Eigen::VectorXd::Zero(7), far, options);
    EXPECT_FALSE(r.success);
    // fully stretched, the thumb tip is 0.249 m from the palm: the rest is the residual
    EXPECT_NEAR(r.residuals[0], 1.0 - 0.249, 2e-3);
}

TEST(Ik, NormalTargetAlignsTheFingertip)
{
    const auto m = load("hands/trident/trident.urdf", false);
    const int tip = m->linkIndex("finger_1_tip");
    KinematicState s(*m);
    Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
    q << 0.3, 0.4, 0.6, 0, 0, 0, 0;
    forwardKinematics(*m, s, q);
    IkTarget t{ tip, Eigen::Vector3d::Zero(), s.linkPoses[tip].translation(),
        Eigen::Vector3d(s.linkPoses[tip].linear() * Eigen::Vector3d::UnitX()) };
    t.normalInLink = Eigen::Vector3d::UnitX();
    const IkResult r = solveIk(*m, Eigen::VectorXd::Zero(7), std::span(&t, 1));
    EXPECT_TRUE(r.success);
    EXPECT_LT(r.normalErrors[0], 1e-3);
}

} // namespace
