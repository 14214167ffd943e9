#pragma once

#include <Eigen/Geometry>

#include <memory>
#include <string>
#include <vector>

namespace gw::model {
class KinematicModel;
struct GraspObject;
struct Hand;
} // namespace gw::model

namespace gw::sim {

/// A contact the physics reports between a hand link and the object, world frame: the point on the
/// object, the normal into the object and the normal force (newtons) of the last step.
struct SimulationContact {
    int link = -1; ///< the hand model's link
    Eigen::Vector3d point = Eigen::Vector3d::Zero();
    Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
    double normalForce = 0.0;
};

/// A simulated touch sensor (paper SIII.D): a union of convex shapes fixed to a link. It reads how
/// deep the shapes reach into the object (they stand a skin's thickness proud of the link, so a
/// touching link reads its skin's compression) and the normal force that the link's contacts with
/// the object carry through the shapes in the last step.
struct TouchSensor {
    struct Part {
        enum class Kind { Sphere, Box, Capsule, Hull };
        Kind kind = Kind::Sphere;
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity(); ///< in the link frame
        /// sphere: x = radius; box: half extents; capsule: x = radius, y = half length (along z);
        /// hull: x = how far it stands out of the points' convex hull
        Eigen::Vector3d size = Eigen::Vector3d::Zero();
        std::vector<Eigen::Vector3d> points; ///< hull: its points, in the part's frame
    };
    std::string name;
    int link = -1;
    std::vector<Part> parts;
    double stiffness = 1000.0; ///< N/m of the compliant pad under it (SimulationOptions::padStiffness)
};

struct TouchReading {
    double force = 0.0;                                ///< newtons, through the sensor's contacts in the last step
    double penetration = 0.0;                          ///< metres, 0 when not touching
    Eigen::Vector3d point = Eigen::Vector3d::Zero();   ///< the deepest point on the object, world
    Eigen::Vector3d normal = Eigen::Vector3d::UnitZ(); ///< into the object there
};

struct SimulationOptions {
    double step = 1e-3;          ///< seconds
    double positionGain = 0.2;   ///< fraction of a joint's position error its motor removes per step
    double defaultTorque = 2.0;  ///< N m (or N) a position-held joint may apply when not told otherwise
    double torqueDamping = 0.02; ///< N m s/rad (N s/m) of a joint under torque control
    double handFriction = 1.0;
    /// Soft fingers: the moment about its normal a hand-object contact resists per newton of
    /// normal force (metres, Bullet's spinning friction; 0: none), as the quality and force
    /// refinement assume (QualityOptions::torsion).
    double torsionalFriction = 0.0;
    /// Stiffness of the fingers' and palm's pads, N/m: 0 makes them rigid; otherwise a contact
    /// sinks force / (stiffness times its manifold points) into them.
    double padStiffness = 0.0;
    /// The fraction of a contact's overlap the solver removes per step (Bullet's erp2, which the
    /// multibody's contacts use), which it does by giving the bodies that speed apart: an overlap d
    /// leaves at contactErp * d / step. A link that cannot yield (the palm, a joint at its limit)
    /// 2 mm inside an object threw a light object out of the hand at 0.8 m/s at 0.4; at 0.05 it
    /// leaves at 0.1 m/s and the fingers' squeeze seats it. The joints' limits keep Bullet's erp.
    double contactErp = 0.05;
};

/// The hand as a Bullet Featherstone multibody (fixed at its palm, joints below the palm simulated,
/// the arm held still), the object as a rigid body (convex hull parts; mass, centre of mass and
/// inertia from the object), static environment bodies, in one double-precision Bullet world.
/// Actuated joints are position controlled by motors with a torque limit; a mimic joint's motor
/// follows its leader; joints can be switched to torque control. The hand's own weight is
/// compensated, as its arm's controller would.
class GraspSimulation {
public:
    /// Throws std::invalid_argument for a non-finite pose, a wrong-sized q or a hand with floating
    /// or planar joints below the palm.
    GraspSimulation(const model::Hand &hand, const Eigen::Isometry3d &handBase, const Eigen::VectorXd &q,
        const model::GraspObject &object, const Eigen::Isometry3d &objectPose, const SimulationOptions &options = {});
    ~GraspSimulation();
    GraspSimulation(const GraspSimulation &) = delete;
    GraspSimulation &operator=(const GraspSimulation &) = delete;

    /// A static body (the environment), from its model's root link.
    void addStaticBody(const model::KinematicModel &model, const Eigen::Isometry3d &pose);
    void setGravity(const Eigen::Vector3d &gravity);
    Eigen::Vector3d gravity() const;

    /// Position control toward `target` (the hand model's q) for every coordinate not under torque
    /// control, each limited to `maxTorque` (per coordinate; empty: the default).
    void holdPosition(const Eigen::VectorXd &target, const Eigen::VectorXd &maxTorque = {});
    /// Torque control of one coordinate from now on: its motor is released (but for a little joint
    /// friction) and `torque` is applied every step.
    void setTorque(int coordinate, double torque);
    /// A spring on a coordinate under torque control: stiffness * (anchor - q) is added to its
    /// torque (N m/rad, or N/m for a prismatic joint), the impedance a hand's controller keeps
    /// around a grasp so that a finger resists being pushed away as well as pressing.
    void setTorqueSpring(int coordinate, double stiffness, double anchor);

    /// Holds the object where it is (it takes impulses as an immovable body) or lets it go: how
    /// the fingers squeeze an object that rests on a table or in a supervisor's hand.
    void holdObject(bool held);
    /// Sets the object's velocity (world frame, m/s and rad/s), e.g. to slide it over a table.
    void setObjectVelocity(const Eigen::Vector3d &linear, const Eigen::Vector3d &angular = Eigen::Vector3d::Zero());
    /// Advances by `steps` steps.
    void step(int steps = 1);
    double time() const;
    double timeStep() const;

    Eigen::VectorXd configuration() const;
    Eigen::Isometry3d objectPose() const;
    Eigen::Vector3d objectVelocity() const;
    /// Hand-object contacts of the last step.
    std::vector<SimulationContact> contacts() const;

    int addTouchSensor(TouchSensor sensor);
    TouchReading readTouchSensor(int sensor) const;
    int touchSensorCount() const;
    const TouchSensor &touchSensor(int sensor) const;

private:
    struct Private;
    std::unique_ptr<Private> d;
};

/// Touch sensors for a hand: every link of every finger (named "finger/link", from the palm out)
/// and the palm ("palm") covered by a skin `skin` thick (the convex hull of the link's collision
/// geometry grown by `skin`).
std::vector<TouchSensor> defaultTouchSensors(const model::Hand &hand, double skin = 0.003, double stiffness = 1000.0);

} // namespace gw::sim
