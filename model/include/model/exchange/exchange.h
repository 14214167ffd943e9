#pragma once
// The grasp formats roboticists exchange (docs/file-formats.md): MoveIt's moveit_msgs/Grasp as
// YAML (with the hand's SRDF), Simox's ManipulationObject with a GraspSet, DexGraspBench's
// per-object grasp arrays and ACRONYM's HDF5. Each writer takes grasps of one object for one hand;
// each reader gives them back with what its format holds. What a format cannot hold (contacts,
// forces, the validation record) stays in the database.

#include "model/grasp/grasp.h"

#include <Eigen/Core>

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace gw::model {

struct Hand;

namespace exchange {

enum class Format { MoveIt, Simox, DexGraspBench, Acronym };

/// "moveit", "simox", "dexgraspbench", "acronym".
std::string_view formatName(Format format);
/// The format of that name; throws std::invalid_argument listing the names.
Format formatByName(std::string_view name);
/// The format a file's name says (.yaml/.yml, .xml, .npy, .h5/.hdf5), nullopt when none.
std::optional<Format> formatOfFile(const std::filesystem::path &file);

/// What an SRDF says of a hand: its end effector and named joint states.
struct EndEffector {
    std::string name;
    std::string group;
    std::string parentLink; ///< the link whose pose moveit_msgs/Grasp::grasp_pose gives
    std::string parentGroup;
};
struct GroupState {
    std::string name;
    std::string group;
    JointValues joints;
};
struct Srdf {
    std::filesystem::path file;
    std::vector<EndEffector> endEffectors;
    std::vector<GroupState> groupStates;
};

/// Reads an SRDF (well-formedness only; its elements checked as read). Throws LoadError naming the
/// file, line and column.
Srdf loadSrdf(const std::filesystem::path &file);

/// The SRDF's group states whose joints are all the hand's, as the hand's preshapes (a state of
/// the same name as one the hand has replaces it). Returns how many were added or replaced.
int addSrdfPreshapes(Hand &hand, const Srdf &srdf);

/// A grasp of an object, as the formats exchange them.
struct ObjectGrasps {
    std::string object;               ///< the object's name (the frame of the poses)
    std::filesystem::path objectFile; ///< the object's file when known (Simox, DexGraspBench, ACRONYM)
    double scale = 1.0;               ///< the object's scale in the file (DexGraspBench, ACRONYM)
    std::optional<double> mass;       ///< kilograms, when known
    std::vector<Grasp> grasps;
};

/// How the grasps of a hand are exchanged: the hand, and the end effector of its SRDF when given.
struct ExchangeHand {
    const Hand *hand = nullptr;
    std::optional<EndEffector> endEffector;
    std::vector<GroupState> groupStates; ///< the SRDF's, to name a preshape that matches one
};

/// The joints a grasp's postures list: the hand's actuated joints that close or spread its
/// fingers, in the model's order (no wrist joint, no mimic joint).
std::vector<std::string> postureJoints(const Hand &hand);

/// The writers: the file's text (MoveIt, Simox) or bytes (DexGraspBench, ACRONYM).
std::string writeMoveIt(const std::vector<ObjectGrasps> &objects, const ExchangeHand &hand);
std::string writeSimox(const ObjectGrasps &object, const ExchangeHand &hand);

/// The readers. Throws LoadError naming the file, and its line and column where the format has them.
std::vector<ObjectGrasps> readMoveIt(const std::filesystem::path &file, const ExchangeHand &hand);
ObjectGrasps readSimox(const std::filesystem::path &file, const ExchangeHand &hand);

/// Writes `objects` to `file` in `format` atomically; throws SaveError naming the file, or
/// std::invalid_argument when the format cannot take them (ACRONYM: a hand with two jaws, one
/// object; Simox and DexGraspBench: one object).
void exportGrasps(Format format, const std::vector<ObjectGrasps> &objects, const ExchangeHand &hand,
    const std::filesystem::path &file);
/// Reads the grasps of `file` in `format`.
std::vector<ObjectGrasps> importGrasps(Format format, const std::filesystem::path &file, const ExchangeHand &hand);

} // namespace exchange
} // namespace gw::model
