#pragma once

#include "model/bodies/object.h"
#include "model/grasp/grasp.h"
#include "model/matching/descriptor.h"

#include <Eigen/Geometry>

#include <limits>
#include <span>
#include <string>
#include <vector>

namespace gw::model {

/// A stored grasp and the object it was made for, as a query found it.
struct TransferSource {
    Grasp grasp;
    ShapeMeasures measures; ///< of the stored object
    double distance = 0.0;  ///< of its entry from the query, in the database's metric
    std::string entry;
};

/// The object a grasp goes to.
struct TransferTarget {
    ShapeMeasures measures;
    std::vector<SurfacePoint> surface; ///< sampleSurfacePoints() of it, a few thousand
};

struct TransferOptions {
    /// The hand's widest opening between two fingertips (GraspTemplate::aperture()): the scaled
    /// contacts are kept within it.
    double aperture = std::numeric_limits<double>::infinity();
    /// Sources whose distance is within this factor of the nearest one's are interpolated with it.
    double interpolateWithin = 1.25;
};

/// How a transfer went, for people and tests.
struct TransferResult {
    Grasp grasp;                      ///< object frame of the target; provenance "retrieved"
    std::vector<std::string> entries; ///< the sources used, nearest first
    std::vector<double> weights;      ///< their weights (sum 1)
    std::string frame;                ///< the principal frame chosen: "x+ y+ z+", "x- y- z+", ...
    double fit = 0.0;                 ///< mean distance, metres, of the carried contacts from the new surface
    Eigen::Vector3d scale = Eigen::Vector3d::Ones(); ///< along the principal axes, after the aperture's limit
};

/// The principal frames a symmetric object allows: the target's axes with the sign flips that keep
/// a right-handed frame (4), and, where two extents are within 10 % of each other, those axes
/// swapped too; as rotations taking the source's principal axes to the target's.
struct PrincipalFrame {
    Eigen::Matrix3d axes; ///< the target's axes as the source's map onto them, columns
    std::string label;
};
std::vector<PrincipalFrame> principalFrames(const ShapeMeasures &to);

/// Carries a grasp from one object's principal frame into another's (`toAxes`, one of
/// principalFrames()), scaling offsets from the centroid by `scale` along the axes. Quality and
/// validation records are dropped; provenance becomes "retrieved".
Grasp carryGrasp(Grasp grasp, const ShapeMeasures &from, const ShapeMeasures &to, const Eigen::Matrix3d &toAxes,
    const Eigen::Vector3d &scale);

/// Puts each contact on the nearest point of the surface, its normal the surface's into the object.
void projectContacts(Grasp &grasp, std::span<const SurfacePoint> surface, const Eigen::Vector3d &centroid);

/// The grasp between `a` and `b`: wrist translation linear and rotation spherical (SE(3) by parts),
/// joints and path waypoints linear, `t` from 0 (a) to 1 (b); contacts from the nearer one.
Grasp interpolateGrasps(const Grasp &a, const Grasp &b, double t);

/// The paper's transfer (SII, SIII.E): the nearest source's grasp carried to the target by its
/// algorithm's scale, in the principal frame whose carried contacts fit the new surface best (for
/// a grasp with a quality record, whose contacts were measured; else the first frame),
/// kept within the hand's aperture, interpolated with the next sources when they are about as near
/// (weights by inverse distance), and its contacts projected onto the new surface. Throws
/// std::invalid_argument when there is no source.
TransferResult transferGrasp(
    std::span<const TransferSource> sources, const TransferTarget &target, const TransferOptions &options = {});

} // namespace gw::model
