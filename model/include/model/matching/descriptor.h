#pragma once

#include "model/kinematics/kinematic_model.h"
#include "model/kinematics/kinematic_state.h"

#include <Eigen/Core>

#include <cmath>
#include <cstdint>
#include <memory>
#include <random>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace gw::model {

struct GraspObject;
struct SurfaceProperties;

/// A named run of a descriptor's values that the metric treats as one: its distance is the
/// weighted Euclidean distance over those values, and a descriptor's distance is the sum of its
/// components' (so a query can say which component made a match near or far).
struct DescriptorComponent {
    std::string name; ///< "size", "d2", ...
    int offset = 0;
    int size = 0;
};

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
    /// The components, in order, covering every value once.
    virtual std::vector<DescriptorComponent> components() const = 0;
    /// The descriptor of a body's collision geometry at the link poses of `state`, with its surface
    /// (a method may ignore it). Deterministic: the same geometry gives the same values.
    virtual std::vector<float> compute(
        const KinematicModel &model, const KinematicState &state, const SurfaceProperties &surface) const = 0;
    /// compute() with the default surface.
    std::vector<float> compute(const KinematicModel &model, const KinematicState &state) const;
    /// The descriptor `d` of a shape for a copy `scale` times as large with another surface, its
    /// distributions jittered by the noise of sampling (sigma 0.003): how generated databases grow
    /// past the shapes whose descriptors they compute.
    virtual std::vector<float> variant(
        std::span<const float> d, double scale, const SurfaceProperties &surface, std::mt19937 &rng) const = 0;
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
    /// One component, "extents-d2", so the metric is the weighted Euclidean distance it always was.
    std::vector<DescriptorComponent> components() const override;
    using DescriptorMethod::compute;
    std::vector<float> compute(
        const KinematicModel &model, const KinematicState &state, const SurfaceProperties &surface) const override;
    std::vector<float> variant(
        std::span<const float> d, double scale, const SurfaceProperties &surface, std::mt19937 &rng) const override;
};

/// The default descriptor, "shape-distributions", 63 values in seven components (docs/matching.md):
///   size (5)           the principal extents, longest first, the cube root of the volume and the
///                      square root of the area, in units of 0.1 m: the only part that carries scale;
///   proportions (4)    the middle and shortest extents over the longest, the volume over its
///                      extents' box, and sphericity (36 pi V^2)^(1/3) / A;
///   d2 (16)            distances of random surface point pairs over the extents' diagonal;
///   angle (8)          angles between the pairs' surface normals, unsigned (0 to 90 degrees), so a
///                      mesh's winding does not matter;
///   distance-angle (24) the two together, 6 distance bins by 4 angle bins;
///   surface (3)        friction, soft (0 or 1), fragile (0 or 1);
///   articulation (3)   movable joints, of them revolute, of them prismatic.
/// Surface points are drawn by area with fixed seeds, so the histograms do not depend on
/// tessellation; every part is invariant to rotation, translation and mirroring.
class ShapeDistributionsDescriptor : public DescriptorMethod {
public:
    static constexpr int kSamples = 2048;
    static constexpr int kPairs = 16384;
    static constexpr double kLengthUnit = 0.1;

    std::string name() const override { return "shape-distributions"; }
    int dimensions() const override { return 63; }
    std::vector<double> defaultWeights() const override;
    std::vector<DescriptorComponent> components() const override;
    using DescriptorMethod::compute;
    std::vector<float> compute(
        const KinematicModel &model, const KinematicState &state, const SurfaceProperties &surface) const override;
    std::vector<float> variant(
        std::span<const float> d, double scale, const SurfaceProperties &surface, std::mt19937 &rng) const override;
};

/// The registered method of that name; throws std::invalid_argument naming it when there is none.
const DescriptorMethod &descriptorMethod(std::string_view name);

/// Registers a method under its name (replacing one of the same name); the registry keeps it.
void registerDescriptorMethod(std::unique_ptr<DescriptorMethod> method);

/// The names of every registered method, sorted.
std::vector<std::string> descriptorMethods();

/// The method new databases use (shape-distributions).
const DescriptorMethod &defaultDescriptorMethod();

/// The descriptor of an object (geometry and surface) at its neutral configuration by `method`.
std::vector<float> describeObject(
    const GraspObject &object, const DescriptorMethod &method = defaultDescriptorMethod());

/// A point on a surface and the surface's unit normal there (outward for primitives; a mesh
/// triangle's by its winding).
struct SurfacePoint {
    Eigen::Vector3d point;
    Eigen::Vector3d normal;
};

/// `count` points with normals spread uniformly (by area) over the surface of every link's
/// collision geometry (visual where a link has none), in the model's root frame; seeded.
std::vector<SurfacePoint> sampleSurfacePoints(
    const KinematicModel &model, const KinematicState &state, int count, std::uint32_t seed);

/// `count` points spread uniformly over the surface of every link's collision geometry (visual
/// where a link has none), in the model's root frame; seeded, so the same call gives the same
/// points.
std::vector<Eigen::Vector3d> sampleSurface(
    const KinematicModel &model, const KinematicState &state, int count, std::uint32_t seed);

/// The weighted Euclidean distance sqrt(sum w_i (a_i - b_i)^2) of two descriptors of equal size.
double weightedDistance(std::span<const float> a, std::span<const float> b, std::span<const float> weights);

/// The metric of a database: the sum over components of each one's weighted Euclidean distance.
/// The sum stops once it passes `limit` and returns what it has (a value above `limit`): a search
/// that needs only distances below its k-th best skips the rest of a far entry's components.
double componentDistance(std::span<const float> a, std::span<const float> b, std::span<const float> weights,
    std::span<const DescriptorComponent> components, double limit = INFINITY);
/// The same, with each component's distance written to `parts` (one per component; those after
/// the sum passed `limit` are not written).
double componentDistance(std::span<const float> a, std::span<const float> b, std::span<const float> weights,
    std::span<const DescriptorComponent> components, std::span<double> parts, double limit = INFINITY);

/// Each component's share of componentDistance(), in the components' order.
std::vector<double> componentDistances(std::span<const float> a, std::span<const float> b,
    std::span<const float> weights, std::span<const DescriptorComponent> components);

} // namespace gw::model
