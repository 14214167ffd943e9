// How often a grasp holds, as a user gets it: the unattended path (the hand's template placed on an
// object, as `db add` without --grasp seeds it, then `refine`) for every hand URDF found under
// ../shared/data/hands and the bundled hands, times every object under ../shared/data/objects (YCB
// objects through their model.urdf, which gives their real mass) and the bundled ones, and each
// grasp of the bundled sample database refined as Database > Refine All does. A grasp holds when
// it holds with gravity along each of the object's six axes (--gravity down: the paper's single
// lift). Out-of-reach pairs are listed apart and not counted. It reports the rate per hand and per
// object, the table, the failures grouped by cause and the median time per pair. The baseline,
// run in the same process on the same pairs, is refinement without the search (one candidate: the
// grasp given).
//
//   build/tests/benchmarks/bench_grasp_success              every pair, with the baseline
//   build/tests/benchmarks/bench_grasp_success --no-baseline
//   build/tests/benchmarks/bench_grasp_success --gravity down   the paper's single lift
//   build/tests/benchmarks/bench_grasp_success --quick      two pairs (what ctest runs)
//   build/tests/benchmarks/bench_grasp_success --hand allegro_right --object ycb_mug --verbose
//                                                          one pair, with refine's log
//   build/tests/benchmarks/bench_grasp_success --study     and, for each pair that holds, the study's
//                                                          nominal trial of the refined grasp: it must
//                                                          hold too (a study reruns what was refined)
#include "database/database_refinement.h"
#include "refinement/grasp_refinement.h"

#include "model/bodies/hand.h"
#include "model/bodies/object.h"
#include "model/database/database.h"
#include "model/database/entry_object.h"
#include "model/grasp/grasp_template.h"
#include "sim/physics/allocator.h"
#include "sim/study/study.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

using namespace gw;
namespace fs = std::filesystem;

namespace {

struct Named {
    std::string name;
    fs::path file;
};

std::vector<Named> present(std::vector<Named> all)
{
    std::erase_if(all, [](const Named &n) { return !fs::exists(n.file); });
    return all;
}

struct Outcome {
    bool passed = false;
    std::string reason;
    double seconds = 0.0;
    double epsilon = 0.0;
    int attempts = 0;
};

bool verbose = false;
sim::GravityDirections gravity = sim::GravityDirections::Six;

/// The study's nominal trial of a refined grasp (no offset, no turn): whether it holds, and why not.
std::pair<bool, std::string> nominalTrial(
    const model::Hand &hand, const model::GraspObject &object, const model::Grasp &refined)
{
    const app::RefinementInputs in = app::refinementInputs(hand, object, refined);
    sim::RefinementOptions options;
    options.wholeHand = refined.type == "whole-hand";
    options.validation.directions = gravity;
    const sim::StudyResult r = sim::runStudy(hand, object, { in.handBase, in.start, in.closed },
        sim::gridStudy("nominal", { 0.0 }, { 0.0 }, { 0.0 }), options, 1);
    return { r.trials[0].passed, r.trials[0].reason };
}

Outcome refine(const model::Hand &hand, const model::GraspObject &object, model::Grasp grasp, bool search,
    model::Grasp *refined = nullptr)
{
    sim::RefinementOptions options;
    options.search = search;
    options.validation.directions = gravity;
    const auto start = std::chrono::steady_clock::now();
    const app::RefinedGrasp r = app::refineStoredGrasp(hand, object, grasp, options);
    Outcome o;
    o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    o.passed = r.result.validation && r.result.validation->passed;
    o.reason = r.result.validation  ? r.result.validation->reason
        : r.result.contacts.empty() ? "no finger touched the object"
                                    : "not validated";
    o.epsilon = r.result.after.epsilonL1;
    o.attempts = static_cast<int>(r.result.attempts.size());
    if (refined)
        *refined = grasp;
    if (verbose) {
        for (const std::string &line : r.result.log)
            std::printf("    %s\n", line.c_str());
        if (r.result.validation)
            for (const sim::ContactTrace &t : r.result.validation->contacts) {
                std::printf("    contact %-14s commanded %5.2f N, mean %5.2f N, slip %5.1f mm, lost %s; N(t):",
                    t.finger >= 0 ? hand.fingers[t.finger].name.c_str() : "palm", t.commandedForce, t.meanForce,
                    t.maxSlip * 1000.0, t.lostAt ? std::to_string(*t.lostAt).c_str() : "never");
                for (const sim::ContactTrace::Sample &s : t.samples)
                    std::printf(" %.1f", s.normalForce);
                std::printf("\n");
            }
    }
    return o;
}

/// Every hand or object description below `folder` (.urdf), named after its folder in `folder`,
/// with the file's stem after it where that folder holds more than one; sorted by name.
std::vector<Named> discover(const fs::path &folder)
{
    std::vector<Named> out;
    if (!fs::is_directory(folder))
        return out;
    for (const fs::directory_entry &top : fs::directory_iterator(folder)) {
        if (!top.is_directory())
            continue;
        std::vector<fs::path> files;
        for (const fs::directory_entry &f : fs::recursive_directory_iterator(top.path()))
            if (f.is_regular_file() && f.path().extension() == ".urdf")
                files.push_back(f.path());
        std::sort(files.begin(), files.end());
        for (const fs::path &f : files)
            out.push_back({ files.size() == 1 ? top.path().filename().string()
                                              : top.path().filename().string() + "/" + f.stem().string(),
                f });
    }
    std::sort(out.begin(), out.end(), [](const Named &a, const Named &b) { return a.name < b.name; });
    return out;
}

/// A failure's cause: how the object got away (slid, turned, never touched), and with gravity
/// along which axis.
std::string cause(const std::string &reason)
{
    std::string where = "gravity down";
    const std::string prefix = "with gravity along ";
    if (reason.starts_with(prefix))
        where = "gravity along " + reason.substr(prefix.size(), 2);
    if (reason.find("moved") != std::string::npos)
        return "slides out (more than 1 cm), " + where;
    if (reason.find("turned") != std::string::npos)
        return "turns past 10 degrees, " + where;
    return reason;
}

double median(std::vector<double> v)
{
    if (v.empty())
        return 0.0;
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
}

} // namespace

int main(int argc, char **argv)
{
    sim::tuneAllocatorForSolvers();
    bool quick = false, baseline = true, study = false;
    std::string onlyHand, onlyObject;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--quick"))
            quick = true;
        else if (!std::strcmp(argv[i], "--no-baseline"))
            baseline = false;
        else if (!std::strcmp(argv[i], "--study"))
            study = true;
        else if (!std::strcmp(argv[i], "--gravity") && i + 1 < argc && !std::strcmp(argv[i + 1], "down"))
            gravity = sim::GravityDirections::Down, ++i;
        else if (!std::strcmp(argv[i], "--verbose"))
            verbose = true;
        else if (!std::strcmp(argv[i], "--hand") && i + 1 < argc)
            onlyHand = argv[++i];
        else if (!std::strcmp(argv[i], "--object") && i + 1 < argc)
            onlyObject = argv[++i];
        else {
            std::fprintf(stderr,
                "usage: bench_grasp_success [--quick] [--no-baseline] [--study] [--verbose] [--gravity down] [--hand "
                "NAME] [--object NAME]\n");
            return 2;
        }
    }
    const fs::path shared = GW_SHARED_DATA, resources = GW_RESOURCES;
    // The shared hands and objects first: the ones nobody here wrote.
    std::vector<Named> hands = discover(shared / "hands");
    for (const Named &h : present({
             { "trident", resources / "hands/trident/trident.gwhand.xml" },
             { "dexter", resources / "hands/dexter/dexter.urdf" },
             { "parallel_gripper", resources / "hands/parallel_gripper/parallel_gripper.urdf" },
         }))
        hands.push_back(h);
    std::vector<Named> objects = discover(shared / "objects");
    for (const Named &o : present({
             { "pen", resources / "objects/pen/pen.gwobject.xml" },
             { "golf_ball", resources / "objects/golf_ball/golf_ball.gwobject.xml" },
             { "tennis_ball", resources / "objects/tennis_ball/tennis_ball.gwobject.xml" },
             { "capsule", resources / "objects/capsule/capsule.gwobject.xml" },
             { "barbell", resources / "objects/barbell/barbell.gwobject.xml" },
             { "scissors", resources / "objects/scissors/scissors.urdf" },
             { "hinged_box", resources / "objects/hinged_box/hinged_box.urdf" },
             { "mug", resources / "objects/mug/mug.gwobject.xml" },
             { "can", resources / "objects/can/can.gwobject.xml" },
             { "box", resources / "objects/box/box.gwobject.xml" },
         }))
        objects.push_back(o);
    // --hand and --object keep the pairs whose names are those; the sample database is then skipped.
    const bool some = !onlyHand.empty() || !onlyObject.empty();
    if (!onlyHand.empty())
        std::erase_if(hands, [&](const Named &n) { return n.name != onlyHand; });
    if (!onlyObject.empty())
        std::erase_if(objects, [&](const Named &n) { return n.name != onlyObject; });
    if (quick) { // the bundled trident on the pen and the golf ball
        std::erase_if(hands, [](const Named &n) { return n.name != "trident"; });
        std::erase_if(objects, [](const Named &n) { return n.name != "pen" && n.name != "golf_ball"; });
        baseline = false;
    }

    std::printf("The unattended path: template placed by the hand, then refine (with its search); %s%s\n\n",
        gravity == sim::GravityDirections::Six ? "held with gravity along each of the object's six axes"
                                               : "gravity down only (the paper's single lift)",
        baseline ? "; baseline: refine without the search" : "");
    std::printf("%-22s %-22s %-7s %7s %6s %8s%s  %s\n", "hand", "object", "holds", "epsilon", "tries", "seconds",
        baseline ? "  baseline" : "", "why not");
    int reachable = 0, passed = 0, baselinePassed = 0;
    std::vector<double> times;
    std::vector<std::string> unreachable, studyFailures;
    std::map<std::string, std::vector<std::string>> causes;        // cause -> the pairs
    std::map<std::string, std::pair<int, int>> perHand, perObject; // held, reachable
    int studied = 0, studyHeld = 0;
    for (const Named &h : hands) {
        model::Hand hand;
        try {
            hand = model::loadHand(h.file);
        } catch (const std::exception &e) {
            unreachable.push_back(h.name + ": the hand does not load: " + e.what());
            continue;
        }
        const model::GraspTemplate seed(hand);
        for (const Named &o : objects) {
            const model::GraspObject object = model::loadObject(o.file);
            if (const std::string why = seed.outOfReach(object.measures); !why.empty()) {
                unreachable.push_back(h.name + " x " + o.name + ": " + why);
                continue;
            }
            ++reachable;
            const model::Grasp grasp = seed.place(object.measures, model::GraspTemplate::typeFor(object.measures));
            model::Grasp refined;
            const Outcome r = refine(hand, object, grasp, true, &refined);
            times.push_back(r.seconds);
            if (study && r.passed) {
                const auto [held, why] = nominalTrial(hand, object, refined);
                ++studied;
                studyHeld += held;
                if (!held)
                    studyFailures.push_back(h.name + " x " + o.name + ": " + why);
            }
            passed += r.passed;
            perHand[h.name].first += r.passed;
            ++perHand[h.name].second;
            perObject[o.name].first += r.passed;
            ++perObject[o.name].second;
            std::string base;
            if (baseline) {
                const Outcome b = refine(hand, object, grasp, false);
                baselinePassed += b.passed;
                base = b.passed ? "  holds   " : "  slips   ";
            }
            std::printf("%-22s %-22s %-7s %7.4f %6d %8.2f%s  %s\n", h.name.c_str(), o.name.c_str(),
                r.passed ? "yes" : "NO", r.epsilon, r.attempts, r.seconds, base.c_str(),
                r.passed ? "" : r.reason.c_str());
            std::fflush(stdout);
            if (!r.passed)
                causes[cause(r.reason)].push_back(h.name + " x " + o.name + ": " + r.reason);
        }
    }
    std::printf(
        "\n%d of %d reachable pairs hold (%.1f %%)", passed, reachable, reachable ? 100.0 * passed / reachable : 0.0);
    if (baseline)
        std::printf("; without the search %d of %d (%.1f %%)", baselinePassed, reachable,
            reachable ? 100.0 * baselinePassed / reachable : 0.0);
    std::printf("\nmedian time per pair (seed, search, validation): %.2f s (longest %.2f s)\n", median(times),
        times.empty() ? 0.0 : *std::max_element(times.begin(), times.end()));
    auto rates = [](const char *what, const std::map<std::string, std::pair<int, int>> &m) {
        std::printf("per %s:\n", what);
        for (const auto &[name, n] : m)
            std::printf("  %-22s %3d of %3d (%5.1f %%)\n", name.c_str(), n.first, n.second,
                n.second ? 100.0 * n.first / n.second : 0.0);
    };
    rates("hand", perHand);
    rates("object", perObject);
    int failed = 0;
    for (const auto &[why, pairs] : causes)
        failed += static_cast<int>(pairs.size());
    std::printf("failures (%d), by cause:\n", failed);
    for (const auto &[why, pairs] : causes) {
        std::printf("  %s (%zu):\n", why.c_str(), pairs.size());
        for (const std::string &f : pairs)
            std::printf("    %s\n", f.c_str());
    }
    if (study) {
        std::printf(
            "the study's nominal trial of the refined grasp holds for %d of %d that hold\n", studyHeld, studied);
        for (const std::string &f : studyFailures)
            std::printf("  %s\n", f.c_str());
    }
    std::printf("out of reach, not counted (%zu):\n", unreachable.size());
    for (const std::string &u : unreachable)
        std::printf("  %s\n", u.c_str());

    if (quick || some)
        return 0;
    // The bundled sample database, every grasp as stored.
    const model::Database db = model::Database::open(resources / "databases/sample");
    const model::Hand hand = model::loadHand(db.handFile());
    int samplePassed = 0, sampleTotal = 0, sampleBaseline = 0;
    std::printf("\nThe sample database (%s), each grasp refined as stored:\n", db.name().c_str());
    for (const model::DatabaseEntry &e : app::allEntries(db)) {
        const model::GraspObject object = model::entryObject(e, db.folder());
        for (const model::Grasp &g : e.grasps) {
            const Outcome r = refine(hand, object, g, true);
            ++sampleTotal;
            samplePassed += r.passed;
            std::string base;
            if (baseline) {
                const Outcome b = refine(hand, object, g, false);
                sampleBaseline += b.passed;
                base = b.passed ? "  (without the search: holds)" : "  (without the search: slips)";
            }
            std::printf("  %-14s %-10s %-4s %5.2f s, %2d tries%s  %s\n", e.name.c_str(), g.name.c_str(),
                r.passed ? "yes" : "NO", r.seconds, r.attempts, base.c_str(), r.passed ? "" : r.reason.c_str());
        }
    }
    std::printf("%d of %d sample grasps hold", samplePassed, sampleTotal);
    if (baseline)
        std::printf(" (without the search %d of %d)", sampleBaseline, sampleTotal);
    std::printf("\n");
    return 0;
}
