// The parametric study as a user runs it: the hand's template placed on the object and refined
// (with its search), then the paper's 100-trial grid on that grasp, timed with one worker and with
// two in the same process (the results must agree), for the bundled Dexter on the capsule and the
// SDH on the shared soup can and large marker. --quick: a 4-trial grid on the Dexter and capsule.
#include "refinement/grasp_refinement.h"

#include "model/bodies/hand.h"
#include "model/bodies/object.h"
#include "model/grasp/grasp_template.h"
#include "sim/study/study.h"

#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <string>

using namespace gw;
namespace fs = std::filesystem;

namespace {

double secondsOf(const std::function<void()> &work)
{
    const auto start = std::chrono::steady_clock::now();
    work();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

bool same(const sim::StudyResult &a, const sim::StudyResult &b)
{
    if (a.trials.size() != b.trials.size())
        return false;
    for (std::size_t i = 0; i < a.trials.size(); ++i)
        if (a.trials[i].passed != b.trials[i].passed || a.trials[i].maxTranslation != b.trials[i].maxTranslation)
            return false;
    return true;
}

} // namespace

int main(int argc, char **argv)
{
    const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
    const fs::path shared = GW_SHARED_DATA, resources = GW_RESOURCES;
    struct Case {
        const char *name;
        fs::path hand, object;
    };
    std::vector<Case> cases{ { "dexter x capsule", resources / "hands/dexter/dexter.urdf",
        resources / "objects/capsule/capsule.gwobject.xml" } };
    if (!quick) {
        const fs::path sdh = shared / "hands/schunk_sdh/schunk_description/urdf/sdh/sdh_expanded.urdf";
        cases.push_back({ "sdh x soup can", sdh, shared / "objects/tomato_soup_can_ycb005/model.urdf" });
        cases.push_back({ "sdh x large marker", sdh, shared / "objects/large_marker_ycb040/model.urdf" });
    }
    const sim::StudyDefinition study
        = quick ? sim::gridStudy("quick", { 0.0, 0.05 }, { 0.0 }, { 0.0, -0.0872664626 }) : sim::paperStudy();
    std::printf("%s study (%zu trials): the hand's template refined, then every trial validated\n\n",
        study.name.c_str(), study.trials.size());
    int failures = 0;
    for (const Case &c : cases) {
        if (!fs::exists(c.hand) || !fs::exists(c.object)) {
            std::printf("%s: not here (%s)\n", c.name, c.object.string().c_str());
            continue;
        }
        const model::Hand hand = model::loadHand(c.hand);
        const model::GraspObject object = model::loadObject(c.object);
        model::Grasp grasp
            = model::GraspTemplate(hand).place(object.measures, model::GraspTemplate::typeFor(object.measures));
        sim::RefinementOptions options;
        const app::RefinedGrasp refined = app::refineStoredGrasp(hand, object, grasp, options);
        const bool held = refined.result.validation && refined.result.validation->passed;
        const app::RefinementInputs in = app::refinementInputs(hand, object, grasp);
        const sim::StudyGrasp nominal{ in.handBase, in.start, in.closed };
        options.wholeHand = grasp.type == "whole-hand";
        sim::StudyResult one, two;
        const double t1 = c.name != cases.front().name
            ? 0.0
            : secondsOf([&] { one = sim::runStudy(hand, object, nominal, study, options, 1); });
        const double t2 = secondsOf([&] { two = sim::runStudy(hand, object, nominal, study, options, 2); });
        std::printf("%s: refined grasp %s; %d of %zu trials held; --jobs 2 %.1f s", c.name,
            held ? "held" : "did not hold", two.passed(), two.trials.size(), t2);
        if (t1 > 0) {
            std::printf(", --jobs 1 %.1f s: %.2fx%s", t1, t1 / t2, same(one, two) ? "" : " (RESULTS DIFFER!)");
            failures += !same(one, two);
        }
        std::printf("\n%s\n", sim::studyTableText(study, two).c_str());
    }
    return failures ? 1 : 0;
}
