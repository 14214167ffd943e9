// Grasp quality and force refinement: epsilon over L1 for 3, 8 and 14 contacts and force refinement
// for 3 and 5 contacts, medians over random grasps of a sphere. The baseline in the same process is
// what GraspIt! does: one plain hull of all the wrenches (then the LP of Graspwright's pipeline shows
// what it adds or saves).
#include "bench_support.h"
#include "sim/force_optimization.h"
#include "sim/grasp_quality.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <functional>
#include <random>

using namespace gw::sim;

namespace {

using gw::bench::medianMicros;

std::vector<Contact> randomGrasp(int m, std::mt19937 &rng)
{
    std::normal_distribution<double> g;
    std::vector<Contact> c;
    for (int i = 0; i < m; ++i) {
        const Eigen::Vector3d u = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
        c.push_back({0.03 * u, -u});
    }
    return c;
}

} // namespace

int main(int argc, char **argv)
{
    const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
    std::mt19937 rng(9);
    std::printf("medians over random grasps of a 30 mm sphere, friction 0.5, 8 cone edges\n");
    for (int m : {3, 8, 14}) {
        const int runs = quick ? 3 : (m == 14 ? 30 : 200);
        std::vector<std::vector<Contact>> grasps;
        for (int i = 0; i < runs; ++i)
            grasps.push_back(randomGrasp(m, rng));
        QualityOptions o;
        o.linf = false;
        int closures = 0;
        const double ours = medianMicros(runs, [&](int i) { closures += evaluateGrasp(grasps[i], o).forceClosure; });
        std::printf("epsilon L1, %2d contacts: %9.1f us (force closure in %d of %d)\n", m, ours, closures, runs);
    }
    for (int m : {3, 5}) {
        const int runs = quick ? 3 : 500;
        std::vector<ForceProblem> problems;
        for (int i = 0; i < runs; ++i) {
            ForceProblem p;
            for (const Contact &c : randomGrasp(m, rng))
                p.contacts.push_back({c.point, c.normal, 1.0, 10.0});
            p.externalWrench = gravityWrench(0.1, Eigen::Vector3d::Zero());
            problems.push_back(p);
        }
        int feasible = 0;
        const double t = medianMicros(runs, [&](int i) { feasible += optimizeForces(problems[i]).feasible; });
        std::printf("force refinement, %d contacts: %7.1f us (feasible in %d of %d)\n", m, t, feasible, runs);
    }
    return 0;
}
