// FK, Jacobians and fingertip IK: Graspwright against Orocos KDL on the same chains, and the load
// time of a hand with its meshes. Prints medians and ratios (KDL time / Graspwright time).
#include "bench_support.h"
#include "cli/kdl_ik.h"

#include "model/bodies/hand.h"
#include "model/kinematics/inverse_kinematics.h"
#include "model/kinematics/jacobian.h"
#include "model/kinematics/kinematics.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <random>

using namespace gw;
namespace fs = std::filesystem;

namespace {

using gw::bench::medianMicros;

Eigen::VectorXd randomQ(const model::KinematicModel &m, std::mt19937 &rng)
{
    Eigen::VectorXd q(m.nq());
    const Eigen::VectorXd lo = m.lowerLimits(), hi = m.upperLimits();
    for (int c = 0; c < q.size(); ++c)
        q[c] = std::uniform_real_distribution<double>(
            std::isfinite(lo[c]) ? lo[c] : -3, std::isfinite(hi[c]) ? hi[c] : 3)(rng);
    return q;
}

volatile double g_sink = 0; // keeps the measured work from being optimised away

void benchHand(const char *label, const fs::path &file, int runs)
{
    if (!fs::exists(file)) {
        std::printf("%-10s skipped: %s not found\n", label, file.c_str());
        return;
    }
    const model::Hand hand = model::loadHand(file);
    const model::KinematicModel &m = *hand.model;
    std::vector<model::IkTarget> targets;
    for (const model::Finger &f : hand.fingers)
        targets.push_back({ f.tipLink, f.contactPoint, Eigen::Vector3d::Zero(), std::nullopt });
    app::KdlFingertipSolver kdl(m, targets);
    std::mt19937 rng(42);
    std::vector<Eigen::VectorXd> configurations, starts;
    for (int i = 0; i < runs; ++i) {
        configurations.push_back(randomQ(m, rng));
        starts.push_back(randomQ(m, rng));
    }
    model::KinematicState s(m);
    std::vector<Eigen::Vector3d> points;

    const double fkOurs = medianMicros(runs, [&](int i) {
        model::forwardKinematics(m, s, configurations[i]);
        g_sink = g_sink + s.linkPoses.back().translation().x();
    });
    const double fkKdl = medianMicros(runs, [&](int i) {
        kdl.forward(configurations[i], points);
        g_sink = g_sink + points.back().x();
    });
    const double jOurs = medianMicros(runs, [&](int i) {
        model::forwardKinematics(m, s, configurations[i]);
        for (const model::IkTarget &t : targets)
            g_sink = g_sink + model::linkJacobian(m, s, t.link, t.pointInLink).sum();
    });
    const double jKdl = medianMicros(runs, [&](int i) { g_sink = g_sink + kdl.jacobians(configurations[i]); });

    // IK: targets from FK of random configurations, solved from other random configurations.
    std::vector<std::vector<model::IkTarget>> problems;
    for (int i = 0; i < runs; ++i) {
        model::forwardKinematics(m, s, configurations[i]);
        auto t = targets;
        for (model::IkTarget &target : t)
            target.position = s.linkPoses[target.link] * target.pointInLink;
        problems.push_back(std::move(t));
    }
    // Both get the same number of random restarts (Graspwright's default).
    const int restarts = model::IkOptions{}.restarts;
    int okOurs = 0, okKdl = 0, okKdlOnce = 0;
    const double ikOurs
        = medianMicros(runs, [&](int i) { okOurs += model::solveIk(m, starts[i], problems[i]).success; });
    const double ikKdl
        = medianMicros(runs, [&](int i) { okKdl += kdl.solve(starts[i], problems[i], 1e-5, restarts, i).success; });
    const double ikKdlOnce = medianMicros(runs, [&](int i) { okKdlOnce += kdl.solve(starts[i], problems[i]).success; });

    std::printf("%-8s %2d DOF %d tips | FK %5.2f us, KDL %5.2f (x%4.1f) | Jacobian %5.2f, KDL %5.2f (x%4.1f) | "
                "IK %6.1f us %5.1f%%, KDL+restarts %7.1f us %5.1f%% (x%5.1f), KDL once %6.1f us %5.1f%%\n",
        label, m.nq(), int(targets.size()), fkOurs, fkKdl, fkKdl / fkOurs, jOurs, jKdl, jKdl / jOurs, ikOurs,
        100.0 * okOurs / runs, ikKdl, 100.0 * okKdl / runs, ikKdl / ikOurs, ikKdlOnce, 100.0 * okKdlOnce / runs);
}

void benchLoad(const fs::path &file, int runs)
{
    if (!fs::exists(file))
        return;
    model::loadHand(file); // warm: the files are in the page cache
    const double ms = medianMicros(runs, [&](int) { g_sink = g_sink + model::loadHand(file).model->nq(); }) / 1000.0;
    std::printf("load %s with its meshes: median %.2f ms (warm, %d runs)\n", file.filename().c_str(), ms, runs);
}

} // namespace

int main(int argc, char **argv)
{
    const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
    const int runs = quick ? 20 : 2000;
    const fs::path resources = GW_RESOURCES, shared = fs::path(GW_SHARED_DATA) / "hands";
    std::printf(
        "medians over %d random configurations; x = KDL time / Graspwright time; IK success within 1e-5 m\n", runs);
    benchHand("trident", resources / "hands/trident/trident.gwhand.xml", runs);
    benchHand("dexter", resources / "hands/dexter/dexter.urdf", runs);
    benchHand("sdh", shared / "schunk_sdh/schunk_description/urdf/sdh/sdh_expanded.urdf", runs);
    benchHand("allegro", shared / "allegro_hand/allegro_hand_description/allegro_hand_description_right.urdf", runs);
    benchLoad(shared / "allegro_hand/allegro_hand_description/allegro_hand_description_right.urdf", quick ? 3 : 50);
    return 0;
}
