// The "shape-distributions" descriptor: size, proportions, three shape distributions of surface
// point pairs (Osada's D2, the angle between normals, and distance against angle), surface
// properties and articulation. docs/matching.md gives the metric and the weights.
#include "model/matching/descriptor.h"

#include "matching/sample_pairs.h"

#include "model/bodies/object.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <random>

namespace gw::model {

namespace {

constexpr int kSize = 5, kProportions = 4, kD2 = 16, kAngle = 8, kDistanceBins = 6, kAngleBins = 4, kSurface = 3,
              kArticulation = 3;
constexpr int kDistanceAngle = kDistanceBins * kAngleBins;

int bin(double fraction, int bins)
{
    return std::clamp(static_cast<int>(fraction * bins), 0, bins - 1);
}

void writeSurface(float *key, const SurfaceProperties &surface)
{
    key[0] = float(surface.friction);
    key[1] = surface.soft ? 1.0f : 0.0f;
    key[2] = surface.fragile ? 1.0f : 0.0f;
}

} // namespace

std::vector<DescriptorComponent> ShapeDistributionsDescriptor::components() const
{
    std::vector<DescriptorComponent> c;
    int offset = 0;
    auto add = [&](const char *name, int size) {
        c.push_back({ name, offset, size });
        offset += size;
    };
    add("size", kSize);
    add("proportions", kProportions);
    add("d2", kD2);
    add("angle", kAngle);
    add("distance-angle", kDistanceAngle);
    add("surface", kSurface);
    add("articulation", kArticulation);
    return c;
}

std::vector<double> ShapeDistributionsDescriptor::defaultWeights() const
{
    // Per value; a component's distance is sqrt(sum w (a - b)^2), so a component whose values all
    // weigh w counts sqrt(w) times its Euclidean distance.
    const double perComponent[] = {
        0.25, // size: 0.1 m of difference counts 0.5
        4.0,  // proportions: a ratio off by 0.1 counts 0.2
        16.0, // d2: histograms off by 0.05 in two bins count 0.28
        16.0, // angle
        16.0, // distance-angle
        1.0,  // surface: friction off by 0.2 counts 0.2; soft against rigid 1
        1.0,  // articulation: a joint more counts 1
    };
    std::vector<double> w;
    const auto c = components();
    for (std::size_t i = 0; i < c.size(); ++i)
        w.insert(w.end(), std::size_t(c[i].size), perComponent[i]);
    return w;
}

std::vector<float> ShapeDistributionsDescriptor::compute(
    const KinematicModel &model, const KinematicState &state, const SurfaceProperties &surface) const
{
    std::vector<float> d(dimensions(), 0.0f);
    const ShapeMeasures m = measureShape(model, state);
    const Eigen::Vector3d e = m.extents;
    float *size = d.data(), *proportions = size + kSize, *d2 = proportions + kProportions, *angle = d2 + kD2,
          *distanceAngle = angle + kAngle, *surfaceKey = distanceAngle + kDistanceAngle,
          *articulation = surfaceKey + kSurface;
    for (int i = 0; i < 3; ++i)
        size[i] = float(e[i] / kLengthUnit);
    size[3] = float(std::cbrt(std::max(0.0, m.volume)) / kLengthUnit);
    size[4] = float(std::sqrt(std::max(0.0, m.area)) / kLengthUnit);
    if (e[0] > 0) {
        proportions[0] = float(e[1] / e[0]);
        proportions[1] = float(e[2] / e[0]);
    }
    if (const double box = e.prod(); box > 0)
        proportions[2] = float(std::clamp(m.volume / box, 0.0, 1.0));
    if (m.area > 0)
        proportions[3] = float(std::clamp(std::cbrt(36 * std::numbers::pi * m.volume * m.volume) / m.area, 0.0, 1.0));

    writeSurface(surfaceKey, surface);

    for (const Joint &j : model.joints()) {
        const bool revolute = j.type == JointType::Revolute || j.type == JointType::Continuous;
        const bool prismatic = j.type == JointType::Prismatic;
        if (j.type == JointType::Fixed || j.mimic)
            continue;
        articulation[0] += 1;
        articulation[1] += revolute ? 1 : 0;
        articulation[2] += prismatic ? 1 : 0;
    }

    const std::vector<SurfacePoint> points = sampleSurfacePoints(model, state, kSamples, 1u);
    const double diagonal = e.norm();
    if (points.size() < 2 || diagonal <= 0)
        return d;
    const std::span<const std::uint32_t> pairs = samplePairs(points.size(), kPairs);
    // The angle between the normals, unsigned (0 for parallel or opposite normals, 90 degrees for
    // perpendicular ones), binned by its cosine against the bins' edges: bin k of 8 holds the
    // angles from k to k + 1 times 11.25 degrees. Of 4, bin k is bin 2k or 2k + 1 of 8.
    static const auto edges = [] {
        std::array<double, kAngle> e{};
        for (int k = 0; k < kAngle; ++k)
            e[std::size_t(k)] = std::cos((k + 1) * (std::numbers::pi / 2) / kAngle);
        return e;
    }();
    // Counted, then shared out: n / kPairs is what adding 1 / kPairs n times gives in float (both
    // are exact), without the additions' chain through memory.
    std::array<int, kD2 + kAngle + kDistanceAngle> counts{};
    int *d2Count = counts.data(), *angleCount = d2Count + kD2, *distanceAngleCount = angleCount + kAngle;
    for (std::size_t i = 0; i < pairs.size(); i += 2) {
        const SurfacePoint &a = points[pairs[i]], &b = points[pairs[i + 1]];
        const double r = (a.point - b.point).norm() / diagonal;
        const double c = std::min(1.0, std::abs(a.normal.dot(b.normal)));
        int turn = 0;
        while (turn < kAngle - 1 && c <= edges[std::size_t(turn)])
            ++turn;
        ++d2Count[bin(r, kD2)];
        ++angleCount[turn];
        ++distanceAngleCount[bin(r, kDistanceBins) * kAngleBins + turn / (kAngle / kAngleBins)];
    }
    for (std::size_t i = 0; i < counts.size(); ++i)
        d2[i] = float(counts[i]) / float(kPairs);
    return d;
}

std::vector<float> ShapeDistributionsDescriptor::variant(
    std::span<const float> d, double scale, const SurfaceProperties &surface, std::mt19937 &rng) const
{
    std::normal_distribution<double> noise(0.0, 0.003);
    std::vector<float> out(d.begin(), d.end());
    for (int i = 0; i < kSize; ++i)
        out[i] = float(out[i] * scale);
    for (int i = kSize + kProportions; i < kSize + kProportions + kD2 + kAngle + kDistanceAngle; ++i)
        out[i] = float(std::max(0.0, out[i] + noise(rng)));
    writeSurface(out.data() + kSize + kProportions + kD2 + kAngle + kDistanceAngle, surface);
    return out;
}

} // namespace gw::model
