// Carrying a stored grasp to a new object: principal frames, scaling, contact projection and
// interpolation between the grasps of near matches.
#include "model/grasp/grasp_transfer.h"

#include "model/grasp/grasp_algorithm.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace gw::model {

namespace {

/// The nearest surface point to p (the surface is a few thousand points: a scan is fast enough).
const SurfacePoint *nearest(std::span<const SurfacePoint> surface, const Eigen::Vector3d &p)
{
    const SurfacePoint *best = nullptr;
    double bestDistance = INFINITY;
    for (const SurfacePoint &s : surface)
        if (const double d = (s.point - p).squaredNorm(); d < bestDistance) {
            bestDistance = d;
            best = &s;
        }
    return best;
}

/// Mean distance of the contacts from the surface, metres, with a centimetre for each contact
/// whose normal is across the surface's (unsigned, so a mesh's winding does not matter).
double fitOf(const Grasp &g, std::span<const SurfacePoint> surface)
{
    if (g.contacts.empty() || surface.empty())
        return 0.0;
    double sum = 0;
    for (const GraspContact &c : g.contacts) {
        const SurfacePoint *s = nearest(surface, c.point);
        sum += (s->point - c.point).norm() + 0.01 * (1.0 - std::abs(s->normal.dot(c.normal)));
    }
    return sum / double(g.contacts.size());
}

double contactSpan(const Grasp &g)
{
    double span = 0;
    for (std::size_t i = 0; i < g.contacts.size(); ++i)
        for (std::size_t j = i + 1; j < g.contacts.size(); ++j)
            span = std::max(span, (g.contacts[i].point - g.contacts[j].point).norm());
    return span;
}

double rotationAngle(const Eigen::Matrix3d &a, const Eigen::Matrix3d &b)
{
    return Eigen::AngleAxisd(a.transpose() * b).angle();
}

/// One source carried in its best frame; `reference` (when given) breaks near ties toward the
/// wrist orientation of the grasp it will be interpolated with.
struct Carried {
    Grasp grasp;
    std::string frame;
    double fit = 0.0;
    Eigen::Vector3d scale;
};

Carried carryBest(const TransferSource &source, const TransferTarget &target, const TransferOptions &options,
    const Eigen::Isometry3d *reference)
{
    const GraspAlgorithm &algorithm = graspAlgorithm(source.grasp.algorithm);
    Eigen::Vector3d scale = algorithm.scale(source.grasp, source.measures, target.measures);
    // The contacts' span does not depend on the frame: shrink once to what the hand opens.
    const double span
        = contactSpan(carryGrasp(source.grasp, source.measures, target.measures, target.measures.principalAxes, scale));
    if (span > options.aperture)
        scale *= options.aperture / span;
    Carried best;
    double bestScore = INFINITY;
    // Only contacts that were measured on the stored object (a refined grasp's) say where the
    // surface is; a template's are open fingertips, so it keeps the frame as it is (the first).
    const bool measured = source.grasp.quality.has_value();
    for (const PrincipalFrame &f : principalFrames(target.measures)) {
        Grasp g = carryGrasp(source.grasp, source.measures, target.measures, f.axes, scale);
        const double fit = fitOf(g, target.surface);
        const double score
            = (measured ? fit : 0.0) + (reference ? 0.01 * rotationAngle(reference->linear(), g.wrist.linear()) : 0.0);
        // A later frame must fit better by a millimetre: near ties keep the frame nearest the
        // stored one's orientation.
        if (score < bestScore - 0.001) {
            bestScore = score;
            best = { std::move(g), f.label, fit, scale };
        }
    }
    return best;
}

} // namespace

std::vector<PrincipalFrame> principalFrames(const ShapeMeasures &to)
{
    static constexpr std::array<std::array<int, 3>, 6> kPermutations{ { { 0, 1, 2 }, { 1, 0, 2 }, { 0, 2, 1 },
        { 2, 1, 0 }, { 1, 2, 0 }, { 2, 0, 1 } } };
    const char *axisName = "xyz";
    auto near = [&](int i, int j) {
        const double a = to.extents[i], b = to.extents[j];
        return i == j || std::abs(a - b) <= 0.1 * std::max(a, b);
    };
    std::vector<PrincipalFrame> out;
    for (const auto &perm : kPermutations) {
        if (!near(0, perm[0]) || !near(1, perm[1]) || !near(2, perm[2]))
            continue;
        for (int signs = 0; signs < 8; ++signs) {
            Eigen::Matrix3d p = Eigen::Matrix3d::Zero();
            for (int i = 0; i < 3; ++i)
                p(perm[i], i) = (signs >> i & 1) ? -1.0 : 1.0;
            if (p.determinant() < 0)
                continue;
            std::string label;
            for (int i = 0; i < 3; ++i)
                label += std::string(i ? " " : "") + axisName[perm[i]] + ((signs >> i & 1) ? "-" : "+");
            out.push_back({ to.principalAxes * p, label });
        }
    }
    return out;
}

Grasp carryGrasp(Grasp g, const ShapeMeasures &from, const ShapeMeasures &to, const Eigen::Matrix3d &toAxes,
    const Eigen::Vector3d &scale)
{
    const Eigen::Matrix3d turn = toAxes * from.principalAxes.transpose();
    const Eigen::Matrix3d stretch = toAxes * scale.asDiagonal() * from.principalAxes.transpose();
    auto point
        = [&](const Eigen::Vector3d &p) -> Eigen::Vector3d { return to.centroid + stretch * (p - from.centroid); };
    auto pose = [&](Eigen::Isometry3d &x) {
        x.translation() = point(x.translation());
        x.linear() = turn * x.linear();
    };
    pose(g.wrist);
    for (GraspWaypoint &w : g.path)
        pose(w.wrist);
    for (GraspContact &c : g.contacts) {
        c.point = point(c.point);
        c.normal = (turn * c.normal).normalized();
        if (c.appliedForce)
            c.appliedForce = turn * *c.appliedForce;
    }
    g.quality.reset(); // measured on the other object
    g.validation.reset();
    g.provenance.method = "retrieved";
    return g;
}

void projectContacts(Grasp &grasp, std::span<const SurfacePoint> surface, const Eigen::Vector3d &centroid)
{
    if (surface.empty())
        return;
    for (GraspContact &c : grasp.contacts) {
        const SurfacePoint *s = nearest(surface, c.point);
        c.point = s->point;
        Eigen::Vector3d inward = -s->normal;
        if (inward.dot(centroid - s->point) < 0 && inward.dot(c.normal) < 0)
            inward = -inward; // a mesh wound inside out
        c.normal = inward;
    }
}

Grasp interpolateGrasps(const Grasp &a, const Grasp &b, double t)
{
    auto pose = [t](const Eigen::Isometry3d &x, const Eigen::Isometry3d &y) {
        Eigen::Isometry3d r = Eigen::Isometry3d::Identity();
        r.translation() = (1 - t) * x.translation() + t * y.translation();
        r.linear() = Eigen::Quaterniond(x.linear()).slerp(t, Eigen::Quaterniond(y.linear())).toRotationMatrix();
        return r;
    };
    auto joints = [t](const JointValues &x, const JointValues &y) {
        JointValues r = x;
        for (const auto &[name, v] : y) {
            auto it = r.find(name);
            r[name] = it == r.end() ? v : (1 - t) * it->second + t * v;
        }
        return r;
    };
    Grasp g = t < 0.5 ? a : b;
    g.wrist = pose(a.wrist, b.wrist);
    g.joints = joints(a.joints, b.joints);
    bool samePath = a.path.size() == b.path.size();
    for (std::size_t i = 0; samePath && i < a.path.size(); ++i)
        samePath = a.path[i].phase == b.path[i].phase;
    if (samePath)
        for (std::size_t i = 0; i < g.path.size(); ++i) {
            g.path[i].time = (1 - t) * a.path[i].time + t * b.path[i].time;
            g.path[i].joints = joints(a.path[i].joints, b.path[i].joints);
            g.path[i].wrist = pose(a.path[i].wrist, b.path[i].wrist);
        }
    return g;
}

TransferResult transferGrasp(
    std::span<const TransferSource> sources, const TransferTarget &target, const TransferOptions &options)
{
    if (sources.empty())
        throw std::invalid_argument("no grasp to transfer");
    const TransferSource &first = sources.front();
    Carried base = carryBest(first, target, options, nullptr);
    TransferResult r;
    r.entries.push_back(first.entry);
    r.frame = base.frame;
    r.scale = base.scale;
    std::vector<double> weights{ 1.0 / std::max(first.distance, 1e-9) };
    Grasp grasp = std::move(base.grasp);
    double total = weights[0];
    for (std::size_t i = 1; i < sources.size(); ++i) {
        const TransferSource &s = sources[i];
        if (first.distance <= 0 || s.distance > options.interpolateWithin * first.distance)
            break;
        if (s.grasp.type != first.grasp.type || s.grasp.hand != first.grasp.hand)
            continue;
        Carried other = carryBest(s, target, options, &grasp.wrist);
        const double w = 1.0 / std::max(s.distance, 1e-9);
        grasp = interpolateGrasps(grasp, other.grasp, w / (total + w));
        total += w;
        weights.push_back(w);
        r.entries.push_back(s.entry);
    }
    for (double w : weights)
        r.weights.push_back(w / total);
    projectContacts(grasp, target.surface, target.measures.centroid);
    r.fit = base.fit;
    char note[200];
    std::snprintf(note, sizeof note, "from '%s' at distance %.3f%s, frame %s, fit %.1f mm", first.entry.c_str(),
        first.distance, r.entries.size() > 1 ? (" with " + std::to_string(r.entries.size() - 1) + " more").c_str() : "",
        r.frame.c_str(), base.fit * 1000.0);
    grasp.provenance.method = "retrieved";
    grasp.provenance.note = note;
    r.grasp = std::move(grasp);
    return r;
}

} // namespace gw::model
