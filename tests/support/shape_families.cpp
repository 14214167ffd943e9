#include "shape_families.h"

#include "model/kinematics/kinematics.h"
#include "model/kinematics/pose.h"

#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace gw::testing {

namespace {

using model::TriangleMesh;
using Profile = std::vector<Eigen::Vector2d>; ///< (r, z) from the bottom of the axis to its top
constexpr double kPi = std::numbers::pi;

/// Points from `a` (left out) to `b` (kept), `steps` of them.
void lineTo(Profile &p, const Eigen::Vector2d &b, int steps)
{
    const Eigen::Vector2d a = p.back();
    for (int i = 1; i <= steps; ++i)
        p.push_back(a + (b - a) * double(i) / steps);
}

/// An arc about `centre` of radius `radius` from angle `from` to `to` (radians from +r toward +z),
/// the first point left out.
void arc(Profile &p, const Eigen::Vector2d &centre, double radius, double from, double to, int steps)
{
    for (int i = 1; i <= steps; ++i) {
        const double t = from + (to - from) * double(i) / steps;
        p.push_back(centre + radius * Eigen::Vector2d(std::cos(t), std::sin(t)));
    }
}

void append(TriangleMesh &to, const TriangleMesh &from)
{
    const auto base = std::uint32_t(to.positions.size());
    to.positions.insert(to.positions.end(), from.positions.begin(), from.positions.end());
    for (std::uint32_t i : from.indices)
        to.indices.push_back(base + i);
}

double signedVolume(const TriangleMesh &m)
{
    double v = 0;
    for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3)
        v += m.positions[m.indices[t]].cast<double>().dot(
                 m.positions[m.indices[t + 1]].cast<double>().cross(m.positions[m.indices[t + 2]].cast<double>()))
            / 6;
    return v;
}

void flip(TriangleMesh &m)
{
    for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3)
        std::swap(m.indices[t + 1], m.indices[t + 2]);
}

/// The surface of revolution of a closed profile (it starts and ends on the axis), faces outward.
TriangleMesh revolve(const Profile &profile, int around)
{
    TriangleMesh m;
    std::vector<std::vector<std::uint32_t>> rings;
    for (const Eigen::Vector2d &p : profile) {
        std::vector<std::uint32_t> ring;
        const int n = p.x() < 1e-9 ? 1 : around;
        for (int i = 0; i < n; ++i) {
            const double u = 2 * kPi * i / around;
            ring.push_back(std::uint32_t(m.positions.size()));
            m.positions.emplace_back(float(p.x() * std::cos(u)), float(p.x() * std::sin(u)), float(p.y()));
        }
        rings.push_back(std::move(ring));
    }
    for (std::size_t j = 0; j + 1 < rings.size(); ++j) {
        const auto &a = rings[j], &b = rings[j + 1];
        for (int i = 0; i < around; ++i) {
            const int k = (i + 1) % around;
            auto at = [&](const std::vector<std::uint32_t> &r, int x) { return r[r.size() == 1 ? 0 : x]; };
            if (a.size() > 1)
                m.indices.insert(m.indices.end(), { at(a, i), at(a, k), at(b, k) });
            if (b.size() > 1)
                m.indices.insert(m.indices.end(), { at(a, i), at(b, k), at(b, i) });
        }
    }
    if (signedVolume(m) < 0)
        flip(m);
    return m;
}

/// A tube of radius `tube` along a half circle of radius `major` in the xz plane about `centre`,
/// from angle -90 to 90 degrees (a mug's handle, its ends in the wall), faces outward.
TriangleMesh handle(const Eigen::Vector3d &centre, double major, double tube, int around, int along)
{
    TriangleMesh m;
    for (int i = 0; i <= along; ++i) {
        const double u = -kPi / 2 + kPi * i / along;
        const Eigen::Vector3d c = centre + major * Eigen::Vector3d(std::cos(u), 0, std::sin(u));
        const Eigen::Vector3d radial(std::cos(u), 0, std::sin(u));
        for (int j = 0; j < around; ++j) {
            const double v = 2 * kPi * j / around;
            const Eigen::Vector3d p = c + tube * (std::cos(v) * radial + std::sin(v) * Eigen::Vector3d::UnitY());
            m.positions.push_back(p.cast<float>());
        }
    }
    for (int i = 0; i < along; ++i)
        for (int j = 0; j < around; ++j) {
            auto at = [&](int a, int b) { return std::uint32_t(a * around + (b % around)); };
            m.indices.insert(m.indices.end(), { at(i, j), at(i + 1, j), at(i + 1, j + 1) });
            m.indices.insert(m.indices.end(), { at(i, j), at(i + 1, j + 1), at(i, j + 1) });
        }
    // Outward: the first triangle's normal points away from the tube's centre line.
    const Eigen::Vector3d a = m.positions[m.indices[0]].cast<double>(), b = m.positions[m.indices[1]].cast<double>(),
                          c = m.positions[m.indices[2]].cast<double>();
    const Eigen::Vector3d line = centre + major * Eigen::Vector3d(0, 0, -1);
    if ((b - a).cross(c - a).dot((a + b + c) / 3 - line) < 0)
        flip(m);
    return m;
}

struct Draw {
    std::mt19937 &rng;
    double spread;
    /// Uniform in [a, b] around its middle, narrowed by the spread.
    double operator()(double a, double b)
    {
        const double mid = (a + b) / 2, half = (b - a) / 2 * spread;
        return std::uniform_real_distribution<double>(mid - half, mid + half)(rng);
    }
};

TriangleMesh familyMesh(const std::string &family, Draw &draw, int around, int steps)
{
    const Eigen::Vector2d axisBottom(0, 0);
    Profile p{ axisBottom };
    if (family == "sphere") {
        const double r = draw(0.02, 0.05);
        p = { { 0, -r } };
        arc(p, { 0, 0 }, r, -kPi / 2, kPi / 2, 2 * steps);
        p.back().x() = 0;
    } else if (family == "cylinder" || family == "pen") {
        const bool pen = family == "pen";
        const double r = pen ? draw(0.004, 0.007) : draw(0.025, 0.045);
        const double h = pen ? draw(0.12, 0.16) : r * draw(3, 5);
        lineTo(p, { r, 0 }, steps);
        lineTo(p, { r, pen ? 0.9 * h : h }, 2 * steps);
        if (pen)
            lineTo(p, { 0.3 * r, h }, steps);
        lineTo(p, { 0, h }, steps);
    } else if (family == "capsule") {
        const double r = draw(0.015, 0.03), l = r * draw(3, 6);
        p = { { 0, -r } };
        arc(p, { 0, 0 }, r, -kPi / 2, 0, steps);
        lineTo(p, { r, l }, 2 * steps);
        arc(p, { 0, l }, r, 0, kPi / 2, steps);
        p.back().x() = 0;
    } else if (family == "cone") {
        const double r = draw(0.03, 0.05), h = r * draw(2, 3.5);
        lineTo(p, { r, 0 }, steps);
        lineTo(p, { 0, h }, 2 * steps);
    } else if (family == "bowl" || family == "mug") {
        const bool mug = family == "mug";
        const double r = mug ? draw(0.035, 0.045) : draw(0.06, 0.09);
        const double h = r * (mug ? draw(2, 2.6) : draw(0.45, 0.7)), t = 0.004;
        if (mug) {
            lineTo(p, { r, 0 }, steps);
            lineTo(p, { r, h }, 2 * steps);
            lineTo(p, { r - t, h }, 1);
            lineTo(p, { r - t, t }, 2 * steps);
            lineTo(p, { 0, t }, steps);
        } else { // an elliptic shell: outer from the bottom to the rim, inner back down
            for (int i = 1; i <= 2 * steps; ++i) {
                const double a = kPi / 2 * i / (2 * steps);
                p.emplace_back(r * std::sin(a), h * (1 - std::cos(a)));
            }
            for (int i = 2 * steps; i >= 0; --i) {
                const double a = kPi / 2 * i / (2 * steps);
                p.emplace_back((r - t) * std::sin(a), t + (h - t) * (1 - std::cos(a)));
            }
        }
        TriangleMesh m = revolve(p, around);
        if (mug)
            append(m, handle({ r, 0, h / 2 }, 0.3 * h, 0.006, std::max(8, around / 3), 2 * steps));
        return m;
    } else if (family == "bottle") {
        const double r = draw(0.03, 0.04), h = r * draw(5, 7);
        lineTo(p, { r, 0 }, steps);
        lineTo(p, { r, 0.6 * h }, 2 * steps);
        lineTo(p, { 0.35 * r, 0.75 * h }, steps);
        lineTo(p, { 0.35 * r, h }, steps);
        lineTo(p, { 0, h }, steps);
    } else if (family == "torus") {
        const double major = draw(0.04, 0.06), tube = major * draw(0.2, 0.35);
        TriangleMesh m;
        for (int i = 0; i < around; ++i)
            for (int j = 0; j < 2 * steps; ++j) {
                const double u = 2 * kPi * i / around, v = 2 * kPi * j / (2 * steps);
                m.positions.emplace_back(float((major + tube * std::cos(v)) * std::cos(u)),
                    float((major + tube * std::cos(v)) * std::sin(u)), float(tube * std::sin(v)));
            }
        const int section = 2 * steps;
        auto at = [&](int i, int j) { return std::uint32_t((i % around) * section + (j % section)); };
        for (int i = 0; i < around; ++i)
            for (int j = 0; j < section; ++j) {
                m.indices.insert(m.indices.end(), { at(i, j), at(i + 1, j), at(i + 1, j + 1) });
                m.indices.insert(m.indices.end(), { at(i, j), at(i + 1, j + 1), at(i, j + 1) });
            }
        if (signedVolume(m) < 0)
            flip(m);
        return m;
    } else if (family == "barbell") {
        const double r = draw(0.02, 0.03), l = draw(0.12, 0.2), bar = r * draw(0.25, 0.35);
        TriangleMesh m;
        for (double z : { 0.0, l }) {
            Profile ball{ { 0, z - r } };
            arc(ball, { 0, z }, r, -kPi / 2, kPi / 2, 2 * steps);
            ball.back().x() = 0;
            append(m, revolve(ball, around));
        }
        Profile rod{ { 0, 0 } };
        lineTo(rod, { bar, 0 }, 1);
        lineTo(rod, { bar, l }, 2 * steps);
        lineTo(rod, { 0, l }, 1);
        append(m, revolve(rod, around));
        return m;
    } else if (family == "box") {
        const double a = draw(0.05, 0.12), b = a * draw(0.5, 0.8), c = a * draw(0.2, 0.45);
        TriangleMesh m;
        // Six faces, each a grid of steps x steps quads.
        for (int axis = 0; axis < 3; ++axis)
            for (double side : { -1.0, 1.0 }) {
                const Eigen::Vector3d half(a / 2, b / 2, c / 2);
                const int u = (axis + 1) % 3, v = (axis + 2) % 3;
                const auto base = std::uint32_t(m.positions.size());
                for (int i = 0; i <= steps; ++i)
                    for (int j = 0; j <= steps; ++j) {
                        Eigen::Vector3d q;
                        q[axis] = side * half[axis];
                        q[u] = half[u] * (2.0 * i / steps - 1);
                        q[v] = half[v] * (2.0 * j / steps - 1);
                        m.positions.push_back(q.cast<float>());
                    }
                auto at = [&](int i, int j) { return base + std::uint32_t(i * (steps + 1) + j); };
                for (int i = 0; i < steps; ++i)
                    for (int j = 0; j < steps; ++j) {
                        std::array<std::uint32_t, 6> t{ at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j),
                            at(i + 1, j + 1), at(i, j + 1) };
                        if (side < 0)
                            std::swap(t[1], t[2]), std::swap(t[4], t[5]);
                        m.indices.insert(m.indices.end(), t.begin(), t.end());
                    }
            }
        return m;
    } else {
        throw std::invalid_argument("unknown shape family '" + family + "'");
    }
    return revolve(p, around);
}

} // namespace

const std::vector<std::string> &shapeFamilies()
{
    static const std::vector<std::string> f{ "sphere", "cylinder", "capsule", "box", "cone", "torus", "mug", "barbell",
        "pen", "bowl", "bottle" };
    return f;
}

model::GraspObject meshObject(std::shared_ptr<const TriangleMesh> mesh, const std::string &name)
{
    auto km = std::make_shared<model::KinematicModel>();
    km->name = name;
    model::Link link;
    link.name = name;
    model::Geometry g;
    g.kind = model::Geometry::Kind::Mesh;
    g.mesh = std::move(mesh);
    g.meshUri = name;
    link.collisions.push_back(g);
    link.visuals.push_back(g);
    km->addLink(std::move(link));
    km->finalize();
    model::GraspObject o;
    o.name = name;
    o.model = km;
    model::KinematicState state(*km);
    model::forwardKinematics(*km, state, km->neutralConfiguration());
    o.measures = model::measureShape(*km, state);
    o.mass.mass = model::kDefaultDensity * o.measures.volume;
    o.mass.centerOfMass = o.measures.centroid;
    o.mass.inertia = model::kDefaultDensity * o.measures.unitInertia;
    o.mass.source = "default density";
    return o;
}

FamilyMember makeMember(const std::string &family, std::mt19937 &rng, const MemberOptions &options)
{
    std::uniform_int_distribution<int> aroundPick(16, 48), stepsPick(4, 12);
    const int around = options.remesh ? aroundPick(rng) : 32, steps = options.remesh ? stepsPick(rng) : 8;
    Draw draw{ rng, options.sizeSpread };
    TriangleMesh m = familyMesh(family, draw, around, steps);
    // Centre it, then noise, mirror, rotate and move.
    Eigen::Vector3f lo = m.positions[0], hi = lo;
    for (const Eigen::Vector3f &p : m.positions) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    const Eigen::Vector3f middle = (lo + hi) / 2;
    const double longest = double((hi - lo).maxCoeff());
    std::normal_distribution<double> noise(0.0, options.noise * longest);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    Eigen::Matrix3d turn = Eigen::Matrix3d::Identity();
    Eigen::Vector3d shift = Eigen::Vector3d::Zero();
    if (options.rotate) {
        Eigen::Quaterniond q(unit(rng), unit(rng), unit(rng), unit(rng));
        turn = q.normalized().toRotationMatrix();
        shift = 0.05 * Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
    }
    const bool mirror = options.mirror && unit(rng) < 0;
    for (Eigen::Vector3f &p : m.positions) {
        Eigen::Vector3d x = (p - middle).cast<double>();
        if (options.noise > 0)
            x += Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
        if (mirror)
            x.x() = -x.x();
        p = (turn * x + shift).cast<float>();
    }
    if (mirror)
        flip(m);
    m.normals.assign(m.positions.size(), Eigen::Vector3f::Zero());
    for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
        const Eigen::Vector3f a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]],
                              c = m.positions[m.indices[t + 2]];
        const Eigen::Vector3f n = (b - a).cross(c - a);
        for (int k = 0; k < 3; ++k)
            m.normals[m.indices[t + k]] += n;
    }
    for (Eigen::Vector3f &n : m.normals)
        n = n.norm() > 0 ? n.normalized() : Eigen::Vector3f::UnitZ();
    auto mesh = std::make_shared<TriangleMesh>(std::move(m));
    return { family, meshObject(mesh, family) };
}

} // namespace gw::testing
