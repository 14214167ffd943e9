// The touch sensors of a GraspSimulation: shapes a skin's thickness proud of a link, read for how
// deep they reach into the object and the normal force the link's contacts carry through them.
#include "physics/grasp_simulation_private.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gw::sim {

int GraspSimulation::addTouchSensor(TouchSensor sensor)
{
    if (sensor.link < 0 || sensor.link >= static_cast<int>(d->hand->model->links().size()))
        throw std::invalid_argument("grasp simulation: touch sensor '" + sensor.name + "' names no link of the hand");
    std::vector<std::unique_ptr<btConvexShape>> parts;
    for (const TouchSensor::Part &p : sensor.parts) {
        switch (p.kind) {
        case TouchSensor::Part::Kind::Sphere:
            parts.push_back(std::make_unique<btSphereShape>(p.size.x()));
            break;
        case TouchSensor::Part::Kind::Box:
            parts.push_back(std::make_unique<btBoxShape>(toBullet(p.size)));
            break;
        case TouchSensor::Part::Kind::Capsule:
            parts.push_back(std::make_unique<btCapsuleShapeZ>(p.size.x(), 2.0 * p.size.y()));
            break;
        case TouchSensor::Part::Kind::Hull: {
            std::unique_ptr<btConvexShape> hull = makeHull(p.points);
            hull->setMargin(p.size.x() + kShapeMargin); // the skin over the link's own margin
            parts.push_back(std::move(hull));
            break;
        }
        }
    }
    d->sensors.push_back(std::move(sensor));
    d->sensorShapes.push_back(std::move(parts));
    return static_cast<int>(d->sensors.size()) - 1;
}

int GraspSimulation::touchSensorCount() const
{
    return static_cast<int>(d->sensors.size());
}

const TouchSensor &GraspSimulation::touchSensor(int sensor) const
{
    return d->sensors.at(static_cast<std::size_t>(sensor));
}

TouchReading GraspSimulation::readTouchSensor(int index) const
{
    const TouchSensor &sensor = d->sensors.at(static_cast<std::size_t>(index));
    model::KinematicState state(*d->hand->model);
    state.base = d->handBase;
    model::forwardKinematics(*d->hand->model, state, configuration());
    const Eigen::Isometry3d link = model::linkWorldPose(state, sensor.link);
    const btTransform objectPose = d->objectBody->getWorldTransform();
    const auto &parts = d->sensorShapes[static_cast<std::size_t>(index)];
    TouchReading reading;
    for (std::size_t p = 0; p < sensor.parts.size(); ++p) {
        const ClosestPoints c
            = closestPoints(*parts[p], toBullet(link * sensor.parts[p].pose), *d->objectShape.compound, objectPose);
        if (-c.distance > reading.penetration) {
            reading.penetration = -c.distance;
            reading.point = c.onB;
            reading.normal = -c.normalOnB;
        }
    }
    // The force is what the physics' contacts of the link carry through the sensor's shapes, as a
    // tactile pad measures it: a stiffness times penetration would count the physics' contact
    // stiffness once per manifold point and the shapes' margins besides (a pad pressing 10 N read
    // 3.5 N that way).
    static const btSphereShape probe(1e-4);
    for (const SimulationContact &c : contacts()) {
        if (c.link != sensor.link)
            continue;
        for (std::size_t p = 0; p < sensor.parts.size(); ++p) {
            const ClosestPoints inside
                = closestPoints(probe, toBullet(Eigen::Isometry3d(Eigen::Translation3d(c.point))), *parts[p],
                    toBullet(link * sensor.parts[p].pose));
            if (inside.distance < 1e-3) {
                reading.force += c.normalForce;
                break;
            }
        }
    }
    return reading;
}

std::vector<TouchSensor> defaultTouchSensors(const model::Hand &hand, double skin, double stiffness)
{
    std::vector<TouchSensor> sensors;
    auto cover = [&](const std::string &name, int link) {
        TouchSensor s;
        s.name = name;
        s.link = link;
        s.stiffness = stiffness;
        TouchSensor::Part part;
        part.kind = TouchSensor::Part::Kind::Hull;
        part.size.x() = skin;
        part.points = linkPoints(hand.model->links()[link]);
        if (part.points.empty())
            return;
        s.parts.push_back(std::move(part));
        sensors.push_back(std::move(s));
    };
    for (const model::Finger &f : hand.fingers)
        for (int j : f.chain)
            cover(f.name + "/" + hand.model->links()[hand.model->joints()[j].childLink].name,
                hand.model->joints()[j].childLink);
    cover("palm", hand.palmLink >= 0 ? hand.palmLink : hand.model->rootLink());
    return sensors;
}

} // namespace gw::sim
