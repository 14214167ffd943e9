#include "model/bodies/object.h"

#include "model/bodies/world.h"
#include "model/core/errors.h"
#include "model/kinematics/kinematics.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <numbers>

namespace gw::model {

namespace fs = std::filesystem;

namespace {

/// Volume integrals of one part in the root frame: volume, first moment, second moment (covariance
/// about the root origin, sum of V x x^T), and area.
struct Integrals {
    double volume = 0.0, area = 0.0;
    Eigen::Vector3d first = Eigen::Vector3d::Zero();
    Eigen::Matrix3d second = Eigen::Matrix3d::Zero();

    void add(const Integrals &o)
    {
        volume += o.volume;
        area += o.area;
        first += o.first;
        second += o.second;
    }
};

/// A part with its centroid at `pose`'s origin and covariance `local` about it in its own frame.
Integrals placed(double volume, double area, const Eigen::Matrix3d &local, const Eigen::Isometry3d &pose)
{
    Integrals out;
    out.volume = volume;
    out.area = area;
    const Eigen::Vector3d c = pose.translation();
    out.first = volume * c;
    out.second = pose.linear() * local * pose.linear().transpose() + volume * c * c.transpose();
    return out;
}

Integrals meshIntegrals(const TriangleMesh &mesh, const Eigen::Vector3d &scale, const Eigen::Isometry3d &pose)
{
    Integrals out;
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        Eigen::Vector3d p[3];
        for (int k = 0; k < 3; ++k)
            p[k] = pose * mesh.positions[mesh.indices[t + k]].cast<double>().cwiseProduct(scale);
        const double v = p[0].dot(p[1].cross(p[2])) / 6.0; // signed tetrahedron with the origin
        const Eigen::Vector3d sum = p[0] + p[1] + p[2];
        out.volume += v;
        out.first += v * sum / 4.0;
        out.second += v / 20.0
            * (p[0] * p[0].transpose() + p[1] * p[1].transpose() + p[2] * p[2].transpose() + sum * sum.transpose());
        out.area += (p[1] - p[0]).cross(p[2] - p[0]).norm() / 2.0;
    }
    if (out.volume < 0) { // inward-facing triangles: the same solid
        out.volume = -out.volume;
        out.first = -out.first;
        out.second = -out.second;
    }
    return out;
}

Integrals geometryIntegrals(const Geometry &g, const Eigen::Isometry3d &pose)
{
    constexpr double pi = std::numbers::pi;
    switch (g.kind) {
    case Geometry::Kind::Box: {
        const Eigen::Vector3d s = g.boxSize;
        const double v = s.prod();
        return placed(v, 2 * (s.x() * s.y() + s.y() * s.z() + s.z() * s.x()),
            Eigen::Vector3d(s.x() * s.x(), s.y() * s.y(), s.z() * s.z()).asDiagonal() * (v / 12.0), pose);
    }
    case Geometry::Kind::Cylinder: {
        const double r = g.radius, l = g.length, v = pi * r * r * l;
        return placed(v, 2 * pi * r * l + 2 * pi * r * r,
            Eigen::Vector3d(r * r / 4, r * r / 4, l * l / 12).asDiagonal() * v, pose);
    }
    case Geometry::Kind::Sphere: {
        const double r = g.radius, v = 4.0 / 3.0 * pi * r * r * r;
        return placed(v, 4 * pi * r * r, Eigen::Matrix3d::Identity() * (v * r * r / 5.0), pose);
    }
    case Geometry::Kind::Mesh:
        return meshIntegrals(*g.mesh, g.meshScale, pose);
    }
    return {};
}

/// The interval of a geometry (root frame) along each of three directions, the columns of `dirs`:
/// {min, max} of x . d. A mesh's vertices are read once for all three.
std::pair<Eigen::Vector3d, Eigen::Vector3d> intervals(
    const Geometry &g, const Eigen::Isometry3d &pose, const Eigen::Matrix3d &dirs)
{
    const Eigen::Vector3d centre = dirs.transpose() * pose.translation();
    const Eigen::Matrix3d local = pose.linear().transpose() * dirs; // the directions in the geometry's frame
    Eigen::Vector3d half = Eigen::Vector3d::Zero();                 // a primitive's half-width along each
    switch (g.kind) {
    case Geometry::Kind::Box:
        for (int i = 0; i < 3; ++i)
            half[i] = (g.boxSize / 2).dot(local.col(i).cwiseAbs());
        break;
    case Geometry::Kind::Cylinder:
        for (int i = 0; i < 3; ++i)
            half[i] = g.length / 2 * std::abs(local(2, i)) + g.radius * std::hypot(local(0, i), local(1, i));
        break;
    case Geometry::Kind::Sphere:
        half.setConstant(g.radius);
        break;
    case Geometry::Kind::Mesh: {
        // d . (R (s p) + t) = (diag(s) R^T d) . p + d . t
        const Eigen::Matrix3d w = g.meshScale.asDiagonal() * local;
        Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
        for (const Eigen::Vector3f &p : g.mesh->positions) {
            const Eigen::Vector3d x = w.transpose() * p.cast<double>();
            lo = lo.cwiseMin(x);
            hi = hi.cwiseMax(x);
        }
        return { lo + centre, hi + centre };
    }
    }
    return { centre - half, centre + half };
}

} // namespace

ShapeMeasures measureShape(const KinematicModel &model, const KinematicState &state)
{
    std::vector<std::pair<const Geometry *, Eigen::Isometry3d>> parts;
    for (std::size_t l = 0; l < model.links().size(); ++l) {
        const Link &link = model.links()[l];
        for (const Geometry &g : link.collisions.empty() ? link.visuals : link.collisions)
            parts.emplace_back(&g, state.linkPoses[l] * g.origin);
    }
    ShapeMeasures m;
    Integrals total;
    for (const auto &[g, pose] : parts)
        total.add(geometryIntegrals(*g, pose));
    if (parts.empty() || total.volume <= 0)
        return m;
    m.volume = total.volume;
    m.area = total.area;
    m.centroid = total.first / total.volume;
    const Eigen::Matrix3d covariance = total.second - total.volume * m.centroid * m.centroid.transpose();
    m.unitInertia = covariance.trace() * Eigen::Matrix3d::Identity() - covariance;

    // The interval of every part together along each of three directions.
    auto extentsAlong = [&](const Eigen::Matrix3d &dirs) {
        Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
        Eigen::Vector3d hi = -lo;
        for (const auto &[g, pose] : parts) {
            const auto [partLo, partHi] = intervals(*g, pose, dirs);
            lo = lo.cwiseMin(partLo);
            hi = hi.cwiseMax(partHi);
        }
        return std::pair{ lo, hi };
    };
    const auto [lo, hi] = extentsAlong(Eigen::Matrix3d::Identity());
    m.bounds = Eigen::AlignedBox3d(lo, hi);

    // Principal axes: eigenvectors of the volume's covariance, ordered by the extent along them.
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance);
    Eigen::Matrix3d directions;
    for (int i = 0; i < 3; ++i) {
        Eigen::Vector3d a = eigen.eigenvectors().col(i);
        // A stable sign: the largest component positive.
        Eigen::Index big;
        a.cwiseAbs().maxCoeff(&big);
        if (a[big] < 0)
            a = -a;
        directions.col(i) = a;
    }
    const auto [axisLo, axisHi] = extentsAlong(directions);
    std::array<std::pair<double, Eigen::Vector3d>, 3> axes;
    for (int i = 0; i < 3; ++i)
        axes[i] = { axisHi[i] - axisLo[i], directions.col(i) };
    std::stable_sort(axes.begin(), axes.end(), [](const auto &a, const auto &b) { return a.first > b.first + 1e-12; });
    for (int i = 0; i < 3; ++i) {
        m.extents[i] = axes[i].first;
        m.principalAxes.col(i) = axes[i].second;
    }
    if (m.principalAxes.determinant() < 0)
        m.principalAxes.col(2) = -m.principalAxes.col(2);
    return m;
}

bool isGenericObjectName(std::string_view name)
{
    std::string n(name);
    std::transform(n.begin(), n.end(), n.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    for (const char *extension : { ".urdf", ".obj", ".stl", ".dae", ".ply", ".gwobject.xml", ".xml" })
        if (n.size() > std::string_view(extension).size() && n.ends_with(extension))
            n.resize(n.size() - std::string_view(extension).size());
    static constexpr std::array<std::string_view, 22> kGeneric{ "textured", "textured_modified", "textured_simple",
        "textured_simple_reoriented", "nontextured", "model", "models", "mesh", "meshes", "collision",
        "collision_vhacd", "visual", "google_16k", "google_64k", "google_512k", "poisson", "tsdf", "object", "base",
        "urdf", "obj", "" };
    return std::find(kGeneric.begin(), kGeneric.end(), n) != kGeneric.end();
}

std::string meaningfulObjectName(const std::string &name, const std::filesystem::path &file)
{
    if (!isGenericObjectName(name))
        return name;
    const std::filesystem::path absolute = std::filesystem::absolute(file).lexically_normal();
    for (std::filesystem::path dir = absolute.parent_path(); !dir.empty() && dir != dir.parent_path();
         dir = dir.parent_path())
        if (!isGenericObjectName(dir.filename().string()))
            return dir.filename().string();
    return name;
}

GraspObject withMass(GraspObject object, double mass)
{
    if (!(mass > 0) || !std::isfinite(mass))
        throw std::invalid_argument("the mass of '" + object.name + "' must be a positive number of kilograms");
    if (object.mass.mass > 0)
        object.mass.inertia *= mass / object.mass.mass;
    object.mass.mass = mass;
    object.mass.source = "given";
    return object;
}

} // namespace gw::model
