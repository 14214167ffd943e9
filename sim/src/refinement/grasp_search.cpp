// The refinement manager's search (issue: grasps that hold): a grasp that fails validation is not
// the end; grasps near it, and the hand's approaches along the object's axes, are closed and
// scored by epsilon, and the best are refined and validated a batch at a time until one passes.
#include "refinement/grasp_search.h"
#include "refinement/search_geometry.h"

#include "physics/collision_shapes.h"

#include "model/bodies/hand.h"
#include "model/bodies/object.h"
#include "model/grasp/enclosure.h"
#include "model/kinematics/kinematics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <thread>

namespace gw::sim {

namespace {

constexpr double kEnclosureMargin = 0.015; // metres beyond the object's half extent, open and closed
constexpr double kEnclosureFit = 0.01;     // metres of fingertip residual an enclosure may keep
constexpr double kCandidateInside = 0.002; // metres a candidate's refined contact may reach into the object
constexpr double kApproachClearance
    = 4e-4; // metres from the object to a palm moved to contact: within the touch distance

struct Variant {
    std::string what;
    Eigen::Isometry3d base;
    Eigen::VectorXd preshape, closed;
    double score = -1e9;
    double weight = 0.0; ///< weightScore of its closing
};

Eigen::Isometry3d about(const Eigen::Vector3d &centre, const Eigen::Vector3d &axis, double angle)
{
    return Eigen::Translation3d(centre) * Eigen::AngleAxisd(angle, axis.normalized()) * Eigen::Translation3d(-centre);
}

std::string degrees(double radians)
{
    char b[32];
    std::snprintf(b, sizeof b, "%+.0f degrees", radians * 180.0 / std::numbers::pi);
    return b;
}

std::string millimetres(double metres)
{
    char b[32];
    std::snprintf(b, sizeof b, "%.0f mm", std::abs(metres) * 1000.0);
    return b;
}

/// How far apart the fingertips are at q.
double spreadOfTips(const model::Hand &hand, model::KinematicState &state, const Eigen::VectorXd &q)
{
    model::forwardKinematics(*hand.model, state, q);
    return model::spread(model::fingertipPoints(hand, state));
}

/// The preshape in which the fingers oppose each other: the joints the closing leaves alone (a
/// thumb's rotation toward the palm, the fingers' spread) set, by coordinate descent over nine
/// values of each, so that the fingertips of the closed hand meet as nearly as they can (a thumb
/// opposing the fingers, two jaws facing). The others stay as given.
Eigen::VectorXd opposedPreshape(const model::Hand &hand, const Eigen::VectorXd &preshape, const Eigen::VectorXd &closed)
{
    const model::KinematicModel &m = *hand.model;
    model::KinematicState state(m);
    const Eigen::VectorXd lower = m.lowerLimits().cwiseMax(-3.2), upper = m.upperLimits().cwiseMin(3.2);
    Eigen::VectorXd q = preshape;
    auto closedAt = [&](const Eigen::VectorXd &open) {
        Eigen::VectorXd c = 0.5 * (open + closed); // half closed: where the fingers meet an object
        for (int k = 0; k < m.nq(); ++k)
            if (preshape[k] == closed[k])
                c[k] = open[k];
        return c;
    };
    for (int round = 0; round < 2; ++round)
        for (int k = 0; k < m.nq(); ++k) {
            if (preshape[k] != closed[k] || !(upper[k] > lower[k]))
                continue;
            double bestValue = q[k], best = spreadOfTips(hand, state, closedAt(q));
            for (int i = 0; i <= 8; ++i) {
                Eigen::VectorXd t = q;
                t[k] = lower[k] + (upper[k] - lower[k]) * i / 8.0;
                const double spread = spreadOfTips(hand, state, closedAt(t));
                if (spread < best - 1e-6) {
                    best = spread;
                    bestValue = t[k];
                }
            }
            q[k] = bestValue;
        }
    return q;
}

/// An enclosure placed about the object's centre: the enclosure's `second` direction (the thumb's
/// opposition, a wrap's axis) along principal axis i either way, its approach along each other
/// principal axis, both ways.
void placeAround(const model::Enclosure &touch, const Eigen::Vector3d &second, const Eigen::Matrix3d &axes, int i,
    const Eigen::Vector3d &centre, const char *kind, const std::string &how, const Eigen::VectorXd &open,
    const Eigen::VectorXd &shut, std::vector<Variant> &out)
{
    const char *names[3] = { "first", "second", "third" };
    Eigen::Matrix3d inHand;
    inHand << touch.approach, second, touch.approach.cross(second);
    for (int j = 0; j < 3; ++j) {
        if (j == i)
            continue;
        for (int approachSign : { 1, -1 })
            for (int secondSign : { 1, -1 }) {
                const Eigen::Vector3d a = approachSign * axes.col(j), o = secondSign * axes.col(i);
                Eigen::Matrix3d inWorld;
                inWorld << a, o, a.cross(o);
                Eigen::Isometry3d placed = Eigen::Isometry3d::Identity();
                placed.linear() = inWorld * inHand.transpose();
                placed.translation() = centre - placed.linear() * touch.centre;
                char what[160];
                std::snprintf(what, sizeof what, "%s %s axis%s, approach along the %s axis%s%s", kind, names[i],
                    secondSign > 0 ? "" : " reversed", names[j], approachSign > 0 ? "" : " reversed", how.c_str());
                out.push_back({ what, placed, open, shut });
            }
    }
}

/// The hand closing around the object (model::encloseSphere): the fingertips open on a sphere a
/// little wider than the object's extent along each principal axis, the thumb across it from the
/// fingers along that axis, the palm approaching along each other axis, both ways; the closing goes
/// toward a sphere narrower than the object, so that the fingertips meet the surface on the way.
/// Then the power wraps (model::encloseCylinder) around the object's `points` (world frame).
void addEnclosures(const model::Hand &hand, const Eigen::VectorXd &preshape, const Eigen::Matrix3d &axes,
    const Eigen::Vector3d &extents, const Eigen::Vector3d &centre, const std::vector<Eigen::Vector3d> &points,
    std::vector<Variant> &out)
{
    if (hand.fingers.size() < 2)
        return;
    // Every finger; for a hand with a thumb and three fingers or more, also the thumb with the one
    // finger nearest it (a pinch) and with the two nearest (a tripod), the others left open.
    std::vector<std::pair<std::string, std::vector<int>>> sets{ { "", {} } };
    if (!model::opposingFingers(hand).empty() && hand.fingers.size() >= 3) {
        sets.push_back({ ", pinch", model::pinchFingers(hand, 1) });
        if (hand.fingers.size() >= 4)
            sets.push_back({ ", tripod", model::pinchFingers(hand, 2) });
    }
    for (const auto &[how, fingers] : sets)
        for (int i = 0; i < 3; ++i) {
            const double half = 0.5 * extents[i];
            // The fingertips on the object's width first; then, about the same centre, opened
            // wider and closed narrower: the closing from the one toward the other meets the surface.
            const model::Enclosure touch = model::encloseSphere(hand, half, preshape, fingers);
            if (touch.residual > kEnclosureFit)
                continue; // the fingertips cannot all reach around this width
            const model::Enclosure open
                = model::encloseSphere(hand, half + kEnclosureMargin, touch.q, fingers, touch.centre);
            const model::Enclosure shut = model::encloseSphere(
                hand, std::max(0.6 * half, half - kEnclosureMargin), touch.q, fingers, touch.centre);
            placeAround(touch, touch.opposition, axes, i, centre, "enclosure: across the", how, open.q, shut.q, out);
        }

    // The power wrap: every finger around a cylinder along each principal axis, as wide as the
    // object across it where the hand holds it (the fingertips' span along the axis and a
    // centimetre either side), the palm approaching along each other axis, the hand either way round.
    const std::optional<Eigen::Vector3d> along = model::axisAcrossFingers(hand, preshape);
    if (!along)
        return;
    model::KinematicState state(*hand.model);
    model::forwardKinematics(*hand.model, state, preshape);
    double low = 1e300, high = -1e300;
    for (const Eigen::Vector3d &tip : model::fingertipPoints(hand, state)) {
        low = std::min(low, tip.dot(*along));
        high = std::max(high, tip.dot(*along));
    }
    const double handHalfWidth = 0.5 * (high - low) + 0.01;
    for (int i = 0; i < 3; ++i) {
        const double reach = reachAround(points, centre, axes.col(i), handHalfWidth);
        const double half = reach > 0.0 ? reach : 0.5 * std::max(extents[(i + 1) % 3], extents[(i + 2) % 3]);
        const model::Enclosure touch = model::encloseCylinder(hand, half, *along, preshape);
        if (touch.residual > kEnclosureFit)
            continue;
        const model::Enclosure open
            = model::encloseCylinder(hand, half + kEnclosureMargin, *along, touch.q, {}, touch.centre);
        const model::Enclosure shut = model::encloseCylinder(
            hand, std::max(0.6 * half, half - kEnclosureMargin), *along, touch.q, {}, touch.centre);
        placeAround(touch, *along, axes, i, centre, "wrap: around the", "", open.q, shut.q, out);
    }
}

/// `v` moved along `toward` until its palm meets the object (moveToContact), as a variant of its own
/// closing toward the fingertips nearer `centre` in `closed` (closingTarget), or where `v` closes
/// when `closed` is null; nothing where the palm would not move or passes beside the object.
void addAtContact(const GraspGeometry &g, const Variant &v, const Eigen::Vector3d &toward,
    const Eigen::Isometry3d &objectPose, double objectReach, const Eigen::Vector3d &centre,
    const Eigen::VectorXd *closed, std::vector<Variant> &out)
{
    const Eigen::VectorXd &open = v.preshape;
    const std::optional<double> along
        = moveToContact(g, v.base, open, toward, objectPose, centre, objectReach, kApproachClearance);
    if (!along || std::abs(*along) < 2e-4)
        return;
    Variant c{ v.what + (*along < 0.0 ? ", slid back to the surface" : ", palm to the surface"),
        Eigen::Translation3d(*along * toward) * v.base, open, v.closed };
    if (closed)
        c.closed = closingTarget(g.hand(), c.base, open, *closed, centre);
    out.push_back(std::move(c));
}

} // namespace

// Epsilon ranks force closure, not whether a squeeze the fingers can give holds this object's
// weight: a heavy box held far from its centre of mass needs more than the fingers have.
double weightScore(const GraspGeometry &g, const std::vector<FoundContact> &contacts,
    const Eigen::Isometry3d &objectPose, const RefinementOptions &o, double friction)
{
    if (contacts.empty())
        return 0.0;
    ForceProblem fp = weightProblem(g.hand(), g.object(), contacts, objectPose, o, friction);
    if (optimizeForces(fp).feasible)
        return 2.0;
    if (fp.externalWrenches.empty())
        return 0.0;
    fp.externalWrench = fp.externalWrenches.front().wrench;
    fp.externalWrenches.clear();
    return optimizeForces(fp).feasible ? 1.0 : 0.0;
}

namespace {

/// The grasps tried after the one given, made from `base` (the refined wrist) and `preshape`.
std::vector<Variant> variants(const GraspGeometry &g, const Eigen::Isometry3d &base, const Eigen::VectorXd &preshape,
    const Eigen::VectorXd &closed, const Eigen::Isometry3d &objectPose)
{
    const model::Hand &hand = g.hand();
    const model::KinematicModel &m = *hand.model;
    model::KinematicState state(m);
    state.base = base;
    model::forwardKinematics(m, state, preshape);
    const Eigen::Vector3d approach = approachDirection(hand, state);
    const Eigen::Vector3d centre = objectPose * g.object().measures.centroid;
    const Eigen::Vector3d side = approach.unitOrthogonal(), up = approach.cross(side);

    std::vector<Variant> out;
    auto add = [&](std::string what, const Eigen::Isometry3d &move) {
        out.push_back({ std::move(what), move * base, preshape, closed });
    };
    for (double d : { 0.003, -0.003, 0.006, -0.006, 0.012, -0.012 })
        add("palm " + millimetres(d) + (d > 0 ? " back" : " closer"),
            Eigen::Isometry3d(Eigen::Translation3d(-d * approach)));
    for (double a : { 0.25, -0.25, 0.5, -0.5, 0.5 * std::numbers::pi, 0.75 * std::numbers::pi, -0.75 * std::numbers::pi,
             std::numbers::pi })
        add("rolled " + degrees(a), about(centre, approach, a));
    for (const Eigen::Vector3d &axis : { side, up })
        for (double a : { 0.2, -0.2, 0.4, -0.4 })
            add("approach tilted " + degrees(a), about(centre, axis, a));
    const Eigen::VectorXd lower = m.lowerLimits(), upper = m.upperLimits();
    for (int c = 0; c < m.nq(); ++c) {
        if (preshape[c] != closed[c])
            continue; // spread joints only: those the closing leaves where they are
        std::string name;
        for (int j : m.actuatedJoints())
            if (m.joints()[j].qIndex == c)
                name = m.joints()[j].name;
        for (double step : { 0.15, -0.15, 0.3, -0.3 }) {
            Variant v{ "joint " + name + " " + degrees(step), base, preshape, closed };
            v.preshape[c] = v.closed[c] = std::clamp(preshape[c] + step, lower[c], upper[c]);
            out.push_back(std::move(v));
        }
    }
    // The hand's own templates: approaches along the object's principal axes, rolled in 45 degree
    // steps, with the point where the fingertips meet half closed at the object's centre, and
    // backed off along the approach by fractions of the object's extent there.
    model::forwardKinematics(m, state, 0.5 * (preshape + closed));
    const Eigen::Vector3d meetInBase = base.inverse() * centroid(model::fingertipPoints(hand, state));
    const Eigen::VectorXd opposed
        = opposedPreshape(hand, preshape, closingTarget(hand, base, preshape, closed, centre));
    std::vector<std::pair<const char *, Eigen::VectorXd>> preshapes{ { "", preshape } };
    if (!opposed.isApprox(preshape, 1e-9))
        preshapes.push_back({ ", fingers opposed", opposed });
    const Eigen::Vector3d approachInBase = base.linear().transpose() * approach;
    const Eigen::Matrix3d axes = objectPose.linear() * g.object().measures.principalAxes;
    const Eigen::Vector3d extents = g.object().measures.extents;
    const char *names[3] = { "first", "second", "third" };
    const std::size_t firstTemplate = out.size();
    for (int i = 0; i < 3; ++i)
        for (int sign : { 1, -1 })
            for (int roll = 0; roll < 4; ++roll)
                for (double back : { 0.0, 0.3 })
                    for (const auto &[how, open] : preshapes) {
                        const Eigen::Vector3d to = -sign * axes.col(i); // the approach, toward the centre
                        Eigen::Isometry3d placed = Eigen::Isometry3d::Identity();
                        placed.linear() = (Eigen::AngleAxisd(roll * 0.25 * std::numbers::pi, to)
                            * Eigen::Quaterniond::FromTwoVectors(approachInBase, to))
                                              .toRotationMatrix();
                        placed.translation() = centre - back * extents[i] * to - placed.linear() * meetInBase;
                        char what[160];
                        std::snprintf(what, sizeof what,
                            "template: approach along the %s axis%s, rolled %d degrees%s%s%s", names[i],
                            sign > 0 ? "" : " reversed", roll * 45, back != 0.0 ? ", palm back " : "",
                            back != 0.0 ? millimetres(back * extents[i]).c_str() : "", how);
                        Variant v{ what, placed, open, closingTarget(hand, placed, open, closed, centre) };
                        out.push_back(std::move(v));
                    }
    const std::size_t firstEnclosure = out.size();
    const std::vector<Eigen::Vector3d> points = objectPoints(g.object(), objectPose);
    addEnclosures(hand, preshape, axes, extents, centre, points, out);
    // Each template at the centre and each enclosure also moved along its approach until the palm
    // meets the object, the fingers open (approach to contact): where it would stand inside (a box
    // wider than the fingers reach), slid back to the surface; where it stands clear, slid in.
    const std::size_t placed = out.size();
    double reach = 0.0;
    for (const Eigen::Vector3d &p : points)
        reach = std::max(reach, (p - centre).norm());
    for (std::size_t i = firstTemplate; i < placed; ++i) {
        if (out[i].what.find("palm back") != std::string::npos)
            continue;
        const Variant v = out[i];
        state.base = v.base;
        model::forwardKinematics(m, state, v.preshape);
        // A template closes toward what brings its fingertips nearer the centre from where it now
        // stands; an enclosure keeps its own narrower sphere or cylinder.
        const Eigen::VectorXd *toward = i < firstEnclosure ? &closed : nullptr;
        addAtContact(g, v, approachDirection(hand, state), objectPose, reach, centre, toward, out);
    }
    return out;
}

} // namespace

RefinementResult refineGrasp(const GraspGeometry &g, const Eigen::Isometry3d &handBase, const Eigen::VectorXd &preshape,
    const Eigen::VectorXd &closed, const Eigen::Isometry3d &objectPose, const RefinementOptions &o,
    const RefinementProgress &progress)
{
    const bool searching = o.search && o.validate;
    const double firstShare = searching ? 0.35 : 1.0;
    // The grasp given, on a fresh thread too (see the candidates below), reporting progress.
    RefinementResult first;
    std::thread([&] {
        first = refineCandidate(g, handBase, preshape, closed, objectPose, o,
            [&](double f, const std::string &stage) { return !progress || progress(firstShare * f, stage); });
    }).join();
    auto attempt = [](const std::string &what, const RefinementResult &r) {
        SearchAttempt a;
        a.what = what;
        a.passed = r.validation && r.validation->passed;
        a.reason = r.validation ? r.validation->reason : r.notValidated.empty() ? "not validated" : r.notValidated;
        a.contacts = static_cast<int>(r.contacts.size());
        a.forceClosure = r.after.forceClosure;
        a.epsilon = r.after.epsilonL1;
        a.translation = r.validation ? r.validation->maxTranslation : 0.0;
        return a;
    };
    first.attempts.push_back(attempt("as given", first));
    if (first.cancelled || !searching || (first.validation && first.validation->passed))
        return first;

    // Close every variant and rank them; the best are refined and validated.
    std::vector<Variant> tries = variants(g, first.handBase, first.preshape, closed, objectPose);
    QualityOptions qo;
    qo.friction = o.friction.value_or(g.object().surface.friction);
    qo.coneEdges = o.coneEdges;
    qo.torsion = torsionalFriction(qo.friction, o.padRadius);
    qo.volume = qo.linf = false;
    for (Variant &v : tries) {
        const ClosingResult c = closeFingers(g, v.base, v.preshape, v.closed, objectPose, o.closing);
        const auto contacts = qualityContacts(c.contacts);
        v.weight = weightScore(g, c.contacts, objectPose, o, qo.friction);
        v.score = closingScore(c, contacts.empty() ? GraspQuality{} : evaluateGrasp(contacts, qo)) + v.weight;
        ++first.evaluations;
    }
    std::stable_sort(tries.begin(), tries.end(), [](const Variant &a, const Variant &b) { return a.score > b.score; });
    {
        int all = 0, down = 0;
        for (const Variant &v : tries) {
            all += v.weight >= 2.0;
            down += v.weight == 1.0;
        }
        char line[200];
        std::snprintf(line, sizeof line,
            "search: %d grasps closed; the fingers' forces can hold the weight in %d in every direction, in %d more "
            "with gravity along -z only",
            static_cast<int>(tries.size()), all, down);
        first.log.push_back(line);
    }
    if (progress && !progress(firstShare + 0.05, "search")) {
        first.cancelled = true;
        return first;
    }

    RefinementOptions quick = o;
    quick.search = false;
    quick.maxIterations = o.searchIterations;
    quick.validation.stopAtFailure = true;
    quick.wholeHand = false; // for the one chosen only
    quick.maxPenetration = kCandidateInside;
    // Candidates whose fingers stay inside the object are not validated and do not count: up to
    // searchValidations are, of at most twice as many refined.
    const int total = std::min<int>(2 * o.searchValidations, static_cast<int>(tries.size()));
    const int batch = std::max(1, o.searchBatch);
    const int jobs = std::max(1, o.searchJobs);
    std::vector<RefinementResult> done;
    int best = -1, validated = 0;
    for (int start = 0; start < total && best < 0 && validated < o.searchValidations; start += batch) {
        const int n = std::min({ batch, total - start, o.searchValidations - validated });
        std::vector<RefinementResult> results(static_cast<std::size_t>(n));
        // Each candidate on a thread of its own, `jobs` at a time: the solvers keep per-thread
        // state (Clp's programme), and a candidate must not depend on what its thread did before,
        // or the verdicts would change with the number of jobs.
        for (int from = 0; from < n; from += jobs) {
            std::vector<std::thread> workers;
            for (int i = from; i < std::min(n, from + jobs); ++i)
                workers.emplace_back([&, i] {
                    const Variant &v = tries[static_cast<std::size_t>(start + i)];
                    results[static_cast<std::size_t>(i)]
                        = refineCandidate(g, v.base, v.preshape, v.closed, objectPose, quick, {});
                });
            for (std::thread &t : workers)
                t.join();
        }
        for (int i = 0; i < n; ++i) {
            RefinementResult &r = results[static_cast<std::size_t>(i)];
            first.attempts.push_back(attempt(tries[static_cast<std::size_t>(start + i)].what, r));
            first.evaluations += r.evaluations;
            validated += r.validation.has_value();
            done.push_back(std::move(r));
        }
        // The best that passed so far: epsilon, then the least drift.
        for (std::size_t i = 0; i < done.size(); ++i) {
            const SearchAttempt &a = first.attempts[i + 1];
            if (!a.passed)
                continue;
            const SearchAttempt *b = best >= 0 ? &first.attempts[static_cast<std::size_t>(best) + 1] : nullptr;
            if (!b || a.epsilon > b->epsilon + 1e-9
                || (std::abs(a.epsilon - b->epsilon) <= 1e-9 && a.translation < b->translation))
                best = static_cast<int>(i);
        }
        const double share = std::max(double(validated) / o.searchValidations, double(start + n) / total);
        if (progress && !progress(firstShare + 0.05 + (1.0 - firstShare - 0.05) * share, "search")) {
            first.cancelled = true;
            return first;
        }
    }
    char line[400];
    for (std::size_t i = 1; i < first.attempts.size(); ++i) {
        const SearchAttempt &a = first.attempts[i];
        std::snprintf(line, sizeof line, "  tried %s: %d contacts, %s, epsilon %.4f: %s", a.what.c_str(), a.contacts,
            a.forceClosure ? "force closure" : "no force closure", a.epsilon, a.passed ? "passed" : a.reason.c_str());
        first.log.push_back(line);
    }
    if (best < 0) {
        std::snprintf(line, sizeof line, "search: none of %d other grasps passed validation; the grasp given is kept",
            static_cast<int>(done.size()));
        first.log.push_back(line);
        return first;
    }
    RefinementResult chosen = std::move(done[static_cast<std::size_t>(best)]);
    if (o.wholeHand && !chosen.contacts.empty() && !g.hand().fingers.empty())
        runWholeHand(chosen, g, objectPose, o);
    chosen.before = first.before;
    chosen.contactsBefore = first.contactsBefore;
    const SearchAttempt chosenAttempt = first.attempts[static_cast<std::size_t>(best) + 1];
    chosen.attempts = std::move(first.attempts);
    chosen.chosen = best + 1;
    chosen.evaluations = first.evaluations;
    std::vector<std::string> log = first.log;
    std::snprintf(line, sizeof line, "search: %s passed (attempt %d of %d)", chosenAttempt.what.c_str(), best + 2,
        static_cast<int>(done.size()) + 1);
    log.push_back(line);
    for (const std::string &l : chosen.log)
        if (!l.starts_with("closed"))
            log.push_back("  " + l);
    chosen.log = std::move(log);
    return chosen;
}

} // namespace gw::sim
