#include "sim/physics/force_control.h"

#include "model/bodies/hand.h"
#include "model/kinematics/jacobian.h"
#include "model/kinematics/kinematics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace gw::sim {

int activeFinger(const model::Hand &hand)
{
    for (std::size_t i = 0; i < hand.fingers.size(); ++i)
        if (hand.fingers[i].thumb)
            return static_cast<int>(i);
    for (std::size_t i = 0; i < hand.fingers.size(); ++i)
        if (hand.fingers[i].name.find("thumb") != std::string::npos)
            return static_cast<int>(i);
    return static_cast<int>(hand.fingers.size()) - 1;
}

ForceControlResult holdWholeHand(const model::Hand &hand, const Eigen::Isometry3d &handBase, const Eigen::VectorXd &q,
    const model::GraspObject &object, const Eigen::Isometry3d &objectPose, int active, double force,
    const ForceControlOptions &o)
{
    if (active < 0 || active >= static_cast<int>(hand.fingers.size()))
        throw std::invalid_argument("force control: the hand has no finger " + std::to_string(active));
    if (!(force >= 0.0))
        throw std::invalid_argument("force control: the active force must be 0 N or more");
    const model::KinematicModel &m = *hand.model;
    SimulationOptions so;
    so.step = o.step;
    so.padStiffness = o.sensorStiffness; // the sensors read how far contacts sink into the pads
    GraspSimulation sim(hand, handBase, q, object, objectPose, so);
    sim.setGravity(o.gravity);
    for (const TouchSensor &s : defaultTouchSensors(hand, o.skin, o.sensorStiffness))
        sim.addTouchSensor(s);
    sim.holdPosition(q);

    // The active finger's coordinates (a mimic joint's leader's included) are torque controlled.
    std::vector<int> coords;
    for (int j : hand.fingers[active].chain) {
        const model::Joint &joint = m.joints()[j];
        const int c = joint.mimic ? m.joints()[joint.mimic->joint].qIndex : joint.qIndex;
        if (c >= 0 && std::find(coords.begin(), coords.end(), c) == coords.end())
            coords.push_back(c);
    }
    // The active finger's sensors: one per link of its chain.
    std::vector<int> mine, others;
    for (int i = 0; i < sim.touchSensorCount(); ++i) {
        const int link = sim.touchSensor(i).link;
        bool own = false;
        for (int j : hand.fingers[active].chain)
            own = own || m.joints()[j].childLink == link;
        (own ? mine : others).push_back(i);
    }
    // The finger's reading: the sum over its links, at the point and normal of the strongest.
    auto strongest = [&](int *which) {
        TouchReading best;
        double total = 0.0;
        for (int i : mine) {
            const TouchReading t = sim.readTouchSensor(i);
            total += t.force;
            if (t.penetration > best.penetration || (best.penetration == 0.0 && t.force >= best.force)) {
                best = t;
                *which = i;
            }
        }
        best.force = total;
        return best;
    };
    model::KinematicState state(m);
    state.base = handBase;
    ForceControlResult r;
    r.active = active;
    r.targetForce = force;
    double integral = 0.0, sum = 0.0, filtered = 0.0;
    // The reading is the contacts' force of one step: impulsive when a link strikes or a contact
    // point of the manifold comes and goes. The controller sees it through a 10 ms low-pass filter,
    // and its integral is bounded so that the command stays within 0 and three times the target.
    const double smoothing = o.step / (o.step + 0.01);
    int counted = 0;
    const int steps = static_cast<int>(std::round(o.duration / o.step));
    const int tip = hand.fingers[active].tipLink;
    for (int s = 0; s < steps; ++s) {
        int which = mine.empty() ? -1 : mine.back();
        const TouchReading reading = strongest(&which);
        model::forwardKinematics(m, state, sim.configuration());
        // Push where the finger is touching, along the sensed normal; before it touches, its
        // fingertip toward the object's centre.
        const bool touching = reading.penetration > 0.0;
        const int link = touching ? sim.touchSensor(which).link : tip;
        const Eigen::Isometry3d linkPose = model::linkWorldPose(state, link);
        const Eigen::Vector3d at
            = touching ? reading.point : Eigen::Vector3d(linkPose * hand.fingers[active].contactPoint);
        const Eigen::Vector3d direction
            = touching ? reading.normal : Eigen::Vector3d((sim.objectPose().translation() - at).normalized());
        const Eigen::MatrixXd j
            = handBase.linear() * model::linkJacobian(m, state, link, linkPose.inverse() * at).topRows<3>();
        filtered += smoothing * (reading.force - filtered);
        integral += (force - filtered) * o.step;
        if (o.integralGain > 0.0)
            integral = std::clamp(integral, -force / o.integralGain, 2.0 * force / o.integralGain);
        const double command = std::max(0.0, force + o.integralGain * integral);
        const Eigen::VectorXd tau = j.transpose() * (direction * command);
        for (int c : coords)
            sim.setTorque(c, tau[c]);
        sim.step();
        if (s >= 2 * steps / 3) {
            int ignored = 0;
            sum += strongest(&ignored).force;
            ++counted;
        }
    }
    int last = 0;
    r.activeReading = strongest(&last).force;
    r.meanActiveReading = counted ? sum / counted : r.activeReading;
    for (int i : others)
        r.passiveReadings.push_back(sim.readTouchSensor(i).force);
    r.drift = (sim.objectPose().translation() - objectPose.translation()).norm();
    r.finalSpeed = sim.objectVelocity().norm();
    r.contacts = sim.contacts();
    r.holds = std::abs(r.meanActiveReading - force) <= o.forceTolerance * std::max(force, 1e-9)
        && r.finalSpeed < o.restSpeed;
    return r;
}

} // namespace gw::sim
