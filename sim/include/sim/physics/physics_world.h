#pragma once

#include <Eigen/Geometry>

#include <memory>

namespace gw::model {
class KinematicModel;
}

namespace gw::sim {

/// A Bullet rigid-body world in double precision: objects that fall, collide and rest under gravity
/// on static environment bodies. Units: metres, kilograms, seconds; z is up.
class PhysicsWorld {
public:
    explicit PhysicsWorld(const Eigen::Vector3d &gravity = { 0.0, 0.0, -9.81 });
    ~PhysicsWorld();
    PhysicsWorld(const PhysicsWorld &) = delete;
    PhysicsWorld &operator=(const PhysicsWorld &) = delete;

    /// An infinite static plane {x : normal . x = offset}; returns its id.
    int addGroundPlane(const Eigen::Vector3d &normal = Eigen::Vector3d::UnitZ(), double offset = 0.0);
    /// A rigid body from the collision geometry of a model's root link (boxes, cylinders, spheres,
    /// and meshes as their convex hull), at `pose` in the world. Mass in kilograms, from the
    /// model's inertial data when `mass` is not positive; 0 then makes a static body. Throws
    /// std::invalid_argument when the link has no collision geometry or the pose is not finite.
    int addBody(
        const model::KinematicModel &model, const Eigen::Isometry3d &pose, double mass = 0.0, double friction = 0.8);

    /// Advances by `seconds` in fixed steps of `step` seconds.
    void simulate(double seconds, double step = 1.0 / 240.0);
    /// The pose of a body's root link in the world.
    Eigen::Isometry3d pose(int id) const;
    /// Linear speed of a body's centre of mass, m/s.
    double speed(int id) const;
    int bodyCount() const;

private:
    struct Private;
    std::unique_ptr<Private> d;
};

} // namespace gw::sim
