#pragma once
// The Bullet world behind a GraspSimulation (grasp_simulation.cpp builds and steps it;
// touch_sensors.cpp reads its contacts as the fingers' sensors would).

#include "sim/physics/grasp_simulation.h"

#include "physics/bullet_convert.h"
#include "physics/collision_shapes.h"
#include "physics/distance.h"
#include "physics/link_inertia.h"

#include "model/bodies/hand.h"
#include "model/bodies/object.h"
#include "model/kinematics/kinematics.h"
#include "model/kinematics/pose.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyGearConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>

#include <cmath>
#include <stdexcept>

namespace gw::sim {

struct GraspSimulation::Private {
    SimulationOptions options;
    const model::Hand *hand = nullptr;
    const model::GraspObject *object = nullptr;

    btDefaultCollisionConfiguration configuration;
    btCollisionDispatcher dispatcher{ &configuration };
    btDbvtBroadphase broadphase;
    btMultiBodyConstraintSolver solver;
    btMultiBodyDynamicsWorld world{ &dispatcher, &broadphase, &solver, &configuration };

    std::unique_ptr<btMultiBody> body;
    std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
    std::vector<ShapeSet> shapes;
    std::vector<std::unique_ptr<btCompoundShape>> comShapes;
    std::vector<std::unique_ptr<btMultiBodyConstraint>> constraints;

    int palm = -1;
    Eigen::Isometry3d handBase = Eigen::Isometry3d::Identity();
    Eigen::VectorXd q0;
    std::vector<int> linkOfJoint;                ///< model joint -> multibody link, -1 when not simulated
    std::vector<int> modelLinkOf;                ///< multibody link (+1, base at 0) -> model link
    std::vector<InertialFrame> inertials;        ///< per model link
    std::vector<btMultiBodyJointMotor *> motors; ///< per model joint, nullptr when it has none
    std::vector<double> targets;                 ///< per coordinate
    std::vector<double> limits;                  ///< per coordinate, N m or N
    std::vector<bool> torqueMode;
    std::vector<double> torques;
    std::vector<std::pair<double, double>> springs; ///< per coordinate under torque control: stiffness, anchor

    ShapeSet objectShape;
    Eigen::Isometry3d objectCom = Eigen::Isometry3d::Identity(); ///< centre-of-mass frame in the object frame
    std::unique_ptr<btDefaultMotionState> objectMotion;
    std::unique_ptr<btRigidBody> objectBody;

    struct StaticBody {
        ShapeSet shapes;
        std::unique_ptr<btCollisionObject> object;
    };
    std::vector<StaticBody> statics;
    std::vector<TouchSensor> sensors;
    std::vector<std::vector<std::unique_ptr<btConvexShape>>> sensorShapes;
    long steps = 0; ///< taken so far: the time is steps times the step, without a running sum's drift

    ~Private()
    {
        for (auto &c : constraints)
            world.removeMultiBodyConstraint(c.get());
        if (body)
            world.removeMultiBody(body.get());
        for (auto &c : colliders)
            world.removeCollisionObject(c.get());
        if (objectBody)
            world.removeRigidBody(objectBody.get());
        for (StaticBody &s : statics)
            world.removeCollisionObject(s.object.get());
    }

    void buildHand(const Eigen::VectorXd &q);
    void buildObject(const Eigen::Isometry3d &pose);
    void applyControls();
    btCompoundShape *comShape(const model::Link &link, const Eigen::Isometry3d &com)
    {
        ShapeSet set = makeLinkShape(link);
        if (!set.compound)
            return nullptr;
        auto outer = std::make_unique<btCompoundShape>();
        outer->addChildShape(toBullet(com.inverse()), set.compound);
        shapes.push_back(std::move(set));
        comShapes.push_back(std::move(outer));
        return comShapes.back().get();
    }
};

} // namespace gw::sim
