#pragma once

#include "model/io/package_path.h"
#include "model/io/urdf_import.h"

#include <Eigen/Core>

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace gw::model {

struct KinematicState;

/// A chain from the palm to a fingertip link, with its contact and the paper's force parameters.
struct Finger {
    std::string name;
    int tipLink = -1;
    std::vector<int> chain; ///< joints from the palm to the tip, in that order (fixed and mimic included)
    Eigen::Vector3d contactPoint = Eigen::Vector3d::Zero();   ///< metres, in the tip link's frame
    Eigen::Vector3d contactNormal = Eigen::Vector3d::UnitX(); ///< unit, tip frame, pointing out of the pad
    double weight = 1.0;                                      ///< w_i of the force objective (paper eq. 3)
    double maxForce = 10.0;                                   ///< f_imax, newtons
    bool thumb = false;
};

/// Named joint values of a hand: "open", "pinch", ... (radians, metres).
struct Preshape {
    std::string name;
    std::map<std::string, double> joints;
};

/// A grasping mechanism: its kinematic model with a palm, fingers and preshapes. Built from a URDF
/// alone (detectHand) or from a hand description that names the URDF and refines what detection finds.
struct Hand {
    std::string name;
    std::shared_ptr<const KinematicModel> model;
    std::vector<MeshReference> meshes;
    std::filesystem::path urdfFile;
    std::filesystem::path descriptionFile; ///< empty when the hand comes from a URDF alone
    int palmLink = -1;
    std::vector<Finger> fingers;
    std::vector<Preshape> preshapes;

    /// The finger of that name, nullptr when there is none.
    const Finger *finger(std::string_view fingerName) const;
    /// q for a preshape: the neutral configuration with the preshape's joints set (clamped to limits).
    /// Throws std::invalid_argument naming an unknown preshape or joint.
    Eigen::VectorXd preshape(std::string_view preshapeName) const;
};

/// Every finger's contact point at `state`'s link poses (forwardKinematics done), world frame.
std::vector<Eigen::Vector3d> fingertipPoints(const Hand &hand, const KinematicState &state);

/// How far apart points are: their mean distance from their centroid (0 for none).
double spread(const std::vector<Eigen::Vector3d> &points);

/// The joints from the URDF's root down to the palm, root first: a forearm's wrist (none when the
/// palm is the root). They carry every finger alike: no finger closes or presses with them, and
/// the simulation starts at the palm.
std::vector<int> wristJoints(const Hand &hand);

/// Per model joint: whether it spreads its finger rather than bends it, a revolute joint whose
/// axis lies more than 45 degrees across the axis of the finger's last revolute joint (an
/// abduction, a thumb's rotation toward the palm, a knuckle that turns a finger about the palm's
/// normal). The default "closed" preshape leaves them where "open" has them: closing a spread
/// joint to its limit swings the finger sideways, not onto the object.
std::vector<bool> spreadJoints(const Hand &hand);

/// Whether a joint's limits say nothing of how far it turns: continuous, unbounded, or spanning
/// more than half a turn, which no finger's joint bends (the Robonaut 2's are all -4 to 4 rad:
/// closed to 4, a finger folds 229 degrees through its palm).
bool placeholderLimits(const Joint &joint);

/// Where the default "closed" preshape puts a finger's bending joint with placeholderLimits: a
/// quarter turn from its value in `open` (the whole configuration) in the positive sense, within a
/// finite upper limit. std::nullopt for any other joint: it closes to its upper limit.
std::optional<double> placeholderClosing(const Hand &hand, int joint, const Eigen::VectorXd &open);

/// The translational rows of linkJacobian (the model's root frame) with the wrist's coordinates'
/// columns zero: how the fingers alone move a point on `link` (`state` after forwardKinematics).
Eigen::MatrixXd fingerJacobian(
    const Hand &hand, const KinematicState &state, int link, const Eigen::Vector3d &pointInLink);

/// Finds the palm and fingers of a hand from its tree: the palm is the first link below the root whose
/// children lead to two or more moving joints; each such child subtree is a finger whose tip is its
/// deepest link (subtrees of mimic joints alone that are shallower than the real fingers, such as a
/// parallel linkage's inner knuckles, are not fingers). The contact point is the far end of the tip
/// link's geometry. Preshapes "open" (neutral) and "closed" (upper limits) are provided.
Hand detectHand(UrdfImport import, const std::filesystem::path &urdfFile);

/// Empty when the hand has fingers to grasp with; otherwise a sentence that names the hand and
/// says what its URDF lacks: any movable joint, or two chains of them that branch from a palm (an
/// arm without a hand, a single finger).
std::string whyNoFingers(const Hand &hand);

/// Loads a hand: a URDF (then detectHand), or a hand description (.gwhand.xml) validated against the
/// schema. Throws LoadError naming the file, line and column, or the finger, link or joint at fault.
Hand loadHand(const std::filesystem::path &file, const PackagePath &packages = {});

/// The XML text of a hand description for `hand`, with the URDF relative to `descriptionFile`.
std::string writeHandDescription(const Hand &hand, const std::filesystem::path &descriptionFile);

} // namespace gw::model
