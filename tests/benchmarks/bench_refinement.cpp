// The refinement manager's speed on the paper's hand (Schunk SDH) and the YCB golf ball from
// ../shared/data: closing the fingers, 3 simulated seconds of validation at 1 kHz against real
// time (the baseline the issue names: validation must run at least 6 times faster), and a whole
// refinement.
#include "bench_support.h"
#include "physics/collision_shapes.h"
#include "sdh_golf_ball.h"
#include "sim/physics/allocator.h"
#include "sim/physics/grasp_closing.h"
#include "sim/refinement/refinement.h"
#include "sim/validation/validation.h"

#include "model/bodies/hand.h"
#include "model/bodies/object.h"

#include <cstdio>
#include <cstring>
#include <random>

using namespace gw;

int main(int argc, char **argv)
{
    gw::sim::tuneAllocatorForSolvers(); // as the application does at start (sim/physics/allocator.h)
    const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
    const std::optional<test::SdhGolfBall> setup = test::loadSdhGolfBall();
    if (!setup) {
        std::printf("skipped: the shared hands and objects are not beside the project\n");
        return 0;
    }
    const model::Hand &hand = setup->hand;
    const model::GraspObject &ball = setup->ball;
    const Eigen::VectorXd &open = setup->open, &closed = setup->closed;
    const Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
    const Eigen::Isometry3d objectPose = setup->objectPose;
    const sim::GraspGeometry geometry(hand, ball);

    const int runs = quick ? 2 : 50;
    sim::ClosingResult closing;
    const double close = bench::medianMicros(
        runs, [&](int) { closing = sim::closeFingers(geometry, base, open, closed, objectPose); });
    std::printf("closing the SDH on the golf ball: %8.1f us (%zu contacts)\n", close, closing.contacts.size());

    // GJK's support queries on the golf ball's hull (the 8,194 scanned vertices kept to 256): the
    // simulation's, which climb the hull's edges, against Bullet's pass over every vertex of the
    // same points. They were a third of the validation's time before the climb.
    {
        const sim::ShapeSet shapes
            = sim::makeLinkShape(ball.model->links().at(static_cast<std::size_t>(ball.model->rootLink())));
        const auto *climbing = dynamic_cast<const btConvexHullShape *>(shapes.compound->getChildShape(0));
        const btConvexHullShape plain(
            &climbing->getUnscaledPoints()[0].x(), climbing->getNumPoints(), sizeof(btVector3));
        std::vector<btVector3> dirs;
        std::mt19937 rng(3);
        std::normal_distribution<double> n;
        for (int i = 0; i < 4096; ++i)
            dirs.emplace_back(n(rng), n(rng), n(rng));
        auto queries = [&](const btConvexShape &shape) {
            return bench::medianCpuMicros(quick ? 3 : 51,
                       [&](int) {
                           for (const btVector3 &d : dirs)
                               bench::keep(shape.localGetSupportVertexWithoutMarginNonVirtual(d));
                       })
                * 1000.0 / double(dirs.size());
        };
        const double climb = queries(*climbing), pass = queries(plain);
        std::printf("support query on the golf ball's hull (%d vertices): %6.1f ns climbing, %6.1f ns Bullet's pass "
                    "over every vertex: %.1fx\n",
            climbing->getNumPoints(), climb, pass, pass / climb);
    }

    sim::ValidationOptions o;
    if (quick)
        o.hold = o.shakeDuration = 0.0;
    const std::vector<double> forces(closing.contacts.size(), 8.0);
    sim::ValidationResult v;
    const double validation = bench::medianMicros(quick ? 1 : 7,
        [&](int) { v = sim::validateGrasp(hand, base, closing.q, closing.contacts, forces, ball, objectPose, o); });
    // The same on the thread's CPU clock, every direction on this thread (one job): on a shared
    // machine, without the time others held the core; what the validation costs of one core.
    sim::ValidationOptions one = o;
    one.jobs = 1;
    const double validationCpu = bench::medianCpuMicros(quick ? 1 : 7,
        [&](int) { v = sim::validateGrasp(hand, base, closing.q, closing.contacts, forces, ball, objectPose, one); });
    std::printf(
        "validation in %zu directions of gravity, %.1f simulated s at 1 kHz: %8.1f ms on %d jobs = %.1fx faster than "
        "real time (%s, %d steps, %.1f us a step); CPU time of one core %.1f ms = %.1fx\n",
        v.directions.size(), v.simulatedSeconds, validation / 1000.0, o.jobs, v.simulatedSeconds * 1e6 / validation,
        v.passed ? "passed" : v.reason.c_str(), v.steps, validation / v.steps, validationCpu / 1000.0,
        v.simulatedSeconds * 1e6 / validationCpu);
    // The baseline in the same process: the paper's single lift.
    sim::ValidationOptions down = one;
    down.directions = sim::GravityDirections::Down;
    sim::ValidationResult d;
    const double downCpu = bench::medianCpuMicros(quick ? 1 : 7,
        [&](int) { d = sim::validateGrasp(hand, base, closing.q, closing.contacts, forces, ball, objectPose, down); });
    std::printf("the paper's single lift, %.1f simulated s: CPU time %.1f ms; six directions cost %.2fx of it\n",
        d.simulatedSeconds, downCpu / 1000.0, validationCpu / downCpu);

    sim::RefinementOptions ro;
    ro.validate = !quick;
    Eigen::Isometry3d offCentre = base;
    offCentre.translation().x() += 0.006;
    sim::RefinementResult r;
    const double refine = bench::medianMicros(
        quick ? 1 : 5, [&](int) { r = sim::refineGrasp(geometry, offCentre, open, closed, objectPose, ro); });
    std::printf("refinement from 6 mm off centre: %8.1f ms (%d closings, epsilon %.4f -> %.4f)\n", refine / 1000.0,
        r.evaluations, r.before.epsilonL1, r.after.epsilonL1);
    return 0;
}
