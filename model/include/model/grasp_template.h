#pragma once

#include "model/database.h"
#include "model/grasp.h"
#include "model/hand.h"
#include "model/object.h"

#include <functional>
#include <string>
#include <vector>

namespace gw::model {

/// A hand's default grasp template, computed once: its open preshape and where its fingertips and
/// palm are at it (hand root frame), ready to be placed on any number of objects.
class GraspTemplate {
public:
    /// Throws std::invalid_argument when the hand has no fingers.
    explicit GraspTemplate(const Hand &hand);

    /// The template placed on an object: the open preshape's joints, the wrist (object frame) put by
    /// the alignment code (paper §III.B.3) so the fingertips' centre lies on the object's centroid,
    /// with the grasp frame's X along the longest principal axis (cylindrical) or the orientation kept
    /// (spherical, for objects about as wide as long); a path approach -> preshape -> close and one
    /// contact per fingertip (2 N, active). `type` is "fingertip" or "whole-hand".
    Grasp place(const ShapeMeasures &object, const std::string &type = "fingertip") const;

    /// Place() without path and contacts, for generated databases that must stay small.
    Grasp placeCompact(const ShapeMeasures &object, const std::string &type = "fingertip") const;

    /// The grasp type a template takes for an object: "whole-hand" (power) when its middle extent
    /// is over 5 cm, else "fingertip" (precision).
    static std::string typeFor(const ShapeMeasures &object)
    {
        return object.extents[1] > 0.05 ? "whole-hand" : "fingertip";
    }

    /// How wide the hand opens: the largest distance between two fingertips' contact points over
    /// the open preshape and 2,000 configurations drawn within the joint limits, metres (0 for a
    /// hand of one finger).
    double aperture() const { return m_aperture; }
    /// Why no grasp of this hand can enclose the object, or empty when one can: it is solid (its
    /// volume over 40 % of its extents' box) and its narrowest extent is wider than the aperture.
    /// A hollow object such as a mug may still be taken by its wall, rim or handle.
    std::string outOfReach(const ShapeMeasures &object) const;

private:
    std::string m_hand;
    JointValues m_open, m_closed;
    std::vector<std::string> m_fingers, m_links;
    std::vector<Eigen::Vector3d> m_tips, m_normals;
    Eigen::Vector3d m_palm;
    double m_aperture = 0.0;
};

/// Turns a grasp stored for one object into a grasp for another. The registry is open: a new
/// algorithm is registered by name without touching the tree.
using GraspAlgorithm = std::function<Grasp(const Grasp &grasp, const ShapeMeasures &from, const ShapeMeasures &to)>;
void registerGraspAlgorithm(const std::string &name, GraspAlgorithm algorithm);
/// Every registered name: "fingertip-spherical", "fingertip-cylindrical", "whole-hand-thumb-active", ...
std::vector<std::string> graspAlgorithms();

/// The grasp applied to another object by its algorithm (an unknown name falls back to
/// "fingertip-cylindrical"): wrist, path wrists and contacts are carried from the stored object's
/// principal frame (centroid, axes) into the new one's and scaled by the ratio of their extents
/// along each axis ("fingertip-spherical": by the ratio of mean extents). Provenance becomes
/// "retrieved".
Grasp applyGrasp(const Grasp &grasp, const ShapeMeasures &from, const ShapeMeasures &to);

/// The shape measures of an entry's geometry: its parametric shape, or its file (relative to the
/// database folder). Throws LoadError when the file does not load.
ShapeMeasures entryMeasures(
    const DatabaseEntry &entry, const std::filesystem::path &databaseFolder, const PackagePath &packages = {});

/// The object of an entry, to refine its grasps on: its parametric shape, or its file (relative
/// to the database folder), with the entry's surface and, when it records one, its mass (kg);
/// a shape without a mass gets the density of water. Throws LoadError when the file does not
/// load, std::invalid_argument for a shape with bad sizes.
GraspObject entryObject(
    const DatabaseEntry &entry, const std::filesystem::path &databaseFolder, const PackagePath &packages = {});

} // namespace gw::model
