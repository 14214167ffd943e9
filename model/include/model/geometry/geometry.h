#pragma once

#include "model/geometry/mesh.h"

#include <Eigen/Geometry>

#include <memory>
#include <string>

namespace gw::model {

/// One visual or collision shape of a link, placed by `origin` in the link frame.
struct Geometry {
    enum class Kind { Box, Cylinder, Sphere, Mesh };

    Kind kind = Kind::Box;
    Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
    Eigen::Vector3d boxSize = Eigen::Vector3d::Zero(); ///< full edge lengths in metres
    double radius = 0.0;                               ///< cylinder or sphere, metres
    double length = 0.0;                               ///< cylinder along its z axis, metres
    std::string meshUri;                               ///< as written in the source file
    std::string meshFile;                              ///< the file it resolved to
    Eigen::Vector3d meshScale = Eigen::Vector3d::Ones();
    std::shared_ptr<const TriangleMesh> mesh;        ///< loaded mesh, unscaled
    Eigen::Vector4f rgba{ 0.7f, 0.7f, 0.72f, 1.0f }; ///< display colour
};

} // namespace gw::model
