#pragma once

#include "model/bodies/hand.h"
#include "model/bodies/object.h"
#include "model/io/package_path.h"
#include "model/io/urdf_import.h"
#include "model/kinematics/kinematic_state.h"

#include <Eigen/Geometry>

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace gw::model {

/// The arm a hand is mounted on, as a world file names it.
struct WorldMount {
    std::filesystem::path arm;                                ///< the arm's URDF, absolute
    std::string flange;                                       ///< the arm link the hand is mounted on
    Eigen::Isometry3d offset = Eigen::Isometry3d::Identity(); ///< the hand's root in the flange frame
};

/// A hand, object or environment piece as a world file names it.
struct WorldBody {
    std::string name;
    std::filesystem::path file;                             ///< absolute; written relative to the world file
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity(); ///< the body's root frame in the world frame
    std::map<std::string, double> joints;                   ///< actuated joint values by name (radians, metres)
    std::optional<WorldMount> mount;                        ///< hands only: the manipulator it sits on
    std::optional<SurfaceProperties> surface;               ///< objects only: overrides the object file's surface
    std::optional<double> mass;                             ///< objects only: overrides its mass, kg
};

/// What a world file holds: hand (+ manipulator), objects and environment, all by reference.
struct WorldDescription {
    std::string name;
    std::optional<WorldBody> hand;
    std::vector<WorldBody> objects;
    std::vector<WorldBody> environment;
};

/// A body loaded from its file: a kinematic model and its current state.
struct Body {
    Body(std::string name, std::filesystem::path file, UrdfImport import);

    std::string name;
    std::filesystem::path file;
    std::shared_ptr<const KinematicModel> model;
    std::vector<MeshReference> meshes;
    KinematicState state;                      ///< base = the body's pose in the world
    std::shared_ptr<const Hand> hand;          ///< the hand's palm and fingers, for the world's hand
    std::shared_ptr<const GraspObject> object; ///< surface, mass and measures, for objects
    std::optional<WorldMount> mount;           ///< the arm the hand is on, as the world file says
};

/// A world with every body loaded: what the application edits and draws.
struct World {
    std::string name;
    std::optional<Body> hand;
    std::vector<Body> objects;
    std::vector<Body> environment;
};

/// Loads every body a world file names, applies its poses and joint values and computes the link
/// poses. `worldFile` names the file in errors. Throws LoadError.
World instantiateWorld(
    const WorldDescription &description, const std::string &worldFile, const PackagePath &packages = {});

/// The description of a loaded world, with its current poses and joint values.
WorldDescription describeWorld(const World &world);

/// Reads a world file (validated against the schema). Throws LoadError with file, line and column.
WorldDescription readWorld(const std::filesystem::path &file);

/// The XML text of a world, with file references relative to `worldFile`'s folder.
std::string writeWorld(const WorldDescription &world, const std::filesystem::path &worldFile);

/// Writes a world file atomically (see writeFileAtomically). Throws SaveError.
void saveWorld(const WorldDescription &world, const std::filesystem::path &worldFile);

/// Loads a hand file (URDF or hand description) and mounts it on the arm, if any.
Hand loadWorldHand(const WorldBody &body, const PackagePath &packages = {});

/// Loads a body file: a hand description (.gwhand.xml), a URDF, or a mesh file (STL, OBJ, DAE, glTF, PLY) as a one-link
/// model named after it.
UrdfImport importBody(const std::filesystem::path &file, const PackagePath &packages = {});

} // namespace gw::model
