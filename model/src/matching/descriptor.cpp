#include "model/matching/descriptor.h"

#include "matching/sample_pairs.h"

#include "model/bodies/object.h"
#include "model/kinematics/kinematics.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <numbers>
#include <random>
#include <stdexcept>

namespace gw::model {

namespace {

constexpr double kPi = std::numbers::pi;

/// One piece of surface to sample: a geometry at its pose in the root frame, with its area, and for
/// a mesh the cumulative areas of its triangles.
struct Part {
    const Geometry *g;
    Eigen::Isometry3d pose;
    double area = 0.0;
    std::vector<double> triangleCdf;
};

Eigen::Vector3d meshVertex(const Geometry &g, std::uint32_t index)
{
    return g.mesh->positions[index].cast<double>().cwiseProduct(g.meshScale);
}

Part makePart(const Geometry &g, const Eigen::Isometry3d &pose)
{
    Part p;
    p.g = &g;
    p.pose = pose;
    switch (g.kind) {
    case Geometry::Kind::Box: {
        const Eigen::Vector3d s = g.boxSize;
        p.area = 2 * (s.x() * s.y() + s.y() * s.z() + s.z() * s.x());
        break;
    }
    case Geometry::Kind::Cylinder:
        p.area = 2 * kPi * g.radius * g.length + 2 * kPi * g.radius * g.radius;
        break;
    case Geometry::Kind::Sphere:
        p.area = 4 * kPi * g.radius * g.radius;
        break;
    case Geometry::Kind::Mesh: {
        const auto &idx = g.mesh->indices;
        for (std::size_t t = 0; t + 2 < idx.size(); t += 3) {
            const Eigen::Vector3d a = meshVertex(g, idx[t]), b = meshVertex(g, idx[t + 1]),
                                  c = meshVertex(g, idx[t + 2]);
            p.area += (b - a).cross(c - a).norm() / 2;
            p.triangleCdf.push_back(p.area);
        }
        break;
    }
    }
    return p;
}

/// A uniform point on one part's surface with the surface's normal there (outward for boxes,
/// cylinders and spheres; a mesh triangle's by its winding), in the root frame.
SurfacePoint samplePart(const Part &p, std::mt19937 &rng)
{
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const Geometry &g = *p.g;
    Eigen::Vector3d local = Eigen::Vector3d::Zero(), normal = Eigen::Vector3d::UnitZ();
    switch (g.kind) {
    case Geometry::Kind::Box: {
        const Eigen::Vector3d h = g.boxSize / 2;
        const double faces[3] = { h.y() * h.z(), h.x() * h.z(), h.x() * h.y() }; // normal x, y, z
        double pick = u(rng) * (faces[0] + faces[1] + faces[2]);
        int axis = 0;
        while (axis < 2 && pick > faces[axis])
            pick -= faces[axis++];
        for (int i = 0; i < 3; ++i)
            local[i] = (2 * u(rng) - 1) * h[i];
        const double side = u(rng) < 0.5 ? -1.0 : 1.0;
        local[axis] = side * h[axis];
        normal = side * Eigen::Vector3d::Unit(axis);
        break;
    }
    case Geometry::Kind::Cylinder: {
        const double side = 2 * kPi * g.radius * g.length, cap = kPi * g.radius * g.radius;
        const double angle = 2 * kPi * u(rng);
        if (u(rng) * (side + 2 * cap) < side) {
            local = { g.radius * std::cos(angle), g.radius * std::sin(angle), (u(rng) - 0.5) * g.length };
            normal = { std::cos(angle), std::sin(angle), 0.0 };
        } else {
            const double r = g.radius * std::sqrt(u(rng));
            const double end = u(rng) < 0.5 ? -0.5 : 0.5;
            local = { r * std::cos(angle), r * std::sin(angle), end * g.length };
            normal = { 0.0, 0.0, 2 * end };
        }
        break;
    }
    case Geometry::Kind::Sphere: {
        std::normal_distribution<double> n;
        Eigen::Vector3d d(n(rng), n(rng), n(rng));
        if (d.norm() < 1e-12)
            d = Eigen::Vector3d::UnitZ();
        normal = d.normalized();
        local = g.radius * normal;
        break;
    }
    case Geometry::Kind::Mesh: {
        if (p.triangleCdf.empty())
            break;
        const double pick = u(rng) * p.triangleCdf.back();
        const std::size_t t = std::min<std::size_t>(
            std::lower_bound(p.triangleCdf.begin(), p.triangleCdf.end(), pick) - p.triangleCdf.begin(),
            p.triangleCdf.size() - 1);
        const auto &idx = g.mesh->indices;
        double a = u(rng), b = u(rng);
        if (a + b > 1) {
            a = 1 - a;
            b = 1 - b;
        }
        const Eigen::Vector3d v0 = meshVertex(g, idx[3 * t]), v1 = meshVertex(g, idx[3 * t + 1]),
                              v2 = meshVertex(g, idx[3 * t + 2]);
        local = v0 + a * (v1 - v0) + b * (v2 - v0);
        const Eigen::Vector3d n = (v1 - v0).cross(v2 - v0);
        if (n.norm() > 0)
            normal = n.normalized();
        break;
    }
    }
    return { p.pose * local, (p.pose.linear() * normal).normalized() };
}

} // namespace

std::vector<SurfacePoint> sampleSurfacePoints(
    const KinematicModel &model, const KinematicState &state, int count, std::uint32_t seed)
{
    std::vector<Part> parts;
    for (std::size_t l = 0; l < model.links().size(); ++l) {
        const Link &link = model.links()[l];
        const auto &geometry = link.collisions.empty() ? link.visuals : link.collisions;
        for (const Geometry &g : geometry)
            if (g.kind != Geometry::Kind::Mesh || g.mesh)
                parts.push_back(makePart(g, state.linkPoses[l] * g.origin));
    }
    std::vector<double> cdf;
    double total = 0;
    for (const Part &p : parts)
        cdf.push_back(total += p.area);
    std::vector<SurfacePoint> out;
    if (parts.empty() || total <= 0)
        return out;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.0, total);
    out.reserve(count);
    for (int i = 0; i < count; ++i) {
        const std::size_t k
            = std::min<std::size_t>(std::lower_bound(cdf.begin(), cdf.end(), u(rng)) - cdf.begin(), parts.size() - 1);
        out.push_back(samplePart(parts[k], rng));
    }
    return out;
}

std::vector<Eigen::Vector3d> sampleSurface(
    const KinematicModel &model, const KinematicState &state, int count, std::uint32_t seed)
{
    std::vector<Eigen::Vector3d> out;
    for (const SurfacePoint &p : sampleSurfacePoints(model, state, count, seed))
        out.push_back(p.point);
    return out;
}

std::vector<double> ExtentsD2Descriptor::defaultWeights() const
{
    std::vector<double> w(dimensions(), 4.0);
    w[0] = w[1] = w[2] = 1.0;
    return w;
}

std::vector<DescriptorComponent> ExtentsD2Descriptor::components() const
{
    return { { "extents-d2", 0, dimensions() } };
}

std::vector<float> ExtentsD2Descriptor::compute(
    const KinematicModel &model, const KinematicState &state, const SurfaceProperties &) const
{
    const ShapeMeasures m = measureShape(model, state);
    std::vector<float> d(dimensions(), 0.0f);
    for (int i = 0; i < 3; ++i)
        d[i] = static_cast<float>(m.extents[i] / kLengthUnit);
    const std::vector<Eigen::Vector3d> points = sampleSurface(model, state, kSamples, 1u);
    const double diagonal = m.extents.norm();
    if (points.size() < 2 || diagonal <= 0)
        return d;
    const std::span<const std::uint32_t> pairs = samplePairs(points.size(), kPairs);
    std::vector<int> histogram(kBins, 0);
    for (std::size_t i = 0; i < pairs.size(); i += 2) {
        const double r = (points[pairs[i]] - points[pairs[i + 1]]).norm() / diagonal;
        ++histogram[std::clamp(static_cast<int>(r * kBins), 0, kBins - 1)];
    }
    for (int b = 0; b < kBins; ++b)
        d[3 + b] = static_cast<float>(double(histogram[b]) / kPairs);
    return d;
}

std::vector<float> ExtentsD2Descriptor::variant(
    std::span<const float> d, double scale, const SurfaceProperties &, std::mt19937 &rng) const
{
    std::normal_distribution<double> noise(0.0, 0.003);
    std::vector<float> out(d.begin(), d.end());
    for (int i = 0; i < 3; ++i)
        out[i] = float(out[i] * scale);
    for (std::size_t i = 3; i < out.size(); ++i)
        out[i] = float(std::max(0.0, out[i] + noise(rng)));
    return out;
}

std::span<const std::uint32_t> samplePairs(std::size_t points, int pairs)
{
    static std::mutex mutex;
    static std::map<std::pair<std::size_t, int>, std::vector<std::uint32_t>> made; // never erased: spans stay valid
    std::lock_guard lock(mutex);
    std::vector<std::uint32_t> &p = made[{ points, pairs }];
    if (p.empty() && points > 0) {
        std::mt19937 rng(2u);
        std::uniform_int_distribution<std::size_t> pick(0, points - 1);
        p.resize(std::size_t(pairs) * 2);
        for (std::uint32_t &i : p)
            i = std::uint32_t(pick(rng));
    }
    return p;
}

std::vector<float> DescriptorMethod::compute(const KinematicModel &model, const KinematicState &state) const
{
    return compute(model, state, SurfaceProperties{});
}

namespace {

struct MethodRegistry {
    std::mutex mutex;
    std::map<std::string, std::unique_ptr<DescriptorMethod>, std::less<>> methods;

    MethodRegistry()
    {
        methods["extents-d2"] = std::make_unique<ExtentsD2Descriptor>();
        methods["shape-distributions"] = std::make_unique<ShapeDistributionsDescriptor>();
    }
};

MethodRegistry &methodRegistry()
{
    static MethodRegistry r;
    return r;
}

} // namespace

const DescriptorMethod &defaultDescriptorMethod()
{
    return descriptorMethod("shape-distributions");
}

const DescriptorMethod &descriptorMethod(std::string_view name)
{
    MethodRegistry &r = methodRegistry();
    std::lock_guard lock(r.mutex);
    if (auto it = r.methods.find(name); it != r.methods.end())
        return *it->second;
    std::string known;
    for (const auto &[n, m] : r.methods)
        known += (known.empty() ? "" : ", ") + n;
    throw std::invalid_argument("unknown descriptor '" + std::string(name) + "' (known: " + known + ")");
}

void registerDescriptorMethod(std::unique_ptr<DescriptorMethod> method)
{
    MethodRegistry &r = methodRegistry();
    std::lock_guard lock(r.mutex);
    const std::string name = method->name();
    if (r.methods.count(name))
        throw std::invalid_argument("a descriptor named '" + name + "' is registered already");
    r.methods[name] = std::move(method);
}

std::vector<std::string> descriptorMethods()
{
    MethodRegistry &r = methodRegistry();
    std::lock_guard lock(r.mutex);
    std::vector<std::string> out;
    for (const auto &[n, m] : r.methods)
        out.push_back(n);
    return out;
}

std::vector<float> describeObject(const GraspObject &object, const DescriptorMethod &method)
{
    KinematicState state(*object.model);
    forwardKinematics(*object.model, state, object.model->neutralConfiguration());
    return method.compute(*object.model, state, object.surface);
}

double weightedDistance(std::span<const float> a, std::span<const float> b, std::span<const float> weights)
{
    double sum = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        const double d = double(a[i]) - double(b[i]);
        sum += weights[i] * d * d;
    }
    return std::sqrt(sum);
}

} // namespace gw::model

namespace gw::model {

double componentDistance(std::span<const float> a, std::span<const float> b, std::span<const float> weights,
    std::span<const DescriptorComponent> components, std::span<double> parts, double limit)
{
    // Float sums in four lanes (a component has at most a few dozen values), so the compiler can
    // keep them in registers and pipeline them; the components' square roots add up in double.
    const float *x = a.data(), *y = b.data(), *w = weights.data();
    double total = 0;
    for (std::size_t j = 0; j < components.size(); ++j) {
        const DescriptorComponent &c = components[j];
        float s0 = 0, s1 = 0, s2 = 0, s3 = 0;
        int i = c.offset;
        const int end = c.offset + c.size;
        for (; i + 4 <= end; i += 4) {
            const float d0 = x[i] - y[i], d1 = x[i + 1] - y[i + 1], d2 = x[i + 2] - y[i + 2], d3 = x[i + 3] - y[i + 3];
            s0 += w[i] * d0 * d0;
            s1 += w[i + 1] * d1 * d1;
            s2 += w[i + 2] * d2 * d2;
            s3 += w[i + 3] * d3 * d3;
        }
        for (; i < end; ++i) {
            const float d = x[i] - y[i];
            s0 += w[i] * d * d;
        }
        const double part = std::sqrt((s0 + s1) + (s2 + s3));
        if (!parts.empty())
            parts[j] = part;
        total += part;
        if (total > limit)
            break;
    }
    return total;
}

double componentDistance(std::span<const float> a, std::span<const float> b, std::span<const float> weights,
    std::span<const DescriptorComponent> components, double limit)
{
    return componentDistance(a, b, weights, components, {}, limit);
}

std::vector<double> componentDistances(std::span<const float> a, std::span<const float> b,
    std::span<const float> weights, std::span<const DescriptorComponent> components)
{
    std::vector<double> out(components.size());
    componentDistance(a, b, weights, components, out);
    return out;
}

} // namespace gw::model
