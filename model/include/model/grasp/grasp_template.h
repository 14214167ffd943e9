#pragma once

#include "model/bodies/hand.h"
#include "model/bodies/object.h"
#include "model/grasp/alignment.h"
#include "model/grasp/grasp.h"

#include <string>
#include <vector>

namespace gw::model {

/// A hand's default grasp template, computed once: its open preshape and where its fingertips and
/// palm are at it (hand root frame), ready to be placed on any number of objects.
class GraspTemplate {
public:
    /// Throws std::invalid_argument when the hand has no fingers.
    explicit GraspTemplate(const Hand &hand);

    /// The template placed on an object by the algorithm the registry picks for the hand and the
    /// object's shape class (seedingAlgorithm()): the open preshape's joints, the wrist (object
    /// frame) put by the alignment code (paper SIII.B.3) so the fingertips' centre lies on the
    /// object's centroid, with the grasp frame's X along the longest principal axis (cylindrical)
    /// or the orientation kept (spherical); a path approach -> preshape -> close and one contact per
    /// fingertip (2 N, active). `type`, "fingertip" or "whole-hand", overrides the algorithm's.
    Grasp place(const ShapeMeasures &object, const std::string &type = {}) const;

    /// Place() without path and contacts, for generated databases that must stay small.
    Grasp placeCompact(const ShapeMeasures &object, const std::string &type = {}) const;

    /// What the algorithms seed with: the template aligned by `kind`, named "template", with no
    /// algorithm or type set; `compact` leaves out joints, path and contacts.
    Grasp placeAligned(const ShapeMeasures &object, AlignmentKind kind, bool compact) const;

    /// The hand's fingers (the thumb included).
    int fingerCount() const { return int(m_fingers.size()); }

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

} // namespace gw::model
