// The parametric study: the paper's grid, the table's layout and colours, Wilson's interval, Monte
// Carlo trials by seed, and real studies of the SDH's refined grasp of the golf ball: the same
// results on one worker or two, and a grasp that holds in place but not 5 cm away shows exactly
// those cells.
#include "sim/study/study.h"

#include "model/bodies/hand.h"
#include "model/bodies/object.h"

#include "sdh_golf_ball.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>

using namespace gw;

namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

sim::StudyResult outcome(const sim::StudyDefinition &d, const std::vector<bool> &passed)
{
    sim::StudyResult r;
    for (std::size_t i = 0; i < d.trials.size(); ++i) {
        sim::TrialResult t;
        t.perturbation = d.trials[i];
        t.ran = true;
        t.passed = passed[i];
        r.trials.push_back(t);
    }
    return r;
}

} // namespace

TEST(Study, ThePapersGridIsOneHundredTrials)
{
    const sim::StudyDefinition d = sim::paperStudy();
    ASSERT_EQ(d.trials.size(), 100u);
    EXPECT_TRUE(d.isGrid());
    EXPECT_EQ(d.xs, (std::vector<double>{ -0.05, -0.025, 0.0, 0.025, 0.05 }));
    EXPECT_EQ(d.ys, d.xs);
    ASSERT_EQ(d.angles.size(), 4u);
    EXPECT_DOUBLE_EQ(d.angles[3], -7.5 * kDegree);
    // y outermost, then x, then the angle
    EXPECT_EQ(d.trials[0].offset, Eigen::Vector3d(-0.05, -0.05, 0));
    EXPECT_DOUBLE_EQ(d.trials[1].angle, -2.5 * kDegree);
    EXPECT_EQ(d.trials[4].offset, Eigen::Vector3d(-0.025, -0.05, 0));
    EXPECT_EQ(d.trials[20].offset, Eigen::Vector3d(-0.05, -0.025, 0));
    EXPECT_EQ(d.trials[0].axis, Eigen::Vector3d::UnitZ());
    EXPECT_THROW(sim::gridStudy("bad", {}, { 0.0 }, { 0.0 }), std::invalid_argument);
    EXPECT_THROW(sim::gridStudy("bad", { 0.0 }, { 0.0 }, { 0.0 }, { 0.0 }), std::invalid_argument);
}

// Rows by y from the largest, columns by x from the smallest; green when every angle held, yellow
// with the one that failed, red with every one that failed.
TEST(Study, TableLayoutAndColours)
{
    const sim::StudyDefinition d = sim::gridStudy("t", { 0.0, 0.05 }, { -0.025, 0.025 }, { 0.0, -5 * kDegree });
    // trials: (y -2.5: x 0 [0, -5], x 5 [0, -5]), (y 2.5: x 0 [0, -5], x 5 [0, -5])
    const sim::StudyResult r = outcome(d, { true, true, true, false, false, false, true, true });
    const auto table = sim::studyTable(d, r);
    ASSERT_EQ(table.size(), 2u);
    ASSERT_EQ(table[0].size(), 2u);
    EXPECT_DOUBLE_EQ(table[0][0].y, 0.025);
    EXPECT_DOUBLE_EQ(table[0][1].x, 0.05);
    EXPECT_EQ(table[0][0].colour(), sim::StudyCell::Colour::Red);
    EXPECT_EQ(table[0][0].failedAngles, (std::vector<double>{ 0.0, -5 * kDegree }));
    EXPECT_EQ(table[0][1].colour(), sim::StudyCell::Colour::Green);
    EXPECT_EQ(table[1][0].colour(), sim::StudyCell::Colour::Green);
    EXPECT_EQ(table[1][1].colour(), sim::StudyCell::Colour::Yellow);
    EXPECT_EQ(table[1][1].failedAngles, (std::vector<double>{ -5 * kDegree }));
    EXPECT_EQ(table[1][1].trials, 2);
    EXPECT_EQ(sim::studyTableText(d, r),
        "y \\ x cm     0     5\n"
        "     2.5  0,-5    ok\n"
        "    -2.5    ok    -5\n"
        "a cell: ok when every angle held, else the angles (degrees) that failed\n"
        "5 of 8 held: 62.5 % (95 % interval 30.6-86.3 %)\n");
    sim::MonteCarloOptions mc;
    mc.count = 3;
    EXPECT_THROW(sim::studyTable(sim::monteCarloStudy(mc), r), std::invalid_argument);
}

TEST(Study, WilsonInterval)
{
    const sim::Interval a = sim::wilsonInterval(98, 100);
    EXPECT_DOUBLE_EQ(a.estimate, 0.98);
    EXPECT_NEAR(a.low, 0.929988, 1e-6);
    EXPECT_NEAR(a.high, 0.994498, 1e-6);
    const sim::Interval none = sim::wilsonInterval(0, 10);
    EXPECT_EQ(none.low, 0.0);
    EXPECT_NEAR(none.high, 0.277533, 1e-6);
    EXPECT_NEAR(sim::wilsonInterval(17, 100).low, 0.108936, 1e-6);
}

TEST(Study, MonteCarloTrialsComeFromTheirSeed)
{
    sim::MonteCarloOptions o;
    o.count = 200;
    o.seed = 4;
    const sim::StudyDefinition a = sim::monteCarloStudy(o), b = sim::monteCarloStudy(o);
    ASSERT_EQ(a.trials.size(), 200u);
    EXPECT_FALSE(a.isGrid());
    double sum = 0, squares = 0;
    for (std::size_t i = 0; i < a.trials.size(); ++i) {
        const sim::Perturbation &p = a.trials[i];
        EXPECT_EQ(p.offset, b.trials[i].offset);
        EXPECT_EQ(p.angle, b.trials[i].angle);
        EXPECT_NEAR(p.axis.norm(), 1.0, 1e-12);
        EXPECT_GE(p.frictionScale, 0.7);
        EXPECT_LE(p.frictionScale, 1.3);
        EXPECT_GE(p.massScale, 0.5);
        EXPECT_LE(p.massScale, 2.0);
        sum += p.offset.x();
        squares += p.offset.x() * p.offset.x();
    }
    const double mean = sum / 200, sigma = std::sqrt(squares / 200 - mean * mean);
    EXPECT_NEAR(sigma, o.positionSigma, 0.15 * o.positionSigma);
    o.seed = 5;
    EXPECT_NE(sim::monteCarloStudy(o).trials[0].offset, a.trials[0].offset);
    o.frictionSpread = 1.0;
    EXPECT_THROW(sim::monteCarloStudy(o), std::invalid_argument);
}

namespace {

/// The SDH's refined grasp of the golf ball, in the ball's frame.
struct SdhStudy : ::testing::Test {
    void SetUp() override
    {
        std::optional<test::SdhGolfBall> s = test::loadSdhGolfBall();
        if (!s)
            GTEST_SKIP() << "the shared hands and objects are not beside the project (" << test::kSdh << ")";
        hand = std::move(s->hand);
        ball = std::move(s->ball);
        const sim::GraspGeometry geometry(hand, ball);
        sim::RefinementOptions o;
        o.search = false;
        const sim::RefinementResult r
            = sim::refineGrasp(geometry, Eigen::Isometry3d::Identity(), s->open, s->closed, s->objectPose, o);
        ASSERT_TRUE(r.validation && r.validation->passed);
        grasp.handBase = s->objectPose.inverse() * r.handBase;
        grasp.start = r.preshape;
        grasp.closed = r.closed;
    }
    model::Hand hand;
    model::GraspObject ball;
    sim::StudyGrasp grasp;
};

} // namespace

TEST_F(SdhStudy, TheSameResultsOnOneWorkerOrTwo)
{
    const sim::StudyDefinition d = sim::gridStudy("small", { 0.0, 0.004 }, { 0.0, -0.004 }, { 0.0 }, { 1.0, 0.6 });
    ASSERT_EQ(d.trials.size(), 8u);
    const sim::StudyResult one = sim::runStudy(hand, ball, grasp, d, {}, 1);
    int calls = 0;
    const sim::StudyResult two = sim::runStudy(hand, ball, grasp, d, {}, 2, [&](int done, int total) {
        EXPECT_EQ(total, 8);
        EXPECT_GE(done, 1);
        ++calls;
        return true;
    });
    EXPECT_EQ(calls, 8);
    ASSERT_EQ(one.trials.size(), two.trials.size());
    for (std::size_t i = 0; i < one.trials.size(); ++i) {
        EXPECT_TRUE(one.trials[i].ran);
        EXPECT_EQ(one.trials[i].passed, two.trials[i].passed) << i;
        EXPECT_EQ(one.trials[i].maxTranslation, two.trials[i].maxTranslation) << i;
        EXPECT_EQ(one.trials[i].contacts, two.trials[i].contacts) << i;
    }
    EXPECT_TRUE(one.trials[0].passed) << one.trials[0].reason; // the nominal grasp as refined
}

TEST_F(SdhStudy, AGraspThatHoldsInPlaceButNotFiveCentimetresAwayShowsThoseCells)
{
    const sim::StudyDefinition d = sim::gridStudy("offset", { 0.0, 0.05 }, { 0.0, 0.05 }, { 0.0 });
    const sim::StudyResult r = sim::runStudy(hand, ball, grasp, d, {}, 2);
    const auto table = sim::studyTable(d, r);
    // rows y 5, 0; columns x 0, 5
    EXPECT_EQ(table[1][0].colour(), sim::StudyCell::Colour::Green) << r.trials[0].reason;
    EXPECT_EQ(table[1][1].colour(), sim::StudyCell::Colour::Yellow);
    EXPECT_EQ(table[0][0].colour(), sim::StudyCell::Colour::Yellow);
    EXPECT_EQ(table[0][1].colour(), sim::StudyCell::Colour::Yellow);
    EXPECT_EQ(r.passed(), 1);
    for (std::size_t i = 1; i < 4; ++i)
        EXPECT_FALSE(r.trials[i].reason.empty());
}

// When the hand re-aims at the object's new place, 5 cm away is the grasp made there: it holds.
TEST_F(SdhStudy, AHandThatReAimsHoldsWhereverTheObjectIs)
{
    sim::StudyDefinition d = sim::gridStudy("follow", { 0.05 }, { 0.05 }, { 0.0 });
    d.handFollows = true;
    const sim::StudyResult r = sim::runStudy(hand, ball, grasp, d, {}, 1);
    EXPECT_TRUE(r.trials[0].passed) << r.trials[0].reason;
}

TEST_F(SdhStudy, ACancelLeavesTheRestNotRun)
{
    const sim::StudyDefinition d = sim::gridStudy("cancel", { 0.0, 0.001, 0.002, 0.003 }, { 0.0 }, { 0.0 });
    const sim::StudyResult r = sim::runStudy(hand, ball, grasp, d, {}, 1, [](int done, int) { return done < 2; });
    EXPECT_TRUE(r.cancelled);
    EXPECT_EQ(r.ran(), 2);
    EXPECT_FALSE(r.trials[3].ran);
}

// What the grasp's validation keeps of a study: its rate, interval and trials, laid out again as
// TABLE I exactly as when it ran; a rerun replaces it, a revision is kept beside it.
TEST(Study, TheGraspKeepsItsStudies)
{
    const sim::StudyDefinition d = sim::paperStudy();
    std::vector<bool> passed(100, true);
    passed[3] = passed[4] = passed[5] = passed[57] = false;
    sim::StudyResult r = outcome(d, passed);
    r.trials[3].reason = "slipped at 0.3 s";
    r.trials[3].maxTranslation = 0.021;

    const model::StudyRecord record = sim::studyRecord(d, r, 0.0, "2026-12-18T13:00:00Z");
    EXPECT_EQ(record.name, "paper");
    EXPECT_EQ(record.kind, "grid");
    EXPECT_EQ(record.passed, 96);
    EXPECT_NEAR(record.low, 0.9016, 5e-5);
    EXPECT_NEAR(record.high, 0.9843, 5e-5);
    ASSERT_EQ(record.trials.size(), 100u);
    EXPECT_EQ(record.trials[3].reason, "slipped at 0.3 s");

    const auto [definition, result] = sim::studyFromRecord(record);
    EXPECT_EQ(definition.xs, d.xs);
    EXPECT_EQ(definition.ys, d.ys);
    EXPECT_EQ(definition.angles, d.angles);
    EXPECT_EQ(sim::studyTableText(definition, result), sim::studyTableText(d, r));

    // A grasp never validated takes the nominal trial's validation only when the study has one.
    model::Grasp g;
    EXPECT_FALSE(sim::storeStudy(g, record, r, {}));
    EXPECT_FALSE(g.validation);
    const auto nominal = std::find_if(r.trials.begin(), r.trials.end(),
        [](const sim::TrialResult &t) { return t.perturbation.offset.isZero() && t.perturbation.angle == 0.0; });
    ASSERT_NE(nominal, r.trials.end());
    auto held = std::make_shared<sim::ValidationResult>();
    held->passed = true;
    held->maxTranslation = 0.0008;
    nominal->validation = held;
    ASSERT_TRUE(sim::storeStudy(g, record, r, {}));
    ASSERT_TRUE(g.validation);
    EXPECT_TRUE(g.validation->passed);
    EXPECT_DOUBLE_EQ(g.validation->maxTranslation, 0.0008);
    ASSERT_EQ(g.validation->studies.size(), 1u);

    model::StudyRecord rerun = record;
    rerun.time = "2026-12-18T14:00:00Z";
    ASSERT_TRUE(sim::storeStudy(g, rerun, r, {}));
    ASSERT_EQ(g.validation->studies.size(), 1u);
    EXPECT_EQ(g.validation->studies[0].time, "2026-12-18T14:00:00Z");
    ASSERT_TRUE(sim::storeStudy(g, sim::studyRecord(d, r, 0.003, "2026-12-18T14:01:00Z"), r, {}));
    ASSERT_EQ(g.validation->studies.size(), 2u);
    EXPECT_DOUBLE_EQ(g.validation->studies[1].palmOffset, 0.003);
}
