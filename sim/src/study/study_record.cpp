// A parametric study kept with the grasp: the validation element's <study> (model::StudyRecord).
#include "sim/study/study.h"

#include <algorithm>
#include <cmath>

namespace gw::sim {

namespace {

void addUnique(std::vector<double> &values, double v)
{
    if (std::none_of(values.begin(), values.end(), [v](double x) { return std::abs(x - v) < 1e-12; }))
        values.push_back(v);
}

} // namespace

model::StudyRecord studyRecord(
    const StudyDefinition &definition, const StudyResult &result, double palmOffset, std::string time)
{
    model::StudyRecord s;
    s.name = definition.name.empty() ? std::string(definition.isGrid() ? "grid" : "monte-carlo") : definition.name;
    s.kind = definition.isGrid() ? "grid" : "monte-carlo";
    s.time = std::move(time);
    s.handFollows = definition.handFollows;
    s.palmOffset = palmOffset;
    s.passed = result.passed();
    const Interval rate = result.successRate();
    s.low = rate.low;
    s.high = rate.high;
    for (const TrialResult &t : result.trials) {
        if (!t.ran)
            continue;
        const Perturbation &p = t.perturbation;
        s.trials.push_back({ p.offset, p.angle, p.axis, p.frictionScale, p.massScale, t.passed, t.maxTranslation,
            t.maxRotation, t.reason });
    }
    return s;
}

std::pair<StudyDefinition, StudyResult> studyFromRecord(const model::StudyRecord &record)
{
    StudyDefinition d;
    StudyResult r;
    d.name = record.name;
    d.handFollows = record.handFollows;
    for (const model::StudyTrialRecord &t : record.trials) {
        TrialResult trial;
        trial.perturbation = { t.offset, t.angle, t.axis, t.frictionScale, t.massScale };
        trial.ran = true;
        trial.passed = t.passed;
        trial.reason = t.reason;
        trial.maxTranslation = t.maxTranslation;
        trial.maxRotation = t.maxRotation;
        d.trials.push_back(trial.perturbation);
        r.trials.push_back(std::move(trial));
        if (record.kind == "grid") {
            addUnique(d.xs, t.offset.x());
            addUnique(d.ys, t.offset.y());
            addUnique(d.angles, t.angle);
        }
    }
    std::sort(d.xs.begin(), d.xs.end());
    std::sort(d.ys.begin(), d.ys.end());
    return { std::move(d), std::move(r) };
}

bool storeStudy(
    model::Grasp &grasp, model::StudyRecord record, const StudyResult &result, const ValidationOptions &options)
{
    if (!grasp.validation) {
        const auto nominal = std::find_if(result.trials.begin(), result.trials.end(), [](const TrialResult &t) {
            const Perturbation &p = t.perturbation;
            return t.ran && t.validation && p.offset.isZero() && p.angle == 0.0 && p.frictionScale == 1.0
                && p.massScale == 1.0;
        });
        if (nominal == result.trials.end())
            return false;
        grasp.validation = validationRecord(*nominal->validation, options);
    }
    grasp.validation->storeStudy(std::move(record));
    return true;
}

} // namespace gw::sim
