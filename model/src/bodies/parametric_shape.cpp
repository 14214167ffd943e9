#include "model/bodies/parametric_shape.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace gw::model {

namespace {

constexpr std::string_view kNames[] = { "sphere", "cylinder", "box", "capsule", "torus" };

Geometry primitive(Geometry::Kind kind, const Eigen::Isometry3d &origin)
{
    Geometry g;
    g.kind = kind;
    g.origin = origin;
    return g;
}

std::shared_ptr<const TriangleMesh> torusMesh(double major, double tube)
{
    constexpr int around = 32, section = 16;
    auto mesh = std::make_shared<TriangleMesh>();
    const double pi = std::numbers::pi;
    for (int i = 0; i < around; ++i)
        for (int j = 0; j < section; ++j) {
            const double u = 2 * pi * i / around, v = 2 * pi * j / section;
            const Eigen::Vector3f n(
                float(std::cos(v) * std::cos(u)), float(std::cos(v) * std::sin(u)), float(std::sin(v)));
            mesh->positions.emplace_back(float((major + tube * std::cos(v)) * std::cos(u)),
                float((major + tube * std::cos(v)) * std::sin(u)), float(tube * std::sin(v)));
            mesh->normals.push_back(n);
        }
    auto at = [](int i, int j) { return std::uint32_t((i % around) * section + (j % section)); };
    for (int i = 0; i < around; ++i)
        for (int j = 0; j < section; ++j) {
            mesh->indices.insert(mesh->indices.end(), { at(i, j), at(i + 1, j), at(i + 1, j + 1) });
            mesh->indices.insert(mesh->indices.end(), { at(i, j), at(i + 1, j + 1), at(i, j + 1) });
        }
    return mesh;
}

} // namespace

std::string_view shapeKindName(ParametricShape::Kind kind)
{
    return kNames[static_cast<int>(kind)];
}

std::optional<ParametricShape::Kind> shapeKindFromName(std::string_view name)
{
    for (int i = 0; i < 5; ++i)
        if (kNames[i] == name)
            return static_cast<ParametricShape::Kind>(i);
    return std::nullopt;
}

int shapeSizeCount(ParametricShape::Kind kind)
{
    switch (kind) {
    case ParametricShape::Kind::Sphere:
        return 1;
    case ParametricShape::Kind::Box:
        return 3;
    default:
        return 2;
    }
}

std::shared_ptr<const KinematicModel> shapeModel(const ParametricShape &shape, const std::string &name)
{
    const int expected = shapeSizeCount(shape.kind);
    if (int(shape.size.size()) != expected)
        throw std::invalid_argument(std::string(shapeKindName(shape.kind)) + " sizes: expected "
            + std::to_string(expected) + ", got " + std::to_string(shape.size.size()));
    for (double s : shape.size)
        if (!(s > 0) || !std::isfinite(s))
            throw std::invalid_argument(std::string(shapeKindName(shape.kind)) + ": sizes must be positive metres");
    std::vector<Geometry> parts;
    const Eigen::Isometry3d &p = shape.pose;
    const std::vector<double> &s = shape.size;
    switch (shape.kind) {
    case ParametricShape::Kind::Sphere:
        parts.push_back(primitive(Geometry::Kind::Sphere, p));
        parts.back().radius = s[0];
        break;
    case ParametricShape::Kind::Cylinder:
        parts.push_back(primitive(Geometry::Kind::Cylinder, p));
        parts.back().radius = s[0];
        parts.back().length = s[1];
        break;
    case ParametricShape::Kind::Box:
        parts.push_back(primitive(Geometry::Kind::Box, p));
        parts.back().boxSize = { s[0], s[1], s[2] };
        break;
    case ParametricShape::Kind::Capsule:
        parts.push_back(primitive(Geometry::Kind::Cylinder, p));
        parts.back().radius = s[0];
        parts.back().length = s[1];
        for (double end : { -0.5, 0.5 }) {
            parts.push_back(primitive(Geometry::Kind::Sphere, p * Eigen::Translation3d(0, 0, end * s[1])));
            parts.back().radius = s[0];
        }
        break;
    case ParametricShape::Kind::Torus:
        if (s[1] >= s[0])
            throw std::invalid_argument("torus: the tube radius must be smaller than the major radius");
        parts.push_back(primitive(Geometry::Kind::Mesh, p));
        parts.back().mesh = torusMesh(s[0], s[1]);
        parts.back().meshUri = "torus";
        break;
    }
    auto model = std::make_shared<KinematicModel>();
    model->name = name;
    Link link;
    link.name = name;
    link.collisions = parts;
    link.visuals = std::move(parts);
    model->addLink(std::move(link));
    model->finalize();
    return model;
}

} // namespace gw::model
