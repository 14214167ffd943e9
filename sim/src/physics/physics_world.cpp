#include "sim/physics/physics_world.h"

#include "physics/bullet_convert.h"
#include "physics/collision_shapes.h"

#include "model/kinematics/kinematic_model.h"
#include "model/kinematics/pose.h"

#include <btBulletDynamicsCommon.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace gw::sim {

struct PhysicsWorld::Private {
    btDefaultCollisionConfiguration configuration;
    btCollisionDispatcher dispatcher{ &configuration };
    btDbvtBroadphase broadphase;
    btSequentialImpulseConstraintSolver solver;
    btDiscreteDynamicsWorld world{ &dispatcher, &broadphase, &solver, &configuration };

    struct Body {
        ShapeSet shapes;
        std::unique_ptr<btDefaultMotionState> motion;
        std::unique_ptr<btRigidBody> rigid;
    };
    std::vector<Body> bodies;

    const btRigidBody &rigid(int id) const
    {
        if (id < 0 || id >= static_cast<int>(bodies.size()))
            throw std::invalid_argument("PhysicsWorld: no body with id " + std::to_string(id));
        return *bodies[id].rigid;
    }

    int add(ShapeSet shapes, btCollisionShape *shape, const btTransform &pose, double mass, double friction)
    {
        btVector3 inertia(0, 0, 0);
        if (mass > 0)
            shape->calculateLocalInertia(mass, inertia);
        Body b;
        b.shapes = std::move(shapes);
        b.motion = std::make_unique<btDefaultMotionState>(pose);
        btRigidBody::btRigidBodyConstructionInfo info(mass, b.motion.get(), shape, inertia);
        info.m_friction = friction;
        info.m_rollingFriction = 0.001;
        info.m_spinningFriction = 0.001;
        b.rigid = std::make_unique<btRigidBody>(info);
        world.addRigidBody(b.rigid.get());
        bodies.push_back(std::move(b));
        return static_cast<int>(bodies.size()) - 1;
    }

    ~Private()
    {
        for (Body &b : bodies)
            world.removeRigidBody(b.rigid.get());
    }
};

PhysicsWorld::PhysicsWorld(const Eigen::Vector3d &gravity)
    : d(std::make_unique<Private>())
{
    d->world.setGravity(btVector3(gravity.x(), gravity.y(), gravity.z()));
}

PhysicsWorld::~PhysicsWorld() = default;

int PhysicsWorld::addGroundPlane(const Eigen::Vector3d &normal, double offset)
{
    ShapeSet set;
    auto plane = std::make_unique<btStaticPlaneShape>(btVector3(normal.x(), normal.y(), normal.z()), offset);
    btCollisionShape *shape = plane.get();
    set.shapes.push_back(std::move(plane));
    btTransform identity;
    identity.setIdentity();
    return d->add(std::move(set), shape, identity, 0.0, 0.8);
}

int PhysicsWorld::addBody(
    const model::KinematicModel &model, const Eigen::Isometry3d &pose, double mass, double friction)
{
    if (!model::isFinite(pose))
        throw std::invalid_argument("PhysicsWorld: the pose of '" + model.name + "' is not finite");
    const model::Link &root = model.links().at(static_cast<std::size_t>(model.rootLink()));
    ShapeSet shapes = makeLinkShape(root);
    if (!shapes.compound)
        throw std::invalid_argument(
            "PhysicsWorld: link '" + root.name + "' of '" + model.name + "' has no collision geometry");
    const double m = mass > 0 ? mass : root.inertial.mass;
    btCollisionShape *shape = shapes.compound;
    return d->add(std::move(shapes), shape, toBullet(pose), m, friction);
}

void PhysicsWorld::simulate(double seconds, double step)
{
    if (!(step > 0.0) || !(seconds >= 0.0))
        throw std::invalid_argument("PhysicsWorld::simulate: seconds and step must be positive");
    const int steps = static_cast<int>(std::round(seconds / step));
    for (int i = 0; i < steps; ++i)
        d->world.stepSimulation(step, 0, step);
}

Eigen::Isometry3d PhysicsWorld::pose(int id) const
{
    btTransform t;
    const btRigidBody &body = d->rigid(id);
    if (body.getMotionState())
        body.getMotionState()->getWorldTransform(t);
    else
        t = body.getWorldTransform();
    return fromBullet(t);
}

double PhysicsWorld::speed(int id) const
{
    return d->rigid(id).getLinearVelocity().length();
}

int PhysicsWorld::bodyCount() const
{
    return static_cast<int>(d->bodies.size());
}

} // namespace gw::sim
