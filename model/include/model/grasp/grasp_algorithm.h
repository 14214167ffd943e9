#pragma once

#include "model/bodies/object.h"
#include "model/grasp/grasp.h"

#include <Eigen/Core>

#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace gw::model {

class GraspTemplate;

/// What a shape is like for grasping, from its principal extents (longest first): round (the
/// shortest over 0.8 of the longest: balls, cubes), long (the middle under 0.6 of the longest:
/// pens, bottles, barbells), else flat (boxes, plates, mugs).
enum class ShapeClass { Round, Long, Flat };

ShapeClass shapeClass(const ShapeMeasures &object);
std::string_view shapeClassName(ShapeClass c); ///< "round", "long", "flat"

/// The algorithm a leaf grasp names (paper SIII.E: "each leaf provides a specific algorithm"): how
/// a grasp is seeded for a new object and how a stored grasp is carried to another object. A new
/// algorithm is one class registered by name; the database's tree does not change.
class GraspAlgorithm {
public:
    virtual ~GraspAlgorithm() = default;
    virtual std::string name() const = 0;
    /// One line for people.
    virtual std::string summary() const = 0;
    /// The parameters it reads from Grasp::parameters, with their defaults.
    virtual std::map<std::string, std::string> defaultParameters() const { return {}; }
    /// Whether it seeds grasps for this hand (by its fingers) and this shape class.
    virtual bool seeds(int fingers, ShapeClass shape, const ShapeMeasures &object) const = 0;
    /// A seed grasp for the object from the hand's template: wrist (object frame), open preshape,
    /// path and one contact per fingertip; `compact` leaves out the path and contacts.
    virtual Grasp seed(const GraspTemplate &hand, const ShapeMeasures &object, bool compact) const = 0;
    /// How much a stored grasp is scaled along each principal axis (longest first) to go from one
    /// object to another.
    virtual Eigen::Vector3d scale(const Grasp &grasp, const ShapeMeasures &from, const ShapeMeasures &to) const = 0;
};

/// Registers an algorithm under its name. Throws std::invalid_argument when the name is taken.
/// Built in: "parallel-antipodal", "fingertip-spherical", "whole-hand-thumb-active",
/// "fingertip-cylindrical", "template" (asked in that order by seedingAlgorithm()).
void registerGraspAlgorithm(std::unique_ptr<GraspAlgorithm> algorithm);
/// Every registered name, in registration order.
std::vector<std::string> graspAlgorithms();
/// The algorithm of that name; "template" when there is none (a grasp from another tool replays).
const GraspAlgorithm &graspAlgorithm(std::string_view name);
/// The first registered algorithm that seeds a hand with `fingers` fingers on this object.
const GraspAlgorithm &seedingAlgorithm(int fingers, const ShapeMeasures &object);

} // namespace gw::model
