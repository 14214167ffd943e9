#pragma once

#include "model/kinematics/kinematic_model.h"

#include <Eigen/Geometry>

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace gw::model {

/// A shape of a parametric family, in metres, placed by `pose` in its object's frame:
/// sphere {radius}, cylinder {radius, length}, capsule {radius, length of the straight part},
/// box {x, y, z edge lengths}, torus {major radius, tube radius}. Cylinders, capsules and tori have
/// their axis along the shape's z.
struct ParametricShape {
    enum class Kind { Sphere, Cylinder, Box, Capsule, Torus };

    Kind kind = Kind::Sphere;
    std::vector<double> size;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();

    bool operator==(const ParametricShape &o) const
    {
        return kind == o.kind && size == o.size && pose.matrix() == o.pose.matrix();
    }
};

/// "sphere", "cylinder", "box", "capsule", "torus".
std::string_view shapeKindName(ParametricShape::Kind kind);
/// The kind of that name, nullopt when there is none.
std::optional<ParametricShape::Kind> shapeKindFromName(std::string_view name);
/// How many size values a kind takes.
int shapeSizeCount(ParametricShape::Kind kind);

/// A one-link kinematic model of the shape (a torus as a triangle mesh). Throws
/// std::invalid_argument "expected N, got M" for a wrong number of sizes, or for a size that is not
/// positive.
std::shared_ptr<const KinematicModel> shapeModel(const ParametricShape &shape, const std::string &name = "shape");

} // namespace gw::model
