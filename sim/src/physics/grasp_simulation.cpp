#include "sim/physics/grasp_simulation.h"

#include "physics/grasp_simulation_private.h"

#include <cmath>
#include <stdexcept>

namespace gw::sim {

namespace {

btQuaternion quaternion(const Eigen::Matrix3d &r)
{
    btQuaternion q;
    toBullet(r).getRotation(q);
    return q;
}

} // namespace

void GraspSimulation::Private::buildHand(const Eigen::VectorXd &q)
{
    const model::KinematicModel &m = *hand->model;
    palm = hand->palmLink >= 0 ? hand->palmLink : m.rootLink();
    for (const model::Link &l : m.links()) {
        const model::Inertial in = plausibleInertial(l);
        inertials.push_back(principal(in.mass, in.origin, in.inertia));
    }

    // The simulated subtree: every joint below the palm, parents first.
    std::vector<bool> inTree(m.links().size(), false);
    inTree[palm] = true;
    std::vector<int> joints;
    for (int j : m.jointOrder()) {
        const model::Joint &joint = m.joints()[j];
        if (!inTree[joint.parentLink])
            continue;
        if (joint.type == model::JointType::Floating || joint.type == model::JointType::Planar)
            throw std::invalid_argument("grasp simulation: joint '" + joint.name + "' of hand '" + hand->name + "' is "
                + std::string(model::jointTypeName(joint.type))
                + "; only revolute, continuous, prismatic and fixed joints can be simulated");
        inTree[joint.childLink] = true;
        joints.push_back(j);
    }
    linkOfJoint.assign(m.joints().size(), -1);
    std::vector<int> mbLinkOfModelLink(m.links().size(), -1);
    modelLinkOf.assign(joints.size() + 1, palm);

    model::KinematicState state(m);
    state.base = handBase;
    model::forwardKinematics(m, state, q);
    const InertialFrame &palmInertial = inertials[palm];
    body = std::make_unique<btMultiBody>(
        static_cast<int>(joints.size()), palmInertial.mass, toBullet(palmInertial.inertia), true, false);
    body->setBaseWorldTransform(toBullet(model::linkWorldPose(state, palm) * palmInertial.frame));
    for (std::size_t i = 0; i < joints.size(); ++i) {
        const model::Joint &joint = m.joints()[joints[i]];
        const int link = static_cast<int>(i);
        linkOfJoint[joints[i]] = link;
        mbLinkOfModelLink[joint.childLink] = link;
        modelLinkOf[i + 1] = joint.childLink;
        const int parent = mbLinkOfModelLink[joint.parentLink]; // -1: the palm, the base
        const InertialFrame &pi = inertials[joint.parentLink];
        const InertialFrame &ci = inertials[joint.childLink];
        const Eigen::Isometry3d inA = pi.frame.inverse() * joint.origin; // joint frame in the parent's COM frame
        const Eigen::Isometry3d inB = ci.frame.inverse();                // child link frame in its COM frame
        const btQuaternion rot = quaternion(inB.linear() * inA.linear().transpose());
        const btVector3 toPivot = toBullet(Eigen::Vector3d(inA.translation()));
        const btVector3 toCom = toBullet(Eigen::Vector3d(-inB.translation()));
        const btVector3 axis = toBullet(Eigen::Vector3d(inB.linear() * joint.axis));
        switch (joint.type) {
        case model::JointType::Revolute:
        case model::JointType::Continuous:
            body->setupRevolute(link, ci.mass, toBullet(ci.inertia), parent, rot, axis, toPivot, toCom, true);
            break;
        case model::JointType::Prismatic:
            body->setupPrismatic(link, ci.mass, toBullet(ci.inertia), parent, rot, axis, toPivot, toCom, true);
            break;
        default:
            body->setupFixed(link, ci.mass, toBullet(ci.inertia), parent, rot, toPivot, toCom, true);
            break;
        }
    }
    body->setHasSelfCollision(false);
    body->setCanSleep(false);
    body->setLinearDamping(0.0);
    body->setAngularDamping(0.0);
    body->finalizeMultiDof();
    world.addMultiBody(body.get());

    for (int i = -1; i < static_cast<int>(joints.size()); ++i) {
        const int ml = modelLinkOf[i + 1];
        btCompoundShape *shape = comShape(m.links()[ml], inertials[ml].frame);
        if (!shape)
            continue;
        auto col = std::make_unique<btMultiBodyLinkCollider>(body.get(), i);
        col->setCollisionShape(shape);
        col->setFriction(options.handFriction);
        // Bullet's pair takes s_a f_b + s_b f_a: the object's spinning friction alone gives the
        // contacts their torsion (a hand's 1.0 here gave every contact a 0.5 m lever of torsion).
        col->setSpinningFriction(0.0);
        if (options.padStiffness > 0.0)
            col->setContactStiffnessAndDamping(options.padStiffness, 2.0 * std::sqrt(options.padStiffness * 0.05));
        const bool base = i < 0;
        world.addCollisionObject(col.get(),
            base ? int(btBroadphaseProxy::StaticFilter) : int(btBroadphaseProxy::DefaultFilter),
            base ? int(btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter)
                 : int(btBroadphaseProxy::AllFilter));
        if (base)
            body->setBaseCollider(col.get());
        else
            body->getLink(i).m_collider = col.get();
        colliders.push_back(std::move(col));
    }

    motors.assign(m.joints().size(), nullptr);
    targets.assign(m.nq(), 0.0);
    limits.assign(m.nq(), options.defaultTorque);
    torqueMode.assign(m.nq(), false);
    torques.assign(m.nq(), 0.0);
    springs.assign(m.nq(), { 0.0, 0.0 });
    for (int j : joints) {
        const model::Joint &joint = m.joints()[j];
        if (joint.type == model::JointType::Fixed)
            continue;
        const int link = linkOfJoint[j];
        body->setJointPos(link, state.jointValues[j]);
        if (joint.mimic && linkOfJoint[joint.mimic->joint] >= 0) {
            // A coupled joint (a linkage, a tendon, the Panda's second jaw): a gear constraint
            // q = multiplier * q_leader + offset, whose force acts on both joints, so that the
            // coupling passes a finger's torque on and does not push on its own.
            auto gear = std::make_unique<btMultiBodyGearConstraint>(body.get(), link, body.get(),
                linkOfJoint[joint.mimic->joint], btVector3(0, 0, 0), btVector3(0, 0, 0), btMatrix3x3::getIdentity(),
                btMatrix3x3::getIdentity());
            gear->setGearRatio(-joint.mimic->multiplier);
            gear->setRelativePositionTarget(joint.mimic->offset);
            gear->setErp(0.2);
            gear->setMaxAppliedImpulse(10.0 * options.defaultTorque * options.step);
            world.addMultiBodyConstraint(gear.get());
            constraints.push_back(std::move(gear));
            continue;
        }
        auto motor
            = std::make_unique<btMultiBodyJointMotor>(body.get(), link, 0, 0.0, options.defaultTorque * options.step);
        motors[j] = motor.get();
        world.addMultiBodyConstraint(motor.get());
        constraints.push_back(std::move(motor));
        if (joint.hasLimits && !joint.mimic) {
            auto limit = std::make_unique<btMultiBodyJointLimitConstraint>(body.get(), link, joint.lower, joint.upper);
            world.addMultiBodyConstraint(limit.get());
            constraints.push_back(std::move(limit));
        }
    }
    for (int c = 0; c < m.nq(); ++c)
        targets[c] = q[c];
    btAlignedObjectArray<btQuaternion> scratchQ;
    btAlignedObjectArray<btVector3> scratchV;
    body->forwardKinematics(scratchQ, scratchV);
    body->updateCollisionObjectWorldTransforms(scratchQ, scratchV);
}

void GraspSimulation::Private::buildObject(const Eigen::Isometry3d &pose)
{
    const model::MassProperties &mp = object->mass;
    // The inertia from the file unless it is implausible (more than the whole mass at the bounds'
    // corners, as some scanned models write "1 1 1"): then the shape's, at the object's mass.
    Eigen::Matrix3d inertia = mp.inertia;
    const double diagonal = object->measures.bounds.isEmpty() ? 0.0 : object->measures.bounds.diagonal().squaredNorm();
    if (!(inertia.trace() > 0.0) || inertia.trace() > 2.0 * mp.mass * diagonal) {
        const double volume = std::max(object->measures.volume, 1e-12);
        inertia = object->measures.unitInertia * (mp.mass / volume);
    }
    const InertialFrame com = principal(mp.mass, Eigen::Isometry3d(Eigen::Translation3d(mp.centerOfMass)), inertia);
    objectCom = com.frame;
    objectShape = makeModelShape(*object->model, objectCom); // in the centre-of-mass frame
    if (!objectShape.compound)
        throw std::invalid_argument("grasp simulation: object '" + object->name + "' has no collision geometry");
    objectMotion = std::make_unique<btDefaultMotionState>(toBullet(pose * objectCom));
    btRigidBody::btRigidBodyConstructionInfo info(
        com.mass, objectMotion.get(), objectShape.compound, toBullet(com.inertia));
    info.m_friction = object->surface.friction;
    info.m_rollingFriction = 0.0;
    info.m_spinningFriction = options.handFriction > 0.0 ? options.torsionalFriction / options.handFriction : 0.0;
    objectBody = std::make_unique<btRigidBody>(info);
    objectBody->setActivationState(DISABLE_DEACTIVATION);
    if (object->surface.soft && object->surface.stiffness > 0.0)
        objectBody->setContactStiffnessAndDamping(
            object->surface.stiffness, 2.0 * std::sqrt(object->surface.stiffness * com.mass));
    world.addRigidBody(objectBody.get());
}

void GraspSimulation::Private::applyControls()
{
    const model::KinematicModel &m = *hand->model;
    for (std::size_t j = 0; j < motors.size(); ++j) {
        btMultiBodyJointMotor *motor = motors[j];
        if (!motor)
            continue;
        const model::Joint &joint = m.joints()[j];
        const int link = linkOfJoint[j];
        if (joint.mimic) { // follows its leader where the leader is now
            const model::Joint &leader = m.joints()[joint.mimic->joint];
            const double lead = linkOfJoint[joint.mimic->joint] >= 0
                ? body->getJointPos(linkOfJoint[joint.mimic->joint])
                : targets[leader.qIndex];
            motor->setPositionTarget(joint.mimic->multiplier * lead + joint.mimic->offset, 0.5);
            motor->setVelocityTarget(0.0, 1.0);
            motor->setMaxAppliedImpulse(10.0 * options.defaultTorque * options.step);
            continue;
        }
        const int c = joint.qIndex;
        if (torqueMode[c]) {
            // The commanded torque is applied as it is. The spring toward its anchor and the
            // viscous damping (a drive's back EMF: a finger that loses its contact does not strike
            // the object again at full speed) go through the motor, which the solver resolves
            // against the chain's true inertia: its impulse is capped at what the spring and the
            // damper would give this step and never overshoots. Added as explicit torques they
            // diverged on light links (a 5 g phalanx with its mass on the joint axis rang at
            // half the step rate: the Allegro's fingers bounced off the object while squeezing).
            const auto [stiffness, anchor] = springs[c];
            const double pos = body->getJointPos(link), vel = body->getJointVel(link);
            motor->setPositionTarget(anchor, stiffness > 0.0 ? 1.0 : 0.0);
            motor->setVelocityTarget(0.0, 1.0);
            motor->setMaxAppliedImpulse(
                (0.005 + stiffness * std::abs(anchor - pos) + options.torqueDamping * std::abs(vel)) * options.step);
            body->addJointTorque(link, torques[c]);
        } else {
            motor->setPositionTarget(targets[c], options.positionGain);
            motor->setVelocityTarget(0.0, 1.0);
            motor->setMaxAppliedImpulse(limits[c] * options.step);
        }
    }
    // The arm holds the hand up: its links weigh nothing here.
    const btVector3 g = world.getGravity();
    for (int i = 0; i < body->getNumLinks(); ++i)
        body->addLinkForce(i, -g * body->getLinkMass(i));
}

GraspSimulation::GraspSimulation(const model::Hand &hand, const Eigen::Isometry3d &handBase, const Eigen::VectorXd &q,
    const model::GraspObject &object, const Eigen::Isometry3d &objectPose, const SimulationOptions &options)
    : d(std::make_unique<Private>())
{
    if (!model::isFinite(handBase) || !model::isFinite(objectPose))
        throw std::invalid_argument("grasp simulation: the pose of the hand or the object is not finite");
    if (q.size() != hand.model->nq() || !q.allFinite())
        throw std::invalid_argument("grasp simulation: expected " + std::to_string(hand.model->nq())
            + " finite joint values, got " + std::to_string(q.size()));
    if (!(options.step > 0.0))
        throw std::invalid_argument("grasp simulation: the time step must be positive");
    if (!(options.contactErp > 0.0 && options.contactErp <= 1.0))
        throw std::invalid_argument("grasp simulation: the contacts' error reduction must lie in (0, 1]");
    d->options = options;
    d->hand = &hand;
    d->object = &object;
    d->handBase = handBase;
    d->q0 = q;
    d->world.setGravity(btVector3(0, 0, -9.81));
    d->world.getSolverInfo().m_numIterations = 30;
    d->world.getSolverInfo().m_erp2 = options.contactErp; // contacts; joint limits keep m_erp
    d->buildHand(q);
    d->buildObject(objectPose);
}

GraspSimulation::~GraspSimulation() = default;

void GraspSimulation::addStaticBody(const model::KinematicModel &model, const Eigen::Isometry3d &pose)
{
    Private::StaticBody s;
    s.shapes = makeLinkShape(model.links().at(static_cast<std::size_t>(model.rootLink())));
    if (!s.shapes.compound)
        throw std::invalid_argument("grasp simulation: '" + model.name + "' has no collision geometry");
    s.object = std::make_unique<btCollisionObject>();
    s.object->setCollisionShape(s.shapes.compound);
    s.object->setWorldTransform(toBullet(pose));
    s.object->setFriction(1.0); // the pair's coefficient is the object's, as against the hand
    d->world.addCollisionObject(s.object.get(), btBroadphaseProxy::StaticFilter,
        btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter);
    d->statics.push_back(std::move(s));
}

void GraspSimulation::setGravity(const Eigen::Vector3d &gravity)
{
    d->world.setGravity(toBullet(gravity));
}

Eigen::Vector3d GraspSimulation::gravity() const
{
    return fromBullet(d->world.getGravity());
}

void GraspSimulation::holdPosition(const Eigen::VectorXd &target, const Eigen::VectorXd &maxTorque)
{
    if (target.size() != static_cast<Eigen::Index>(d->targets.size()) || !target.allFinite())
        throw std::invalid_argument(
            "grasp simulation: expected " + std::to_string(d->targets.size()) + " finite joint targets");
    for (std::size_t c = 0; c < d->targets.size(); ++c) {
        d->targets[c] = target[static_cast<Eigen::Index>(c)];
        if (maxTorque.size() == target.size())
            d->limits[c] = maxTorque[static_cast<Eigen::Index>(c)];
    }
}

void GraspSimulation::setTorque(int coordinate, double torque)
{
    d->torqueMode.at(static_cast<std::size_t>(coordinate)) = true;
    d->torques.at(static_cast<std::size_t>(coordinate)) = torque;
}

void GraspSimulation::setTorqueSpring(int coordinate, double stiffness, double anchor)
{
    d->springs.at(static_cast<std::size_t>(coordinate)) = { stiffness, anchor };
}

void GraspSimulation::holdObject(bool held)
{
    const btScalar f = held ? 0.0 : 1.0;
    d->objectBody->setLinearFactor(btVector3(f, f, f));
    d->objectBody->setAngularFactor(btVector3(f, f, f));
    if (held)
        setObjectVelocity(Eigen::Vector3d::Zero());
}

void GraspSimulation::setObjectVelocity(const Eigen::Vector3d &linear, const Eigen::Vector3d &angular)
{
    d->objectBody->setLinearVelocity(toBullet(linear));
    d->objectBody->setAngularVelocity(toBullet(angular));
}

void GraspSimulation::step(int steps)
{
    for (int i = 0; i < steps; ++i) {
        d->applyControls();
        d->world.stepSimulation(d->options.step, 0, d->options.step);
        ++d->steps;
    }
}

double GraspSimulation::time() const
{
    return static_cast<double>(d->steps) * d->options.step;
}

double GraspSimulation::timeStep() const
{
    return d->options.step;
}

Eigen::VectorXd GraspSimulation::configuration() const
{
    Eigen::VectorXd q = d->q0;
    const model::KinematicModel &m = *d->hand->model;
    for (std::size_t j = 0; j < m.joints().size(); ++j)
        if (m.joints()[j].qIndex >= 0 && d->linkOfJoint[j] >= 0)
            q[m.joints()[j].qIndex] = d->body->getJointPos(d->linkOfJoint[j]);
    return q;
}

Eigen::Isometry3d GraspSimulation::objectPose() const
{
    return fromBullet(d->objectBody->getWorldTransform()) * d->objectCom.inverse();
}

Eigen::Vector3d GraspSimulation::objectVelocity() const
{
    return fromBullet(d->objectBody->getLinearVelocity());
}

std::vector<SimulationContact> GraspSimulation::contacts() const
{
    std::vector<SimulationContact> out;
    for (int i = 0; i < d->dispatcher.getNumManifolds(); ++i) {
        const btPersistentManifold *pm = d->dispatcher.getManifoldByIndexInternal(i);
        const bool objectIsB = pm->getBody1() == d->objectBody.get();
        if (!objectIsB && pm->getBody0() != d->objectBody.get())
            continue;
        const auto *link = btMultiBodyLinkCollider::upcast(objectIsB ? pm->getBody0() : pm->getBody1());
        if (!link || link->m_multiBody != d->body.get())
            continue;
        for (int p = 0; p < pm->getNumContacts(); ++p) {
            const btManifoldPoint &pt = pm->getContactPoint(p);
            if (pt.getDistance() > 1e-4)
                continue;
            SimulationContact c;
            c.link = d->modelLinkOf[static_cast<std::size_t>(link->m_link + 1)];
            c.point = fromBullet(objectIsB ? pt.getPositionWorldOnB() : pt.getPositionWorldOnA());
            c.normal = fromBullet(objectIsB ? -pt.m_normalWorldOnB : pt.m_normalWorldOnB);
            c.normalForce = pt.getAppliedImpulse() / d->options.step;
            out.push_back(c);
        }
    }
    return out;
}

} // namespace gw::sim
