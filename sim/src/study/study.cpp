// The parametric study (paper SV.B): a grasp judged again with its object moved, turned, made
// more slippery or heavier, trial by trial, on a pool of worker threads.
#include "sim/study/study.h"

#include "refinement/grasp_search.h"

#include "model/bodies/hand.h"
#include "model/bodies/object.h"
#include "model/kinematics/kinematics.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <numbers>
#include <random>
#include <stdexcept>
#include <thread>

namespace gw::sim {

namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

/// A number to two decimals at most, without trailing zeros: "-2.5", "0", "5".
std::string numberText(double v)
{
    char text[32];
    const double rounded = std::round(v * 100.0) / 100.0;
    std::snprintf(text, sizeof text, "%g", rounded == 0.0 ? 0.0 : rounded);
    return text;
}

std::size_t indexOf(const std::vector<double> &values, double v)
{
    for (std::size_t i = 0; i < values.size(); ++i)
        if (std::abs(values[i] - v) < 1e-12)
            return i;
    return values.size();
}

} // namespace

StudyDefinition gridStudy(std::string name, const std::vector<double> &xs, const std::vector<double> &ys,
    const std::vector<double> &angles, const std::vector<double> &frictionScales, const std::vector<double> &massScales)
{
    if (xs.empty() || ys.empty() || angles.empty() || frictionScales.empty() || massScales.empty())
        throw std::invalid_argument("a study grid needs at least one value on every axis");
    for (const auto *axis : { &xs, &ys, &angles, &frictionScales, &massScales })
        for (double v : *axis)
            if (!std::isfinite(v))
                throw std::invalid_argument("a study grid's values must be finite numbers");
    for (double s : frictionScales)
        if (s <= 0)
            throw std::invalid_argument("friction scales must be above 0");
    for (double s : massScales)
        if (s <= 0)
            throw std::invalid_argument("mass scales must be above 0");
    StudyDefinition d;
    d.name = std::move(name);
    d.xs = xs;
    d.ys = ys;
    d.angles = angles;
    for (double y : ys)
        for (double x : xs)
            for (double a : angles)
                for (double f : frictionScales)
                    for (double m : massScales) {
                        Perturbation p;
                        p.offset = { x, y, 0.0 };
                        p.angle = a;
                        p.frictionScale = f;
                        p.massScale = m;
                        d.trials.push_back(p);
                    }
    return d;
}

StudyDefinition paperStudy()
{
    const std::vector<double> positions{ -0.05, -0.025, 0.0, 0.025, 0.05 };
    return gridStudy("paper", positions, positions, { 0.0, -2.5 * kDegree, -5 * kDegree, -7.5 * kDegree });
}

StudyDefinition monteCarloStudy(const MonteCarloOptions &o)
{
    if (o.count < 1)
        throw std::invalid_argument("a Monte Carlo study needs at least one trial");
    if (!(o.positionSigma >= 0) || !(o.angleSigma >= 0) || !(o.frictionSpread >= 0 && o.frictionSpread < 1)
        || !(o.massMin > 0 && o.massMax >= o.massMin))
        throw std::invalid_argument("Monte Carlo spreads must be finite: sigmas >= 0, friction spread in [0, 1), "
                                    "0 < mass min <= mass max");
    StudyDefinition d;
    d.name = "monte-carlo";
    std::mt19937 rng(o.seed);
    std::normal_distribution<double> gauss(0.0, 1.0);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int i = 0; i < o.count; ++i) {
        Perturbation p;
        p.offset = Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng)) * o.positionSigma;
        Eigen::Vector3d axis(gauss(rng), gauss(rng), gauss(rng));
        p.axis = axis.norm() > 1e-12 ? Eigen::Vector3d(axis.normalized()) : Eigen::Vector3d::UnitZ();
        p.angle = gauss(rng) * o.angleSigma;
        p.frictionScale = 1.0 + o.frictionSpread * (2.0 * unit(rng) - 1.0);
        p.massScale = std::exp(std::log(o.massMin) + (std::log(o.massMax) - std::log(o.massMin)) * unit(rng));
        d.trials.push_back(p);
    }
    return d;
}

Interval wilsonInterval(int successes, int trials, double z)
{
    if (trials <= 0)
        return {};
    const double n = trials, p = successes / n, z2 = z * z;
    const double centre = (p + z2 / (2 * n)) / (1 + z2 / n);
    const double half = z / (1 + z2 / n) * std::sqrt(p * (1 - p) / n + z2 / (4 * n * n));
    return { p, std::max(0.0, centre - half), std::min(1.0, centre + half) };
}

int StudyResult::passed() const
{
    return int(std::count_if(trials.begin(), trials.end(), [](const TrialResult &t) { return t.passed; }));
}

int StudyResult::ran() const
{
    return int(std::count_if(trials.begin(), trials.end(), [](const TrialResult &t) { return t.ran; }));
}

const char *StudyCell::colourName() const
{
    switch (colour()) {
    case Colour::Green:
        return "green";
    case Colour::Yellow:
        return "yellow";
    case Colour::Red:
        break;
    }
    return "red";
}

std::vector<std::vector<StudyCell>> studyTable(const StudyDefinition &d, const StudyResult &r)
{
    if (!d.isGrid())
        throw std::invalid_argument("study '" + d.name + "' is not a grid: it has no table");
    std::vector<double> ys = d.ys, xs = d.xs;
    std::sort(ys.begin(), ys.end(), std::greater<>());
    std::sort(xs.begin(), xs.end());
    std::vector<std::vector<StudyCell>> table(ys.size(), std::vector<StudyCell>(xs.size()));
    for (std::size_t row = 0; row < ys.size(); ++row)
        for (std::size_t col = 0; col < xs.size(); ++col) {
            table[row][col].x = xs[col];
            table[row][col].y = ys[row];
        }
    for (std::size_t i = 0; i < r.trials.size() && i < d.trials.size(); ++i) {
        const Perturbation &p = d.trials[i];
        if (!r.trials[i].ran)
            continue;
        const std::size_t row = indexOf(ys, p.offset.y()), col = indexOf(xs, p.offset.x());
        if (row >= ys.size() || col >= xs.size())
            continue;
        StudyCell &cell = table[row][col];
        ++cell.trials;
        if (!r.trials[i].passed
            && std::find(cell.failedAngles.begin(), cell.failedAngles.end(), p.angle) == cell.failedAngles.end())
            cell.failedAngles.push_back(p.angle);
    }
    for (auto &row : table)
        for (StudyCell &cell : row)
            std::sort(cell.failedAngles.begin(), cell.failedAngles.end(),
                [&](double a, double b) { return indexOf(d.angles, a) < indexOf(d.angles, b); });
    return table;
}

std::string studyTableText(const StudyDefinition &d, const StudyResult &r)
{
    std::string out;
    char buffer[64];
    if (d.isGrid()) {
        const auto table = studyTable(d, r);
        std::vector<std::vector<std::string>> text;
        std::size_t width = 6;
        for (const auto &row : table) {
            std::vector<std::string> line;
            for (const StudyCell &cell : row) {
                std::string s;
                if (cell.failedAngles.empty())
                    s = cell.trials ? "ok" : "-";
                for (double a : cell.failedAngles) {
                    if (!s.empty())
                        s += ',';
                    s += numberText(a / kDegree);
                }
                width = std::max(width, s.size() + 1);
                line.push_back(s);
            }
            text.push_back(std::move(line));
        }
        std::snprintf(buffer, sizeof buffer, "%8s", "y \\ x cm");
        out += buffer;
        for (const StudyCell &cell : table.front()) {
            const std::string x = numberText(cell.x * 100.0);
            out += std::string(width - std::min(width, x.size()), ' ') + x;
        }
        out += "\n";
        for (std::size_t row = 0; row < table.size(); ++row) {
            std::snprintf(buffer, sizeof buffer, "%8s", numberText(table[row][0].y * 100.0).c_str());
            out += buffer;
            for (const std::string &s : text[row])
                out += std::string(width - s.size(), ' ') + s;
            out += "\n";
        }
        out += "a cell: ok when every angle held, else the angles (degrees) that failed\n";
    }
    const Interval i = r.successRate();
    std::snprintf(buffer, sizeof buffer, "%d of %d held: %.1f %% (95 %% interval %.1f-%.1f %%)\n", r.passed(), r.ran(),
        100 * i.estimate, 100 * i.low, 100 * i.high);
    out += buffer;
    return out;
}

std::string studyCsv(const StudyResult &r)
{
    std::string out = "trial,x_m,y_m,z_m,angle_deg,axis_x,axis_y,axis_z,friction_scale,mass_scale,passed,max_"
                      "translation_mm,max_rotation_deg,contacts,reason\n";
    char line[512];
    for (std::size_t i = 0; i < r.trials.size(); ++i) {
        const TrialResult &t = r.trials[i];
        if (!t.ran)
            continue;
        const Perturbation &p = t.perturbation;
        std::string reason = t.reason;
        for (char &c : reason)
            if (c == '"')
                c = '\'';
        std::snprintf(line, sizeof line, "%zu,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%d,%.3f,%.3f,%d,\"%s\"\n", i,
            p.offset.x(), p.offset.y(), p.offset.z(), p.angle / kDegree, p.axis.x(), p.axis.y(), p.axis.z(),
            p.frictionScale, p.massScale, t.passed ? 1 : 0, t.maxTranslation * 1000, t.maxRotation / kDegree,
            t.contacts, reason.c_str());
        out += line;
    }
    return out;
}

StudyGrasp withPalmOffset(const model::Hand &hand, const StudyGrasp &grasp, double offset)
{
    model::KinematicState state(*hand.model);
    state.base = grasp.handBase;
    model::forwardKinematics(*hand.model, state, grasp.start);
    StudyGrasp out = grasp;
    out.handBase.pretranslate(-offset * approachDirection(hand, state));
    return out;
}

StudyResult runStudy(const model::Hand &hand, const model::GraspObject &object, const StudyGrasp &grasp,
    const StudyDefinition &definition, const RefinementOptions &options, int jobs, const StudyProgress &progress)
{
    RefinementOptions o = options;
    o.maxIterations = 0; // the grasp as it is: no position refinement
    o.search = false;
    o.validate = true;
    o.searchJobs = 1;
    o.validation.stopAtFailure = true; // a trial that has failed is done: its replay ends there
    // Gravity along the nominal object's axes: a turned object meets it turned.
    o.validation.gravityFrame = Eigen::Matrix3d::Identity();
    const double friction = options.friction.value_or(object.surface.friction);
    const std::size_t n = definition.trials.size();
    StudyResult result;
    result.trials.resize(n);
    std::atomic<std::size_t> next{ 0 };
    std::atomic<int> done{ 0 };
    std::atomic<bool> cancelled{ false };
    std::mutex progressMutex;
    auto work = [&] {
        for (std::size_t i = next++; i < n && !cancelled; i = next++) {
            const Perturbation &p = definition.trials[i];
            model::GraspObject trialObject = object;
            trialObject.surface.friction = friction * p.frictionScale;
            if (p.massScale != 1.0)
                trialObject = model::withMass(std::move(trialObject), object.mass.mass * p.massScale);
            RefinementOptions trialOptions = o;
            trialOptions.friction = trialObject.surface.friction;
            const Eigen::Vector3d centre = object.measures.centroid;
            const Eigen::Isometry3d pose = Eigen::Translation3d(p.offset + centre)
                * Eigen::AngleAxisd(p.angle, p.axis.normalized()) * Eigen::Translation3d(-centre);
            const GraspGeometry geometry(hand, trialObject);
            const Eigen::Isometry3d handBase
                = definition.handFollows ? Eigen::Translation3d(p.offset) * grasp.handBase : grasp.handBase;
            RefinementResult r = refineGrasp(geometry, handBase, grasp.start, grasp.closed, pose, trialOptions, {});
            TrialResult &t = result.trials[i];
            t.perturbation = p;
            t.ran = true;
            t.contacts = int(r.contacts.size());
            t.handBase = handBase;
            t.objectPose = pose;
            if (r.validation) {
                t.passed = r.validation->passed;
                t.reason = r.validation->reason;
                t.maxTranslation = r.validation->maxTranslation;
                t.maxRotation = r.validation->maxRotation;
                t.validation = std::make_shared<const ValidationResult>(std::move(*r.validation));
            } else {
                t.reason = "no finger touched the object";
            }
            const int finished = ++done;
            if (progress) {
                std::lock_guard lock(progressMutex);
                if (!progress(finished, int(n)))
                    cancelled = true;
            }
        }
    };
    std::vector<std::thread> pool;
    for (int j = 1; j < std::max(1, jobs); ++j)
        pool.emplace_back(work);
    work();
    for (std::thread &t : pool)
        t.join();
    result.cancelled = cancelled;
    return result;
}

} // namespace gw::sim
