// The registry of grasp algorithms and the five built in.
#include "model/grasp/grasp_algorithm.h"

#include "model/grasp/alignment.h"
#include "model/grasp/grasp_template.h"

#include <algorithm>
#include <mutex>
#include <stdexcept>

namespace gw::model {

ShapeClass shapeClass(const ShapeMeasures &object)
{
    const Eigen::Vector3d e = object.extents;
    if (e[0] <= 0 || e[2] / e[0] > 0.8)
        return ShapeClass::Round;
    return e[1] / e[0] < 0.6 ? ShapeClass::Long : ShapeClass::Flat;
}

std::string_view shapeClassName(ShapeClass c)
{
    switch (c) {
    case ShapeClass::Round:
        return "round";
    case ShapeClass::Long:
        return "long";
    case ShapeClass::Flat:
        return "flat";
    }
    return "";
}

namespace {

Eigen::Vector3d axisRatios(const ShapeMeasures &from, const ShapeMeasures &to)
{
    Eigen::Vector3d s;
    for (int i = 0; i < 3; ++i)
        s[i] = from.extents[i] > 1e-9 ? to.extents[i] / from.extents[i] : 1.0;
    return s;
}

Eigen::Vector3d meanRatio(const ShapeMeasures &from, const ShapeMeasures &to)
{
    const double s = from.extents.sum() > 1e-9 ? to.extents.sum() / from.extents.sum() : 1.0;
    return Eigen::Vector3d::Constant(s);
}

/// An algorithm that seeds by the alignment code of SIII.B.3 and scales per axis.
class Aligned : public GraspAlgorithm {
public:
    Grasp seed(const GraspTemplate &hand, const ShapeMeasures &object, bool compact) const override
    {
        Grasp g = hand.placeAligned(object, kind(object), compact);
        g.algorithm = name();
        g.type = GraspTemplate::typeFor(object);
        return g;
    }
    Eigen::Vector3d scale(const Grasp &, const ShapeMeasures &from, const ShapeMeasures &to) const override
    {
        return axisRatios(from, to);
    }

protected:
    virtual AlignmentKind kind(const ShapeMeasures &) const { return AlignmentKind::Cylindrical; }
};

/// Eq. (1): C_h = 1/4 P1 + 1/4 P2 + 1/2 P3, the grasp frame's X along the object's longest axis.
class FingertipCylindrical : public Aligned {
public:
    std::string name() const override { return "fingertip-cylindrical"; }
    std::string summary() const override
    {
        return "precision grasp of a long object: eq. (1) centre on the axis, X along it; scaled per axis";
    }
    bool seeds(int fingers, ShapeClass, const ShapeMeasures &) const override { return fingers >= 3; }
};

/// Eq. (2): C_h = 1/3 (P1 + P2 + P3) on the centre, orientation kept; scaled by the mean extent.
class FingertipSpherical : public Aligned {
public:
    std::string name() const override { return "fingertip-spherical"; }
    std::string summary() const override
    {
        return "precision grasp of a round object: eq. (2) centre on the centroid; scaled by the mean extent";
    }
    bool seeds(int fingers, ShapeClass shape, const ShapeMeasures &) const override
    {
        return fingers >= 3 && shape == ShapeClass::Round;
    }
    Eigen::Vector3d scale(const Grasp &, const ShapeMeasures &from, const ShapeMeasures &to) const override
    {
        return meanRatio(from, to);
    }

protected:
    AlignmentKind kind(const ShapeMeasures &) const override { return AlignmentKind::Spherical; }
};

/// SIII.C.2: the palm and fingers hold, the thumb pushes by force control.
class WholeHandThumbActive : public Aligned {
public:
    std::string name() const override { return "whole-hand-thumb-active"; }
    std::string summary() const override
    {
        return "power grasp: palm and fingers hold, the thumb pushes by force control; scaled per axis";
    }
    std::map<std::string, std::string> defaultParameters() const override
    {
        return { { "minimumActiveForce", "1.0" } };
    }
    bool seeds(int fingers, ShapeClass, const ShapeMeasures &object) const override
    {
        return fingers >= 3 && GraspTemplate::typeFor(object) == "whole-hand";
    }
};

/// Two opposed jaws closing across the object through its centre.
class ParallelAntipodal : public Aligned {
public:
    std::string name() const override { return "parallel-antipodal"; }
    std::string summary() const override
    {
        return "two opposed fingers closing through the centre, across the longest axis; scaled per axis";
    }
    bool seeds(int fingers, ShapeClass, const ShapeMeasures &) const override { return fingers == 2; }

protected:
    AlignmentKind kind(const ShapeMeasures &object) const override
    {
        return shapeClass(object) == ShapeClass::Round ? AlignmentKind::Spherical : AlignmentKind::Cylindrical;
    }
};

/// A grasp replayed as it was made, aligned by principal frames and scaled per axis: what a grasp
/// from another tool, or one that names no known algorithm, gets.
class Template : public Aligned {
public:
    std::string name() const override { return "template"; }
    std::string summary() const override { return "replay with alignment and scaling"; }
    bool seeds(int, ShapeClass, const ShapeMeasures &) const override { return true; }

protected:
    AlignmentKind kind(const ShapeMeasures &object) const override
    {
        return shapeClass(object) == ShapeClass::Round ? AlignmentKind::Spherical : AlignmentKind::Cylindrical;
    }
};

struct Registry {
    std::mutex mutex;
    std::vector<std::unique_ptr<GraspAlgorithm>> algorithms; ///< in registration order

    Registry()
    {
        algorithms.push_back(std::make_unique<ParallelAntipodal>());
        algorithms.push_back(std::make_unique<FingertipSpherical>());
        algorithms.push_back(std::make_unique<WholeHandThumbActive>());
        algorithms.push_back(std::make_unique<FingertipCylindrical>());
        algorithms.push_back(std::make_unique<Template>());
    }

    const GraspAlgorithm *find(std::string_view name) const
    {
        for (const auto &a : algorithms)
            if (a->name() == name)
                return a.get();
        return nullptr;
    }
};

Registry &registry()
{
    static Registry r;
    return r;
}

} // namespace

void registerGraspAlgorithm(std::unique_ptr<GraspAlgorithm> algorithm)
{
    Registry &r = registry();
    std::lock_guard lock(r.mutex);
    if (r.find(algorithm->name()))
        throw std::invalid_argument("a grasp algorithm named '" + algorithm->name() + "' is registered already");
    // Before "template", which seeds everything, so a new algorithm gets its say.
    r.algorithms.insert(r.algorithms.end() - 1, std::move(algorithm));
}

std::vector<std::string> graspAlgorithms()
{
    Registry &r = registry();
    std::lock_guard lock(r.mutex);
    std::vector<std::string> out;
    for (const auto &a : r.algorithms)
        out.push_back(a->name());
    return out;
}

const GraspAlgorithm &graspAlgorithm(std::string_view name)
{
    Registry &r = registry();
    std::lock_guard lock(r.mutex);
    const GraspAlgorithm *a = r.find(name);
    return a ? *a : *r.find("template");
}

const GraspAlgorithm &seedingAlgorithm(int fingers, const ShapeMeasures &object)
{
    Registry &r = registry();
    std::lock_guard lock(r.mutex);
    const ShapeClass shape = shapeClass(object);
    for (const auto &a : r.algorithms)
        if (a->seeds(fingers, shape, object))
            return *a;
    return *r.find("template");
}

} // namespace gw::model
