// Grasp quality and force refinement, medians over random grasps of a sphere. Epsilon over L1 for
// 3, 8 and 14 contacts beside its baseline in the same process, what GraspIt! does: one plain qhull
// of all the wrenches, read for epsilon and volume. Then epsilon over L-infinity for 4 and 6
// contacts, a refinement-like sequence of small moves with and without a warm start, and force
// refinement for 3 and 5 contacts.
#include "bench_support.h"
#include "sim/physics/allocator.h"
#include "sim/quality/force_optimization.h"
#include "sim/quality/grasp_quality.h"

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>

using namespace gw::sim;

namespace {

using gw::bench::medianCpuMicros;

std::vector<Contact> randomGrasp(int m, std::mt19937 &rng)
{
    std::normal_distribution<double> g;
    std::vector<Contact> c;
    for (int i = 0; i < m; ++i) {
        const Eigen::Vector3d u = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
        c.push_back({ 0.03 * u, -u });
    }
    return c;
}

/// The baseline: the primitive wrenches and one qhull of all of them ("Qt"), its smallest facet
/// offset and its volume, as GraspIt! computes its grasp wrench space and epsilon.
double plainHullEpsilon(const std::vector<Contact> &c, const QualityOptions &o)
{
    Eigen::Vector3d center = Eigen::Vector3d::Zero();
    for (const Contact &x : c)
        center += x.point;
    center /= double(c.size());
    double r = 0.0;
    for (const Contact &x : c)
        r = std::max(r, (x.point - center).norm());
    const auto w = primitiveWrenches(c, o.friction, o.coneEdges, center, r);
    std::vector<coordT> coordinates(w.data(), w.data() + w.size());
    qhT context;
    qhT *qh = &context;
    FILE *quiet = std::fopen("/dev/null", "w");
    qh_zero(qh, quiet);
    char options[] = "qhull Qt";
    double epsilon = 0.0;
    if (qh_new_qhull(qh, 6, static_cast<int>(w.cols()), coordinates.data(), False, options, nullptr, quiet) == 0) {
        epsilon = std::numeric_limits<double>::infinity();
        facetT *facet;
        FORALLfacets
        {
            epsilon = std::min(epsilon, -facet->offset);
        }
        qh_getarea(qh, qh->facet_list);
    }
    qh_freeqhull(qh, !qh_ALL);
    int curlong = 0, totlong = 0;
    qh_memfreeshort(qh, &curlong, &totlong);
    std::fclose(quiet);
    return std::max(0.0, epsilon);
}

/// Each contact of a 30 mm sphere grasp slid by about `step` metres.
void nudge(std::vector<Contact> &c, double step, std::mt19937 &rng)
{
    std::normal_distribution<double> g;
    for (Contact &x : c) {
        const Eigen::Vector3d u = (x.point + step * Eigen::Vector3d(g(rng), g(rng), g(rng))).normalized();
        x = { 0.03 * u, -u };
    }
}

} // namespace

int main(int argc, char **argv)
{
    gw::sim::tuneAllocatorForSolvers(); // as the application does at start (sim/physics/allocator.h)
    const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
    std::mt19937 rng(9);
    std::printf("medians of thread CPU time over random grasps of a 30 mm sphere, friction 0.5,"
                " 8 cone edges\n");
    std::printf("epsilon L1: baseline = one plain qhull of all m k wrenches (GraspIt!'s way);\n"
                "  ours = evaluateGrasp without volume and L-infinity (rank, LP, search)\n");
    for (int m : { 3, 8, 14 }) {
        const int runs = quick ? 3 : (m == 14 ? 30 : 200);
        std::vector<std::vector<Contact>> grasps;
        for (int i = 0; i < runs; ++i)
            grasps.push_back(randomGrasp(m, rng));
        QualityOptions o;
        o.linf = false;
        o.volume = false;
        int closures = 0;
        double worst = 0.0; // largest relative difference between the two epsilons
        std::vector<double> base(runs), ours(runs);
        const double tBase = medianCpuMicros(runs, [&](int i) { base[i] = plainHullEpsilon(grasps[i], o); });
        const double tOurs = medianCpuMicros(runs, [&](int i) {
            const GraspQuality q = evaluateGrasp(grasps[i], o);
            closures += q.forceClosure;
            ours[i] = q.epsilonL1;
        });
        QualityOptions withVolume = o;
        withVolume.volume = true;
        const double tVolume = medianCpuMicros(runs, [&](int i) { evaluateGrasp(grasps[i], withVolume); });
        for (int i = 0; i < runs; ++i)
            if (ours[i] > 0.0)
                worst = std::max(worst, std::abs(ours[i] - base[i]) / base[i]);
        std::printf("epsilon L1, %2d contacts: baseline %9.1f us, ours %8.1f us, ratio %6.1f x"
                    " (with volume %9.1f us; closure in %d of %d; largest difference %.1e)\n",
            m, tBase, tOurs, tBase / tOurs, tVolume, closures, runs, worst);
    }
    // L-infinity: grasps in force closure only (others stop at the LP). Its space, the sum of the
    // contacts' edge hulls at unit normal force each, holds the origin in some of them only.
    for (int m : { 4, 6 }) {
        const int runs = quick ? 3 : (m == 6 ? 60 : 100);
        std::vector<std::vector<Contact>> closed, positive;
        QualityOptions l1;
        l1.volume = false;
        l1.linf = false;
        QualityOptions linf = l1;
        linf.linf = true;
        while (static_cast<int>(closed.size()) < runs) {
            const std::vector<Contact> c = randomGrasp(m, rng);
            const GraspQuality q = evaluateGrasp(c, linf);
            if (!q.forceClosure)
                continue;
            closed.push_back(c);
            if (*q.epsilonLinf > 0.0)
                positive.push_back(c);
        }
        const auto timeOf = [&](const std::vector<std::vector<Contact>> &set, const QualityOptions &o) {
            return set.empty()
                ? 0.0
                : medianCpuMicros(static_cast<int>(set.size()), [&](int i) { evaluateGrasp(set[i], o); });
        };
        std::printf("epsilon L1 and L-inf, %d contacts: %8.1f us over %d grasps in closure (L1 "
                    "alone %7.1f us); %8.1f us over the %zu with L-inf > 0 (L1 alone %7.1f us)\n",
            m, timeOf(closed, linf), runs, timeOf(closed, l1), timeOf(positive, linf), positive.size(),
            timeOf(positive, l1));
    }
    // Refinement: one grasp moved by small steps, each evaluated cold and with the warm start.
    struct Sequence {
        int contacts;
        bool linf;
        double step; // metres each contact slides
    };
    for (const Sequence &run : { Sequence{ 8, false, 3e-5 }, Sequence{ 8, false, 3e-4 }, Sequence{ 4, true, 3e-5 },
             Sequence{ 4, true, 3e-4 } }) {
        const int steps = quick ? 3 : 200;
        std::vector<std::vector<Contact>> sequence;
        std::vector<Contact> c;
        do
            c = randomGrasp(run.contacts, rng);
        while (!evaluateGrasp(c).forceClosure);
        for (int i = 0; i < steps; ++i) {
            nudge(c, run.step, rng);
            sequence.push_back(c);
        }
        QualityOptions o;
        o.volume = false;
        o.linf = run.linf;
        const double cold = medianCpuMicros(steps, [&](int i) { evaluateGrasp(sequence[i], o); });
        QualityWarmStart warm;
        const double warmed = medianCpuMicros(steps, [&](int i) { evaluateGrasp(sequence[i], o, warm); });
        std::printf("refinement, %d contacts, %-12s, steps of %.2f mm: cold %8.1f us, warm %8.1f "
                    "us, ratio %.2f x\n",
            run.contacts, run.linf ? "L1 and L-inf" : "L1", run.step * 1e3, cold, warmed, cold / warmed);
    }
    for (int m : { 3, 5 }) {
        const int runs = quick ? 3 : 500;
        std::vector<ForceProblem> problems;
        for (int i = 0; i < runs; ++i) {
            ForceProblem p;
            for (const Contact &c : randomGrasp(m, rng))
                p.contacts.push_back({ c.point, c.normal, 1.0, 10.0 });
            p.externalWrench = gravityWrench(0.1, Eigen::Vector3d::Zero());
            problems.push_back(p);
        }
        int feasible = 0;
        const double t = medianCpuMicros(runs, [&](int i) { feasible += optimizeForces(problems[i]).feasible; });
        std::printf("force refinement, %d contacts: %7.1f us (feasible in %d of %d)\n", m, t, feasible, runs);
    }
    return 0;
}
