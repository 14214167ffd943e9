#include "sim/refinement/refinement.h"

#include "refinement/grasp_search.h"

#include "model/bodies/hand.h"
#include "model/bodies/object.h"
#include "model/kinematics/kinematics.h"

#include <Eigen/QR>

#include <algorithm>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>

namespace gw::sim {

std::vector<Contact> qualityContacts(const std::vector<FoundContact> &contacts)
{
    std::vector<Contact> out;
    for (const FoundContact &c : contacts)
        out.push_back({ c.point, c.normal });
    return out;
}

namespace {

struct Candidate {
    Eigen::Isometry3d base;
    Eigen::VectorXd preshape, closed;
    ClosingResult closing;
    GraspQuality quality;
    double score = -1e9;
};

std::string describe(const char *what, const GraspQuality &q, std::size_t contacts)
{
    char line[160];
    std::snprintf(line, sizeof line, "%s: %zu contacts, %s, epsilon %.4f, rank %d", what, contacts,
        q.forceClosure ? "force closure" : "no force closure", q.epsilonL1, q.graspMatrixRank);
    return line;
}

} // namespace

double closingScore(const ClosingResult &c, const GraspQuality &q)
{
    double penetration = 0.0;
    for (const FoundContact &f : c.contacts)
        penetration += std::max(0.0, -f.distance - 1e-3);
    penetration += std::max(0.0, c.linkagePenetration - 1e-3);
    const double quality = q.forceClosure ? q.epsilonL1 : -1.0 + 0.1 * static_cast<double>(c.contacts.size());
    return quality - 100.0 * penetration;
}

Eigen::Vector3d centroid(const std::vector<Eigen::Vector3d> &points)
{
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d &p : points)
        c += p / double(points.size());
    return c;
}

Eigen::Vector3d approachDirection(const model::Hand &hand, const model::KinematicState &state)
{
    const Eigen::Vector3d palm = model::linkWorldPose(state, std::max(0, hand.palmLink)).translation();
    const Eigen::Vector3d tips = centroid(model::fingertipPoints(hand, state));
    return (tips - palm).norm() > 1e-6 ? Eigen::Vector3d((tips - palm).normalized())
                                       : Eigen::Vector3d(state.base.linear().col(2));
}

ForceProblem weightProblem(const model::Hand &hand, const model::GraspObject &object,
    const std::vector<FoundContact> &contacts, const Eigen::Isometry3d &objectPose, const RefinementOptions &o,
    double friction)
{
    ForceProblem fp;
    fp.friction = friction;
    fp.coneEdges = o.coneEdges;
    fp.torsion = torsionalFriction(friction, o.padRadius);
    fp.maxAngle = o.maxForceAngle;
    for (const FoundContact &c : contacts) {
        const model::Finger *f = c.finger >= 0 ? &hand.fingers[c.finger] : nullptr;
        fp.contacts.push_back({ c.point, c.normal, f ? f->weight : 1.0, f ? f->maxForce : 10.0 });
    }
    // The weight in every direction the validation turns it to: the forces are a squeeze that
    // holds it in any of them.
    const Eigen::Vector3d centre = objectPose * object.mass.centerOfMass;
    if (o.validation.directions == GravityDirections::Down)
        fp.externalWrench = gravityWrench(object.mass.mass, centre, o.validation.gravity);
    else
        for (const GravityDirection &d : gravityDirections(o.validation, objectPose))
            fp.externalWrenches.push_back(
                { "with gravity along " + d.name, gravityWrench(object.mass.mass, centre, d.gravity) });
    return fp;
}

void runWholeHand(
    RefinementResult &r, const GraspGeometry &g, const Eigen::Isometry3d &objectPose, const RefinementOptions &o)
{
    const model::Hand &hand = g.hand();
    const int thumb = activeFinger(hand);
    double target = 0.0;
    for (std::size_t i = 0; i < r.contacts.size(); ++i)
        if (r.contacts[i].finger == thumb && !r.forces.forces.empty())
            target += r.forces.forces[i].dot(r.contacts[i].normal);
    target = std::max(o.minimumActiveForce, target);
    ForceControlOptions fc = o.wholeHandControl;
    fc.gravity = o.validation.gravity;
    r.wholeHand = holdWholeHand(hand, r.handBase, r.q, g.object(), objectPose, thumb, target, fc);
    double passive = 0.0;
    for (double p : r.wholeHand->passiveReadings)
        passive += p;
    char line[240];
    std::snprintf(line, sizeof line,
        "whole-hand force control: %s %.2f N of %.2f N, passive %.2f N, object %s (%.1f mm/s)",
        hand.fingers[thumb].name.c_str(), r.wholeHand->meanActiveReading, target, passive,
        r.wholeHand->holds ? "held" : "not held", r.wholeHand->finalSpeed * 1000.0);
    r.log.push_back(line);
}

namespace {

/// Closes the fingers of a candidate and scores it: what every step of position refinement does.
struct Closer {
    const GraspGeometry &g;
    const Eigen::Isometry3d &objectPose;
    const RefinementOptions &o;
    const QualityOptions &qo;
    int &evaluations;
    void operator()(Candidate &c) const
    {
        c.closing = closeFingers(g, c.base, c.preshape, c.closed, objectPose, o.closing);
        const auto contacts = qualityContacts(c.closing.contacts);
        c.quality = contacts.empty() ? GraspQuality{} : evaluateGrasp(contacts, qo);
        c.score = closingScore(c.closing, c.quality);
        ++evaluations;
    }
};

/// Position refinement: a pattern search over translations along the base's axes and the approach
/// (palm offset), rotations about the object's centre, and the spread joints, each step halved when
/// none helps. False when cancelled.
bool refinePosition(Candidate &best, const GraspGeometry &g, const Eigen::Isometry3d &objectPose,
    const RefinementOptions &o, const Closer &close, const RefinementProgress &progress)
{
    const model::Hand &hand = g.hand();
    model::KinematicState state(*hand.model);
    state.base = best.base;
    model::forwardKinematics(*hand.model, state, best.preshape);
    const Eigen::Vector3d approach = approachDirection(hand, state);
    const Eigen::Vector3d centre = objectPose * g.object().measures.centroid;
    std::vector<int> spread;
    for (int c = 0; c < hand.model->nq(); ++c)
        if (best.preshape[c] == best.closed[c])
            spread.push_back(c);
    const Eigen::VectorXd lower = hand.model->lowerLimits(), upper = hand.model->upperLimits();

    double scale = 1.0;
    for (int it = 0; it < o.maxIterations && scale >= o.minimumStep; ++it) {
        std::vector<Candidate> tries;
        auto moved = [&](const Eigen::Isometry3d &worldMove) {
            Candidate c = best;
            c.base = worldMove * best.base;
            tries.push_back(std::move(c));
        };
        for (int sign : { -1, 1 }) {
            const double t = sign * scale * o.translationStep, a = sign * scale * o.rotationStep;
            for (int axis = 0; axis < 3; ++axis)
                moved(Eigen::Isometry3d(Eigen::Translation3d(t * best.base.linear().col(axis))));
            moved(Eigen::Isometry3d(Eigen::Translation3d(t * approach)));
            for (int axis = 0; axis < 3; ++axis)
                moved(Eigen::Translation3d(centre) * Eigen::AngleAxisd(a, best.base.linear().col(axis))
                    * Eigen::Translation3d(-centre));
            for (int c : spread) {
                Candidate s = best;
                const double v = std::clamp(best.preshape[c] + sign * scale * o.jointStep, lower[c], upper[c]);
                s.preshape[c] = s.closed[c] = v;
                tries.push_back(std::move(s));
            }
        }
        bool improved = false;
        for (Candidate &c : tries) {
            close(c);
            if (c.score > best.score + 1e-6) {
                best = c;
                improved = true;
            }
        }
        if (!improved)
            scale *= 0.5;
        if (progress && !progress(0.05 + 0.45 * (it + 1) / o.maxIterations, "position refinement"))
            return false;
    }
    return true;
}

/// Force refinement: the forces that hold the object's weight in every direction of gravity, as
/// large as the fingers allow; where none do, those that hold the largest share of it with gravity
/// along the first direction.
void refineForces(RefinementResult &r, const GraspGeometry &g, const Eigen::Isometry3d &objectPose,
    const RefinementOptions &o, double friction)
{
    const ForceProblem fp = weightProblem(g.hand(), g.object(), r.contacts, objectPose, o, friction);
    r.forces = optimizeForces(fp);
    char line[400];
    if (!r.forces.feasible && !fp.externalWrenches.empty()) {
        // No squeeze holds it in every direction (no force closure: it rests on the palm, or two
        // fingers pinch it): the fingers press with the forces for the first direction, the paper's
        // lift, and the validation tells which directions it survives.
        const std::string six = r.forces.reason;
        ForceProblem down = fp;
        down.externalWrench = fp.externalWrenches.front().wrench;
        down.externalWrenches.clear();
        r.forces = optimizeLargestShare(down);
        std::snprintf(line, sizeof line,
            "force refinement: no forces hold it in every direction (%s); pressing with those for gravity along %s",
            six.c_str(), gravityDirections(o.validation, objectPose).front().name.c_str());
        r.log.push_back(line);
    }
    if (r.forces.feasible)
        std::snprintf(line, sizeof line, "force refinement: objective %.4f, residual %.2e", r.forces.objective,
            r.forces.residual);
    else if (!r.forces.forces.empty())
        std::snprintf(line, sizeof line,
            "force refinement: infeasible: %s; pressing with the forces that hold %.0f %% of it",
            r.forces.reason.c_str(), 100.0 * r.forces.share);
    else
        std::snprintf(line, sizeof line, "force refinement: infeasible: %s", r.forces.reason.c_str());
    r.log.push_back(line);
}

/// The deepest link in the object, and how deep (metres): a contact deeper than the closing can
/// leave (a finger through a mug's wall, that no opening of it takes out), or a link of no finger.
std::pair<int, double> deepestLink(const RefinementResult &r, const ClosingResult &closing)
{
    int link = closing.linkageLink;
    double inside = closing.linkagePenetration;
    for (const FoundContact &c : r.contacts)
        if (-c.distance > inside) {
            inside = -c.distance;
            link = c.link;
        }
    return { link, inside };
}

/// Validation in the simulation, unless a link is so deep in the object that the physics would
/// throw it at its release. False when cancelled.
bool validateResult(RefinementResult &r, const ClosingResult &closing, const GraspGeometry &g,
    const Eigen::Isometry3d &objectPose, const RefinementOptions &o, double torsion, const RefinementProgress &progress)
{
    const model::Hand &hand = g.hand();
    const auto [link, inside] = deepestLink(r, closing);
    if (link >= 0 && inside > o.maxPenetration) {
        char line[240];
        std::snprintf(line, sizeof line, "%s is %.1f mm inside the object (more than %.1f mm): not simulated",
            hand.model->links()[link].name.c_str(), inside * 1000.0, o.maxPenetration * 1000.0);
        r.notValidated = line;
        r.log.push_back(std::string("validation: ") + line);
        return true;
    }
    const double from = r.wholeHand ? 0.65 : 0.55; // progress at the start of the validation
    std::vector<Eigen::Vector3d> forces;
    for (std::size_t i = 0; i < r.contacts.size(); ++i)
        forces.push_back(!r.forces.forces.empty()
                ? r.forces.forces[i]
                : r.contacts[i].normal * (hand.fingers.empty() ? 2.0 : 0.5 * hand.fingers.front().maxForce));
    ValidationOptions vo = o.validation;
    vo.torsion = torsion;
    r.validation = validateGrasp(hand, r.handBase, r.q, r.contacts, forces, g.object(), objectPose, vo,
        [&](double f) { return !progress || progress(from + (1.0 - from) * f, "validation"); });
    if (r.validation->cancelled)
        return false;
    int held = 0;
    for (const ValidationRun &d : r.validation->directions)
        held += d.passed;
    char line[400], where[80];
    if (vo.directions == GravityDirections::Down)
        std::snprintf(where, sizeof where, "gravity down only, the paper's single lift");
    else
        std::snprintf(where, sizeof where, "%d of %zu directions of gravity held", held,
            gravityDirections(vo, objectPose).size());
    std::snprintf(line, sizeof line, "validation: %s (%s; drift %.1f mm, %.1f degrees over %.1f s)",
        r.validation->passed ? "passed" : r.validation->reason.c_str(), where, r.validation->maxTranslation * 1000.0,
        r.validation->maxRotation * 180.0 / 3.141592653589793, r.validation->simulatedSeconds);
    r.log.push_back(line);
    return true;
}

} // namespace

RefinementResult refineCandidate(const GraspGeometry &g, const Eigen::Isometry3d &handBase,
    const Eigen::VectorXd &preshape, const Eigen::VectorXd &closed, const Eigen::Isometry3d &objectPose,
    const RefinementOptions &o, const RefinementProgress &progress)
{
    const double friction = o.friction.value_or(g.object().surface.friction);
    QualityOptions qo;
    qo.friction = friction;
    qo.coneEdges = o.coneEdges;
    qo.torsion = torsionalFriction(friction, o.padRadius);
    qo.linf = false;
    RefinementResult r;
    auto cancelled = [&] {
        r.cancelled = true;
        return r;
    };

    const Closer close{ g, objectPose, o, qo, r.evaluations };
    Candidate best{ handBase, preshape, closed, {}, {}, 0.0 };
    close(best);
    r.before = best.quality;
    r.contactsBefore = static_cast<int>(best.closing.contacts.size());
    r.log.push_back(describe("closed", best.quality, best.closing.contacts.size()));
    if (progress && !progress(0.05, "closing"))
        return cancelled();
    if (!refinePosition(best, g, objectPose, o, close, progress))
        return cancelled();
    qo.linf = true;
    const auto contacts = qualityContacts(best.closing.contacts);
    r.after = contacts.empty() ? GraspQuality{} : evaluateGrasp(contacts, qo);
    r.handBase = best.base;
    r.preshape = best.preshape;
    r.closed = best.closed;
    r.q = best.closing.q;
    r.contacts = best.closing.contacts;
    r.log.push_back(describe("position refinement", r.after, r.contacts.size()) + " after "
        + std::to_string(r.evaluations) + " closings");

    if (!r.contacts.empty())
        refineForces(r, g, objectPose, o, friction);
    if (progress && !progress(0.55, "force refinement"))
        return cancelled();
    if (o.wholeHand && !r.contacts.empty() && !g.hand().fingers.empty()) {
        runWholeHand(r, g, objectPose, o);
        if (progress && !progress(0.65, "whole-hand force control"))
            return cancelled();
    }
    if (o.validate && !r.contacts.empty() && !validateResult(r, best.closing, g, objectPose, o, qo.torsion, progress))
        return cancelled();
    if (progress)
        progress(1.0, "done");
    return r;
}

model::GraspQualityRecord qualityRecord(const GraspQuality &quality, double friction, int coneEdges)
{
    model::GraspQualityRecord q;
    q.forceClosure = quality.forceClosure;
    q.epsilonL1 = quality.epsilonL1;
    q.volumeL1 = quality.volumeL1;
    q.epsilonLinf = quality.epsilonLinf;
    q.graspMatrixRank = quality.graspMatrixRank;
    q.friction = friction;
    q.coneEdges = coneEdges;
    return q;
}

void storeRefinement(const RefinementResult &r, const model::Hand &hand, const Eigen::Isometry3d &objectPose,
    const RefinementOptions &o, double friction, model::Grasp &grasp)
{
    const Eigen::Isometry3d toObject = objectPose.inverse();
    auto joints = [&](const Eigen::VectorXd &q) { // the actuated joints by name
        model::JointValues out;
        for (int j : hand.model->actuatedJoints())
            out[hand.model->joints()[j].name] = q[hand.model->joints()[j].qIndex];
        return out;
    };
    grasp.wrist = toObject * r.handBase;
    grasp.joints = joints(r.q);
    std::vector<model::GraspContact> contacts;
    for (std::size_t i = 0; i < r.contacts.size(); ++i) {
        const FoundContact &c = r.contacts[i];
        model::GraspContact gc;
        gc.finger = c.finger >= 0 ? hand.fingers[c.finger].name : "palm";
        gc.link = hand.model->links()[c.link].name;
        gc.point = toObject * c.point;
        gc.normal = toObject.linear() * c.normal;
        for (const model::GraspContact &old : grasp.contacts)
            if (old.finger == gc.finger) {
                gc.active = old.active;
                gc.force = old.force;
            }
        if (!r.forces.forces.empty()) {
            gc.appliedForce = toObject.linear() * r.forces.forces[i];
            gc.force = r.forces.forces[i].dot(c.normal);
        }
        contacts.push_back(gc);
    }
    grasp.contacts = std::move(contacts);
    // The closing refined, as the path's preshape and close waypoints: the stored grasp closes
    // again as it did here (refinementInputs reads them), so its validation can be rerun.
    if (r.preshape.size() == r.q.size() && r.closed.size() == r.q.size()) {
        // Each at the refined wrist; one the grasp lacks is added at `time`.
        auto waypoint = [&](const std::string &phase, double time, const Eigen::VectorXd &q) {
            auto w = std::find_if(
                grasp.path.begin(), grasp.path.end(), [&](const model::GraspWaypoint &p) { return p.phase == phase; });
            if (w == grasp.path.end())
                w = grasp.path.insert(w, { phase, time, {}, {} });
            w->joints = joints(q);
            w->wrist = grasp.wrist;
        };
        waypoint("preshape", 1.0, r.preshape);
        waypoint("close", 2.0, r.closed);
        // As a robot executes it (DexGraspBench's pregrasp, grasp and squeeze): where the fingers
        // touched, then where the squeeze settled in the validation.
        waypoint("grasp", 2.0, r.q);
        if (r.validation && r.validation->squeezed.size() == r.q.size())
            waypoint("squeeze", 2.3, r.validation->squeezed);
        else
            std::erase_if(grasp.path, [](const model::GraspWaypoint &w) { return w.phase == "squeeze"; });
        std::stable_sort(grasp.path.begin(), grasp.path.end(),
            [](const model::GraspWaypoint &a, const model::GraspWaypoint &b) { return a.time < b.time; });
    }
    grasp.quality = qualityRecord(r.after, friction, o.coneEdges);
    if (r.validation)
        grasp.validation = validationRecord(*r.validation, o.validation);
    grasp.provenance.method = "refined";
    char stamp[32];
    const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    std::tm utc{};
    gmtime_r(&now, &utc);
    std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%SZ", &utc);
    grasp.provenance.time = stamp;
}

Eigen::VectorXd closingTarget(const model::Hand &hand, const Eigen::Isometry3d &handBase, const Eigen::VectorXd &start,
    const Eigen::VectorXd &closed, const Eigen::Vector3d &objectCentre)
{
    const model::KinematicModel &m = *hand.model;
    model::KinematicState state(m);
    state.base = handBase;
    auto spread = [&](const Eigen::VectorXd &q) {
        model::forwardKinematics(m, state, q);
        double sum = 0.0;
        for (const model::Finger &f : hand.fingers)
            sum += (model::linkWorldPose(state, f.tipLink) * f.contactPoint - objectCentre).norm();
        return sum;
    };
    const double now = spread(start);
    Eigen::VectorXd target = start;
    for (int c = 0; c < m.nq(); ++c) {
        const double step = closed[c] - start[c];
        if (std::abs(step) < 1e-12)
            continue;
        Eigen::VectorXd probe = start;
        probe[c] += std::clamp(step, -0.02, 0.02);
        if (spread(probe) < now - 1e-6)
            target[c] = closed[c];
    }
    return target;
}

Eigen::VectorXd openedGrasp(const model::Hand &hand, const Eigen::Isometry3d &handBase, const Eigen::VectorXd &q,
    const std::vector<FoundContact> &contacts, double distance)
{
    const model::KinematicModel &m = *hand.model;
    model::KinematicState state(m);
    state.base = handBase;
    Eigen::VectorXd out = q;
    for (const FoundContact &c : contacts) {
        if (c.finger < 0)
            continue;
        model::forwardKinematics(m, state, out);
        const Eigen::Vector3d inLink = model::linkWorldPose(state, c.link).inverse() * c.point;
        const Eigen::Vector3d goal = c.point - distance * c.normal;
        for (int it = 0; it < 50; ++it) {
            model::forwardKinematics(m, state, out);
            const Eigen::Vector3d now = model::linkWorldPose(state, c.link) * inLink;
            if ((goal - now).norm() < 1e-5)
                break;
            const Eigen::MatrixXd j = handBase.linear() * model::fingerJacobian(hand, state, c.link, inLink);
            Eigen::Vector3d step = goal - now;
            if (step.norm() > 0.002)
                step *= 0.002 / step.norm();
            out += j.completeOrthogonalDecomposition().solve(step);
            out = model::clampToLimits(m, out);
        }
    }
    return out;
}

} // namespace gw::sim
