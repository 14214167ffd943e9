#pragma once

#include "model/io/package_path.h"
#include "model/io/urdf_import.h"
#include "model/kinematics/kinematic_state.h"

#include <Eigen/Geometry>

#include <filesystem>
#include <string>
#include <string_view>

namespace gw::model {

/// How an object's surface behaves in a grasp.
struct SurfaceProperties {
    double friction = 0.5;  ///< Coulomb coefficient against the fingers
    bool soft = false;      ///< rigid when false
    double stiffness = 0.0; ///< N/m, for a soft surface
    bool fragile = false;   ///< grasp forces should stay low

    bool operator==(const SurfaceProperties &) const = default;
};

/// Mass (kg), centre of mass and inertia about it (kg m^2), in the object's root frame.
struct MassProperties {
    double mass = 0.0;
    Eigen::Vector3d centerOfMass = Eigen::Vector3d::Zero();
    Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
    std::string source; ///< "given", "density", "urdf" or "default density"
};

/// What an object's collision geometry measures, in its root frame (metres). Overlapping parts are
/// counted once each (the volume of a union of primitives is the sum of its parts).
struct ShapeMeasures {
    double volume = 0.0;                                         ///< m^3
    double area = 0.0;                                           ///< m^2
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();          ///< of the volume
    Eigen::Matrix3d principalAxes = Eigen::Matrix3d::Identity(); ///< columns, longest extent first, right-handed
    Eigen::Vector3d extents = Eigen::Vector3d::Zero();           ///< along the principal axes, longest first
    Eigen::AlignedBox3d bounds;                                  ///< axis-aligned, root frame
    Eigen::Matrix3d unitInertia = Eigen::Matrix3d::Zero();       ///< about the centroid at density 1 kg/m^3
};

/// Measures every link's collision geometry (visual where a link has none) at the link poses of `state`.
ShapeMeasures measureShape(const KinematicModel &model, const KinematicState &state);

/// A thing to grasp: a kinematic model (one link, or articulated), its surface and mass properties.
struct GraspObject {
    std::string name;
    std::shared_ptr<const KinematicModel> model;
    std::vector<MeshReference> meshes;
    std::filesystem::path file;            ///< the URDF or mesh
    std::filesystem::path descriptionFile; ///< the .gwobject.xml, empty when there is none
    SurfaceProperties surface;
    MassProperties mass;
    ShapeMeasures measures; ///< at the neutral configuration

    bool isArticulated() const { return model->nq() > 0; }
};

/// Loads an object: a URDF, a mesh, or an object description (.gwobject.xml) naming one with surface
/// and mass. Mass comes from the description (a mass, or a density times the volume), else from the
/// URDF's inertial data, else from the density of water. Throws LoadError with file, line and column.
GraspObject loadObject(const std::filesystem::path &file, const PackagePath &packages = {});

/// The object with another mass (kg): inertia scaled with it, the centre of mass kept.
/// Throws std::invalid_argument for a mass that is not positive and finite.
GraspObject withMass(GraspObject object, double mass);

/// Whether a file or object name says nothing about the object ("textured_modified.obj", "model").
bool isGenericObjectName(std::string_view name);

/// `name`, or when it is generic (isGenericObjectName()), the name of the nearest folder above
/// `file` that is not generic itself ("meshes", "google_16k", ... are passed over): the golf and
/// tennis balls of YCB are both meshes/textured_modified.obj, in folders of their own names.
std::string meaningfulObjectName(const std::string &name, const std::filesystem::path &file);

/// The density used when nothing gives an object's mass: water, kg/m^3.
inline constexpr double kDefaultDensity = 1000.0;

} // namespace gw::model
