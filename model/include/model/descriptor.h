#pragma once

#include "model/kinematic_model.h"
#include "model/kinematic_state.h"

#include <Eigen/Core>

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace gw::model {

struct GraspObject;

/// How an object is condensed into the fixed-length key a database matches on. Implementations
/// are registered by name (descriptorMethod()), so a database names the method it was built with
/// and a new method can be added without touching the tree.
class DescriptorMethod {
public:
    virtual ~DescriptorMethod() = default;
    /// The name a database records ("extents-d2").
    virtual std::string name() const = 0;
    /// The number of values of a descriptor.
    virtual int dimensions() const = 0;
    /// Per-dimension weights of the metric a new database starts with.
    virtual std::vector<double> defaultWeights() const = 0;
    /// The descriptor of a body's collision geometry at the link poses of `state`. Deterministic:
    /// the same geometry gives the same values.
    virtual std::vector<float> compute(const KinematicModel &model, const KinematicState &state) const = 0;
};

/// The default descriptor, "extents-d2", 19 values: the extents along the principal axes, longest
/// first, in units of 0.1 m (3 values), then the D2 shape distribution (Osada et al.): the histogram
/// of distances between random pairs of surface points, over 16 bins from 0 to the diagonal of the
/// principal extents, as fractions that sum to 1 (scale-free, so shape and size are separate).
class ExtentsD2Descriptor : public DescriptorMethod {
public:
    static constexpr int kBins = 16;
    static constexpr double kLengthUnit = 0.1; ///< metres per descriptor unit of an extent
    static constexpr int kSamples = 1024;      ///< surface samples
    static constexpr int kPairs = 8192;        ///< random pairs of samples

    std::string name() const override { return "extents-d2"; }
    int dimensions() const override { return 3 + kBins; }
    /// Extents weigh 1 (0.1 m of difference counts 1), each D2 bin 4 (a histogram that differs by
    /// 0.25 in one bin counts like 0.05 m of size).
    std::vector<double> defaultWeights() const override;
    std::vector<float> compute(const KinematicModel &model, const KinematicState &state) const override;
};

/// The registered method of that name; throws std::invalid_argument naming it when there is none.
const DescriptorMethod &descriptorMethod(std::string_view name);

/// The default method (extents-d2).
const DescriptorMethod &defaultDescriptorMethod();

/// The descriptor of an object at its neutral configuration by `method`.
std::vector<float> describeObject(
    const GraspObject &object, const DescriptorMethod &method = defaultDescriptorMethod());

/// `count` points spread uniformly over the surface of every link's collision geometry (visual
/// where a link has none), in the model's root frame; seeded, so the same call gives the same
/// points.
std::vector<Eigen::Vector3d> sampleSurface(
    const KinematicModel &model, const KinematicState &state, int count, std::uint32_t seed);

/// The weighted Euclidean distance sqrt(sum w_i (a_i - b_i)^2) of two descriptors of equal size.
double weightedDistance(std::span<const float> a, std::span<const float> b, std::span<const float> weights);

} // namespace gw::model
