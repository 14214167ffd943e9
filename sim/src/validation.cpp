#include "sim/validation.h"

#include "sim/grasp_simulation.h"

#include "model/hand.h"
#include "model/jacobian.h"
#include "model/kinematics.h"

#include <Eigen/SVD>

#include <cmath>
#include <cstdio>
#include <numbers>

namespace gw::sim {

double validationDuration(const ValidationOptions &o)
{
    return o.settle + o.lift + o.hold + 3.0 * o.shakeDuration;
}

namespace {

/// The gravity the object feels at time t: none while settling, ramping in during the lift, then
/// g minus the shake's acceleration along x, y and z in turn.
Eigen::Vector3d apparentGravity(const ValidationOptions &o, double t)
{
    if (t < o.settle)
        return Eigen::Vector3d::Zero();
    if (t < o.settle + o.lift)
        return o.gravity * ((t - o.settle) / o.lift);
    const double shaking = t - (o.settle + o.lift + o.hold);
    if (shaking < 0.0 || o.shakeDuration <= 0.0)
        return o.gravity;
    const int axis = std::min(2, static_cast<int>(shaking / o.shakeDuration));
    const double tau = shaking - axis * o.shakeDuration;
    Eigen::Vector3d a = Eigen::Vector3d::Zero();
    a[axis] = o.shakeAcceleration * std::sin(2.0 * std::numbers::pi * o.shakeFrequency * tau);
    return o.gravity - a;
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

} // namespace

ValidationResult validateGrasp(const model::Hand &hand, const Eigen::Isometry3d &handBase, const Eigen::VectorXd &q,
                               const std::vector<FoundContact> &contacts, const std::vector<double> &forces,
                               const model::GraspObject &object, const Eigen::Isometry3d &objectPose,
                               const ValidationOptions &o, const std::function<bool(double)> &progress)
{
    const model::KinematicModel &m = *hand.model;
    SimulationOptions so;
    so.step = o.step;
    GraspSimulation sim(hand, handBase, q, object, objectPose, so);
    sim.setGravity(Eigen::Vector3d::Zero());

    // Each contact's finger closes `squeeze` further, pressing with at most its force.
    model::KinematicState state(m);
    state.base = handBase;
    model::forwardKinematics(m, state, q);
    Eigen::VectorXd target = q;
    Eigen::VectorXd limit = Eigen::VectorXd::Constant(m.nq(), so.defaultTorque);
    for (std::size_t i = 0; i < contacts.size(); ++i) {
        const FoundContact &c = contacts[i];
        if (c.finger < 0)
            continue; // the palm holds still
        const Eigen::Vector3d inLink = model::linkWorldPose(state, c.link).inverse() * c.point;
        Eigen::MatrixXd j = handBase.linear() * model::linkJacobian(m, state, c.link, inLink).topRows<3>();
        const Eigen::RowVectorXd along = c.normal.transpose() * j; // d(penetration)/dq
        const double strongest = along.cwiseAbs().maxCoeff();
        if (!(strongest > 1e-9))
            continue;
        for (int k = 0; k < m.nq(); ++k)
            if (std::abs(along[k]) < 0.2 * strongest)
                j.col(k).setZero();
        const Eigen::VectorXd dq = j.completeOrthogonalDecomposition().solve(Eigen::Vector3d(c.normal * o.squeeze));
        const double force = i < forces.size() ? forces[i] : 2.0;
        for (int k = 0; k < m.nq(); ++k) {
            if (j.col(k).isZero())
                continue;
            target[k] += dq[k];
            limit[k] = std::abs(along[k]) * force;
        }
    }
    sim.holdPosition(target, limit);

    ValidationResult r;
    const double total = validationDuration(o);
    const int steps = static_cast<int>(std::round(total / o.step));
    const int settleSteps = static_cast<int>(std::round(o.settle / o.step));
    const int sampleEvery = std::max(1, static_cast<int>(std::round(o.sampleInterval / o.step)));
    Eigen::Isometry3d reference = objectPose;
    for (int s = 0; s < steps; ++s) {
        sim.setGravity(apparentGravity(o, s * o.step));
        sim.step();
        ++r.steps;
        if (s + 1 == settleSteps)
            reference = sim.objectPose();
        if (s + 1 >= settleSteps) {
            // Every step counts for the verdict; a sample is kept every sampleInterval.
            const Eigen::Isometry3d now = sim.objectPose();
            model::DriftSample d;
            d.time = std::round(sim.time() * 1e6) / 1e6;
            d.translation = (now.translation() - reference.translation()).norm();
            d.rotation = Eigen::AngleAxisd(reference.linear().transpose() * now.linear()).angle();
            r.maxTranslation = std::max(r.maxTranslation, d.translation);
            r.maxRotation = std::max(r.maxRotation, d.rotation);
            if ((s + 1 - settleSteps) % sampleEvery == 0 || s + 1 == steps)
                r.drift.push_back(d);
            if (r.reason.empty() && d.translation > o.translationTolerance)
                r.reason = "the object moved " + millimetres(d.translation) + " in the hand at "
                    + seconds(d.time) + " (tolerance " + millimetres(o.translationTolerance) + ")";
            else if (r.reason.empty() && d.rotation > o.rotationTolerance)
                r.reason = "the object turned " + degrees(d.rotation) + " in the hand at "
                    + seconds(d.time) + " (tolerance " + degrees(o.rotationTolerance) + ")";
            if (d.translation > 5.0 * o.translationTolerance)
                break; // dropped: nothing more to learn
        }
        if (progress && s % 100 == 0 && !progress(double(s) / steps)) {
            r.cancelled = true;
            r.reason = "cancelled";
            break;
        }
    }
    r.simulatedSeconds = sim.time();
    r.passed = r.reason.empty();
    return r;
}

model::ValidationRecord validationRecord(const ValidationResult &r, const ValidationOptions &o)
{
    model::ValidationRecord v;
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
