#include "sim/validation/validation.h"

#include "sim/physics/grasp_simulation.h"

#include "validation/finger_pressing.h"

#include "model/bodies/hand.h"
#include "model/bodies/object.h"
#include "model/kinematics/kinematics.h"

#include <Eigen/SVD>

#include <atomic>
#include <mutex>
#include <thread>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace gw::sim {

using detail::ContactTracker;
using detail::FingerTorques;
using detail::fingerTorques;

namespace {

/// Simulated seconds of one direction's run: squeeze, lift and hold, and the shake where it has one.
double runDuration(const ValidationOptions &o, bool shake)
{
    return o.settle + o.lift + o.hold + (shake ? 3.0 * o.shakeDuration : 0.0);
}

} // namespace

double validationDuration(const ValidationOptions &o)
{
    return o.directions == GravityDirections::Down ? runDuration(o, true)
                                                   : runDuration(o, true) + 5.0 * runDuration(o, false);
}

std::vector<GravityDirection> gravityDirections(const ValidationOptions &o, const Eigen::Isometry3d &objectPose)
{
    if (o.directions == GravityDirections::Down)
        return { { "down", o.gravity, true } };
    const Eigen::Matrix3d axes = o.gravityFrame.value_or(objectPose.linear());
    const double g = o.gravity.norm();
    return { { "-z", -g * axes.col(2), true }, { "+z", g * axes.col(2), false }, { "+x", g * axes.col(0), false },
        { "-x", -g * axes.col(0), false }, { "+y", g * axes.col(1), false }, { "-y", -g * axes.col(1), false } };
}

namespace {

/// The gravity the object feels at time t: none while settling, ramping in during the lift, then
/// g minus the shake's acceleration along x, y and z in turn.
Eigen::Vector3d apparentGravity(const ValidationOptions &o, const GravityDirection &d, double t)
{
    if (t < o.settle)
        return Eigen::Vector3d::Zero();
    if (t < o.settle + o.lift)
        return d.gravity * ((t - o.settle) / o.lift);
    const double shaking = t - (o.settle + o.lift + o.hold);
    if (!d.shake || shaking < 0.0 || o.shakeDuration <= 0.0)
        return d.gravity;
    const int axis = std::min(2, static_cast<int>(shaking / o.shakeDuration));
    const double tau = shaking - axis * o.shakeDuration;
    Eigen::Vector3d a = Eigen::Vector3d::Zero();
    a[axis] = o.shakeAcceleration * std::sin(2.0 * std::numbers::pi * o.shakeFrequency * tau);
    return d.gravity - a;
}

std::string millimetres(double metres)
{
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.1f mm", metres * 1000.0);
    return buffer;
}

std::string seconds(double t)
{
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.2f s", t);
    return buffer;
}

std::string degrees(double radians)
{
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.1f degrees", radians * 180.0 / std::numbers::pi);
    return buffer;
}

/// The phases of a run with these options, in order.
std::vector<ValidationPhase> validationPhases(const ValidationOptions &o, bool shake)
{
    std::vector<ValidationPhase> p;
    double t = 0.0;
    auto add = [&](const char *name, double length) {
        p.push_back({ name, t, t + length });
        t += length;
    };
    add("settle", o.settle);
    add("lift", o.lift);
    add("hold", o.hold);
    if (!shake)
        return p;
    add("shake x", o.shakeDuration);
    add("shake y", o.shakeDuration);
    add("shake z", o.shakeDuration);
    return p;
}

ValidationPhase &phaseAt(std::vector<ValidationPhase> &phases, double t)
{
    for (ValidationPhase &p : phases)
        if (t < p.end)
            return p;
    return phases.back();
}

/// Per link, the link that carries it: itself, or the first ancestor whose joint moves (a fingertip
/// fixed to its distal link is one body with it).
std::vector<int> bodyLinks(const model::KinematicModel &m)
{
    std::vector<int> body(m.links().size());
    for (int l = 0; l < static_cast<int>(body.size()); ++l)
        body[static_cast<std::size_t>(l)] = m.bodyOf(l);
    return body;
}

/// The normal force through each contact of the grasp: the physics' contact points on its link's
/// body (`body`: bodyLinks), each given to the nearest contact of that body.
std::vector<double> contactForces(
    const std::vector<int> &body, const std::vector<SimulationContact> &sim, const std::vector<FoundContact> &grasp)
{
    std::vector<double> out(grasp.size(), 0.0);
    for (const SimulationContact &c : sim) {
        int best = -1;
        double nearest = 0.0;
        for (std::size_t i = 0; i < grasp.size(); ++i) {
            if (body[static_cast<std::size_t>(grasp[i].link)] != body[static_cast<std::size_t>(c.link)])
                continue;
            const double d = (grasp[i].point - c.point).squaredNorm();
            if (best < 0 || d < nearest) {
                best = static_cast<int>(i);
                nearest = d;
            }
        }
        if (best >= 0)
            out[static_cast<std::size_t>(best)] += c.normalForce;
    }
    return out;
}

} // namespace

ValidationResult validateGrasp(const model::Hand &hand, const Eigen::Isometry3d &handBase, const Eigen::VectorXd &q,
    const std::vector<FoundContact> &contacts, const std::vector<double> &normalForces,
    const model::GraspObject &object, const Eigen::Isometry3d &objectPose, const ValidationOptions &o,
    const std::function<bool(double)> &progress)
{
    std::vector<Eigen::Vector3d> forces;
    for (std::size_t i = 0; i < contacts.size(); ++i)
        forces.push_back(contacts[i].normal * (i < normalForces.size() ? normalForces[i] : 2.0));
    return validateGrasp(hand, handBase, q, contacts, forces, object, objectPose, o, progress);
}

namespace {

/// The drift of one step into the run's and its phase's largest, and the verdict: the first time
/// the object moved or turned past its tolerance.
void judge(ValidationRun &r, const model::DriftSample &d, const ValidationOptions &o)
{
    r.maxTranslation = std::max(r.maxTranslation, d.translation);
    r.maxRotation = std::max(r.maxRotation, d.rotation);
    ValidationPhase &phase = phaseAt(r.phases, d.time - 0.5 * o.step);
    phase.reached = true;
    phase.maxTranslation = std::max(phase.maxTranslation, d.translation);
    phase.maxRotation = std::max(phase.maxRotation, d.rotation);
    if (r.reason.empty() && d.translation > o.translationTolerance)
        r.reason = "the object moved " + millimetres(d.translation) + " in the hand at " + seconds(d.time)
            + " (tolerance " + millimetres(o.translationTolerance) + ")";
    else if (r.reason.empty() && d.rotation > o.rotationTolerance)
        r.reason = "the object turned " + degrees(d.rotation) + " in the hand at " + seconds(d.time) + " (tolerance "
            + degrees(o.rotationTolerance) + ")";
    if (!r.reason.empty() && r.failedPhase.empty())
        r.failedPhase = phase.name;
}

/// A run whose object stayed in the hand fails when a contact carried far more than the hand can
/// press with (ValidationOptions::wedgedForce).
void judgeWedged(ValidationRun &r, const model::Hand &hand, const model::GraspObject &object,
    const ValidationOptions &o, const GravityDirection &direction)
{
    if (!(o.wedgedForce > 0.0))
        return;
    double pressing = object.mass.mass * direction.gravity.norm();
    for (const model::Finger &f : hand.fingers)
        pressing += f.maxForce;
    for (const ContactTrace &c : r.contacts)
        if (c.meanForce > o.wedgedForce * pressing) {
            const std::string link = c.link >= 0 ? hand.model->links()[c.link].name : "a link";
            char line[300];
            std::snprintf(line, sizeof line,
                "the object is wedged: %s pressed on it with %.0f N on average, %.0f times what the fingers press "
                "with and its weight together (links overlap it)",
                link.c_str(), c.meanForce, c.meanForce / pressing);
            r.reason = line;
            return;
        }
}

/// One direction's run in a physics world of its own. `tick` is told every 100 steps and returns
/// false to cancel (the run then ends, `cancelled` set).
ValidationRun runDirection(const model::Hand &hand, const Eigen::Isometry3d &handBase, const Eigen::VectorXd &q,
    const std::vector<FoundContact> &contacts, const std::vector<Eigen::Vector3d> &forces,
    const model::GraspObject &object, const Eigen::Isometry3d &objectPose, const ValidationOptions &o,
    const GravityDirection &direction, const std::function<bool(int)> &tick, bool &cancelled)
{
    const model::KinematicModel &m = *hand.model;
    SimulationOptions so;
    so.step = o.step;
    so.padStiffness = o.padStiffness;
    so.torsionalFriction = o.torsion;
    GraspSimulation sim(hand, handBase, q, object, objectPose, so);
    sim.setGravity(Eigen::Vector3d::Zero());
    model::KinematicState state(m);
    state.base = handBase;
    model::forwardKinematics(m, state, q);
    const FingerTorques torques = fingerTorques(hand, handBase, state, contacts, forces, o);
    sim.holdPosition(q);
    // The fingers press along the contacts' normals; friction carries the weight. Commanding the
    // forces' tangential parts too (ramped in with gravity) made the grasp hold only as the force
    // programme's friction-saturated solution does: 153 of 170 pairs, against 155.
    auto press = [&](double squeeze) {
        for (int k = 0; k < m.nq(); ++k)
            if (torques.pushing[static_cast<std::size_t>(k)])
                sim.setTorque(k, squeeze * torques.squeezing[k]);
    };

    ValidationRun r;
    r.direction = direction.name;
    r.gravity = direction.gravity;
    const std::vector<int> body = bodyLinks(m);
    const double total = runDuration(o, direction.shake);
    const int steps = static_cast<int>(std::round(total / o.step));
    const int settleSteps = static_cast<int>(std::round(o.settle / o.step));
    const int sampleEvery = std::max(1, static_cast<int>(std::round(o.sampleInterval / o.step)));
    r.phases = validationPhases(o, direction.shake);
    ContactTracker tracker(contacts, state, torques.commanded, r);
    auto frame = [&](double t) {
        ValidationFrame f;
        f.time = t;
        f.q = sim.configuration();
        f.object = sim.objectPose();
        r.frames.push_back(std::move(f));
    };
    frame(0.0);

    Eigen::Isometry3d reference = objectPose;
    // The fingers squeeze an object held still (on a table, in a supervisor's hand) while settling,
    // their forces rising over the first third of it; it is let go when the lift begins.
    sim.holdObject(true);
    for (int s = 0; s < steps; ++s) {
        if (s < settleSteps)
            press(std::min(1.0, (s + 1.0) / std::max(1.0, settleSteps / 3.0)));
        else if (s == settleSteps)
            sim.holdObject(false);
        sim.setGravity(apparentGravity(o, direction, s * o.step));
        sim.step();
        ++r.steps;
        const double t = std::round(sim.time() * 1e6) / 1e6;
        const std::vector<double> normal = contactForces(body, sim.contacts(), contacts);
        if (s + 1 == settleSteps) {
            reference = sim.objectPose();
            const Eigen::VectorXd settled = sim.configuration();
            r.squeezed = settled;
            for (int k = 0; k < m.nq(); ++k)
                if (torques.pushing[static_cast<std::size_t>(k)])
                    sim.setTorqueSpring(k, torques.stiffness[k], settled[k]);
            tracker.settled(reference, tracker.linkPoints(m, state, settled));
        }
        if (s + 1 < settleSteps)
            continue;
        // Every step counts for the verdict; a sample is kept every sampleInterval.
        const Eigen::Isometry3d now = sim.objectPose();
        model::DriftSample d;
        d.time = t;
        d.translation = (now.translation() - reference.translation()).norm();
        d.rotation = Eigen::AngleAxisd(reference.linear().transpose() * now.linear()).angle();
        judge(r, d, o);
        tracker.count(normal, t, s + 1 == settleSteps, r);
        if ((s + 1 - settleSteps) % sampleEvery == 0 || s + 1 == steps) {
            r.drift.push_back(d);
            frame(t);
            tracker.sample(normal, t, now, tracker.linkPoints(m, state, r.frames.back().q), r);
        }
        if (d.translation > 5.0 * o.translationTolerance || (o.stopAtFailure && !r.reason.empty()))
            break; // dropped, or the verdict is all that is wanted
        if (tick && s % 100 == 0 && !tick(100)) {
            cancelled = true;
            r.reason = "cancelled";
            break;
        }
    }
    tracker.finish(r);
    if (r.reason.empty() && !cancelled)
        judgeWedged(r, hand, object, o, direction);
    r.simulatedSeconds = sim.time();
    r.passed = r.reason.empty();
    return r;
}

/// "with gravity along +x: " before a direction's reason (nothing for the paper's single lift).
std::string directionReason(const ValidationRun &run, const ValidationOptions &o)
{
    return o.directions == GravityDirections::Down ? run.reason
                                                   : "with gravity along " + run.direction + ": " + run.reason;
}

} // namespace

ValidationResult validateGrasp(const model::Hand &hand, const Eigen::Isometry3d &handBase, const Eigen::VectorXd &q,
    const std::vector<FoundContact> &contacts, const std::vector<Eigen::Vector3d> &forces,
    const model::GraspObject &object, const Eigen::Isometry3d &objectPose, const ValidationOptions &o,
    const std::function<bool(double)> &progress)
{
    const std::vector<GravityDirection> directions = gravityDirections(o, objectPose);
    const int n = static_cast<int>(directions.size());
    std::vector<std::optional<ValidationRun>> runs(directions.size());
    // Progress counts the steps of every direction together; the callback is called under a lock,
    // from whichever worker reached the next hundred steps.
    const double totalSteps = std::max(1.0, std::round(validationDuration(o) / o.step));
    std::mutex progressMutex;
    int stepsDone = 0;
    std::atomic<bool> cancelled{ false };
    auto tick = [&](int steps) {
        if (cancelled)
            return false;
        if (!progress)
            return true;
        std::lock_guard lock(progressMutex);
        stepsDone += steps;
        if (!progress(std::min(1.0, stepsDone / totalSteps)))
            cancelled = true;
        return !cancelled;
    };
    auto run = [&](int i) {
        bool stopped = false;
        runs[static_cast<std::size_t>(i)] = runDirection(hand, handBase, q, contacts, forces, object, objectPose, o,
            directions[static_cast<std::size_t>(i)], tick, stopped);
        if (stopped)
            cancelled = true;
    };
    if (o.stopAtFailure || o.jobs <= 1 || n == 1) {
        // One after another; with stopAtFailure the first direction that fails ends it.
        for (int i = 0; i < n && !cancelled; ++i) {
            run(i);
            if (o.stopAtFailure && !runs[static_cast<std::size_t>(i)]->passed)
                break;
        }
    } else {
        std::atomic<int> next{ 0 };
        auto work = [&] {
            for (int i = next++; i < n && !cancelled; i = next++)
                run(i);
        };
        std::vector<std::thread> pool;
        for (int j = 1; j < std::min(o.jobs, n); ++j)
            pool.emplace_back(work);
        work();
        for (std::thread &t : pool)
            t.join();
    }

    ValidationResult r;
    for (std::optional<ValidationRun> &d : runs)
        if (d)
            r.directions.push_back(std::move(*d));
    if (r.directions.empty()) {
        r.cancelled = true;
        r.reason = "cancelled";
        return r;
    }
    r.shown = 0;
    for (std::size_t i = 0; i < r.directions.size(); ++i)
        if (!r.directions[i].passed) {
            r.shown = static_cast<int>(i);
            break;
        }
    static_cast<ValidationRun &>(r) = r.directions[static_cast<std::size_t>(r.shown)];
    r.cancelled = cancelled;
    r.passed = !r.cancelled && static_cast<int>(r.directions.size()) == n;
    r.simulatedSeconds = 0.0;
    r.steps = 0;
    for (const ValidationRun &d : r.directions) {
        r.passed = r.passed && d.passed;
        r.maxTranslation = std::max(r.maxTranslation, d.maxTranslation);
        r.maxRotation = std::max(r.maxRotation, d.maxRotation);
        r.simulatedSeconds += d.simulatedSeconds;
        r.steps += d.steps;
    }
    if (r.cancelled)
        r.reason = "cancelled";
    else if (!r.directions[static_cast<std::size_t>(r.shown)].passed)
        r.reason = directionReason(r.directions[static_cast<std::size_t>(r.shown)], o);
    return r;
}

model::ValidationRecord validationRecord(const ValidationResult &r, const ValidationOptions &o)
{
    model::ValidationRecord v;
    if (o.directions == GravityDirections::Six) {
        v.gravity = "six-directions";
        for (const ValidationRun &d : r.directions)
            v.directions.push_back({ d.direction, d.passed, d.maxTranslation, d.maxRotation, d.reason });
    }
    v.passed = r.passed;
    v.reason = r.reason;
    v.translationTolerance = o.translationTolerance;
    v.rotationTolerance = o.rotationTolerance;
    v.shakeAcceleration = o.shakeAcceleration;
    v.duration = r.simulatedSeconds;
    v.maxTranslation = r.maxTranslation;
    v.maxRotation = r.maxRotation;
    v.drift = r.drift;
    return v;
}

} // namespace gw::sim
