#include "body_nodes.h"

#include "model/geometry/mesh.h"
#include "model/kinematics/kinematic_model.h"
#include "model/kinematics/kinematic_state.h"

#include <map>

#include <osg/CullFace>
#include <osg/FrontFace>
#include <osg/Geode>
#include <osg/Geometry>
#include <osg/LineWidth>
#include <osg/Material>
#include <osg/ShapeDrawable>

namespace gw::scene {

static osg::Matrixd toOsg(const Eigen::Isometry3d &pose)
{
    // Eigen stores column-major M; OSG's row-vector matrix is M transposed, stored row-major: same
    // bytes.
    return osg::Matrixd(pose.matrix().data());
}

static osg::ref_ptr<osg::Drawable> meshDrawable(const model::TriangleMesh &mesh)
{
    osg::ref_ptr<osg::Geometry> geometry = new osg::Geometry;
    geometry->setUseDisplayList(false);
    geometry->setUseVertexBufferObjects(true);
    osg::ref_ptr<osg::Vec3Array> vertices = new osg::Vec3Array(mesh.positions.size());
    osg::ref_ptr<osg::Vec3Array> normals = new osg::Vec3Array(mesh.normals.size());
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        (*vertices)[i].set(mesh.positions[i].x(), mesh.positions[i].y(), mesh.positions[i].z());
        (*normals)[i].set(mesh.normals[i].x(), mesh.normals[i].y(), mesh.normals[i].z());
    }
    geometry->setVertexArray(vertices);
    geometry->setNormalArray(normals, osg::Array::BIND_PER_VERTEX);
    osg::ref_ptr<osg::DrawElementsUInt> triangles
        = new osg::DrawElementsUInt(GL_TRIANGLES, mesh.indices.begin(), mesh.indices.end());
    geometry->addPrimitiveSet(triangles);
    return geometry;
}

static osg::ref_ptr<osg::Drawable> shapeDrawable(const model::Geometry &g)
{
    osg::ref_ptr<osg::TessellationHints> hints = new osg::TessellationHints;
    hints->setDetailRatio(1.5f);
    osg::ref_ptr<osg::Shape> shape;
    switch (g.kind) {
    case model::Geometry::Kind::Box:
        shape = new osg::Box(osg::Vec3(), g.boxSize.x(), g.boxSize.y(), g.boxSize.z());
        break;
    case model::Geometry::Kind::Cylinder:
        shape = new osg::Cylinder(osg::Vec3(), g.radius, g.length);
        break;
    case model::Geometry::Kind::Sphere:
        shape = new osg::Sphere(osg::Vec3(), g.radius);
        break;
    case model::Geometry::Kind::Mesh:
        return meshDrawable(*g.mesh);
    }
    osg::ref_ptr<osg::ShapeDrawable> drawable = new osg::ShapeDrawable(shape, hints);
    drawable->setUseDisplayList(false);
    drawable->setUseVertexBufferObjects(true);
    return drawable;
}

static osg::ref_ptr<osg::Material> material(const Eigen::Vector4f &rgba)
{
    osg::ref_ptr<osg::Material> m = new osg::Material;
    const osg::Vec4 c(rgba.x(), rgba.y(), rgba.z(), rgba.w());
    m->setDiffuse(osg::Material::FRONT_AND_BACK, c);
    m->setAmbient(osg::Material::FRONT_AND_BACK, osg::Vec4(c.r() * 0.35f, c.g() * 0.35f, c.b() * 0.35f, c.a()));
    m->setSpecular(osg::Material::FRONT_AND_BACK, osg::Vec4(0.25f, 0.25f, 0.25f, 1.0f));
    m->setShininess(osg::Material::FRONT_AND_BACK, 32.0f);
    return m;
}

BodyNodes::BodyNodes(std::shared_ptr<const model::KinematicModel> model)
    : m_model(std::move(model))
    , m_root(new osg::Group)
{
    m_root->setName(m_model->name);
    // Back faces of a closed, outward mesh are never seen from outside: culling them halves what
    // llvmpipe bins and rasterises. Open or inconsistently wound meshes (scans with holes) keep
    // theirs, lit from both sides.
    std::map<const model::TriangleMesh *, bool> closed;
    osg::ref_ptr<osg::CullFace> cullBack = new osg::CullFace(osg::CullFace::BACK);
    osg::ref_ptr<osg::FrontFace> mirrored = new osg::FrontFace(osg::FrontFace::CLOCKWISE);
    for (const model::Link &link : m_model->links()) {
        osg::ref_ptr<osg::MatrixTransform> linkNode = new osg::MatrixTransform;
        linkNode->setName(link.name);
        for (const model::Geometry &g : link.visuals) {
            osg::ref_ptr<osg::MatrixTransform> placement = new osg::MatrixTransform;
            osg::Matrixd m = toOsg(g.origin);
            bool solid = true; // OSG's boxes, cylinders and spheres are closed and face out
            if (g.kind == model::Geometry::Kind::Mesh) {
                m = osg::Matrixd::scale(g.meshScale.x(), g.meshScale.y(), g.meshScale.z()) * m;
                osg::StateSet *ss = placement->getOrCreateStateSet();
                ss->setMode(GL_NORMALIZE, osg::StateAttribute::ON);
                if (g.meshScale.prod() < 0) // a mirroring scale turns the winding round
                    ss->setAttribute(mirrored);
                auto [it, fresh] = closed.try_emplace(g.mesh.get(), false);
                if (fresh)
                    it->second = model::isClosedOutward(*g.mesh);
                solid = it->second;
            }
            placement->setMatrix(m);
            osg::ref_ptr<osg::Geode> geode = new osg::Geode;
            geode->addDrawable(shapeDrawable(g));
            osg::StateSet *ss = geode->getOrCreateStateSet();
            ss->setAttributeAndModes(material(g.rgba));
            if (solid)
                ss->setAttributeAndModes(cullBack);
            placement->addChild(geode);
            linkNode->addChild(placement);
        }
        m_root->addChild(linkNode);
        m_links.push_back(linkNode);
    }
}

void BodyNodes::update(const model::KinematicState &state)
{
    for (std::size_t i = 0; i < m_links.size() && i < state.linkPoses.size(); ++i)
        m_links[i]->setMatrix(toOsg(state.base * state.linkPoses[i]));
}

int BodyNodes::linkOf(const osg::Node *node) const
{
    for (std::size_t i = 0; i < m_links.size(); ++i)
        if (m_links[i].get() == node)
            return static_cast<int>(i);
    return -1;
}

osg::ref_ptr<osg::Node> makeGroundGrid(double halfExtent, double spacing)
{
    osg::ref_ptr<osg::Geometry> grid = new osg::Geometry;
    osg::ref_ptr<osg::Vec3Array> vertices = new osg::Vec3Array;
    osg::ref_ptr<osg::Vec4Array> colors = new osg::Vec4Array;
    const int n = static_cast<int>(halfExtent / spacing);
    const float h = static_cast<float>(n * spacing);
    for (int i = -n; i <= n; ++i) {
        const float t = static_cast<float>(i * spacing);
        const osg::Vec4 c = (i % 10 == 0) ? osg::Vec4(0.45f, 0.47f, 0.5f, 1) : osg::Vec4(0.62f, 0.64f, 0.67f, 1);
        vertices->push_back({ t, -h, 0 });
        vertices->push_back({ t, h, 0 });
        vertices->push_back({ -h, t, 0 });
        vertices->push_back({ h, t, 0 });
        for (int k = 0; k < 4; ++k)
            colors->push_back(c);
    }
    // World axes: x red, y green, z blue, 10 cm long, drawn over the grid lines.
    const osg::Vec4 axisColors[3] = { { 0.85f, 0.2f, 0.2f, 1 }, { 0.2f, 0.7f, 0.25f, 1 }, { 0.2f, 0.35f, 0.9f, 1 } };
    for (int a = 0; a < 3; ++a) {
        osg::Vec3 tip;
        tip[a] = 0.1f;
        vertices->push_back({ 0, 0, 0.0005f });
        vertices->push_back(tip + osg::Vec3(0, 0, 0.0005f));
        colors->push_back(axisColors[a]);
        colors->push_back(axisColors[a]);
    }
    grid->setVertexArray(vertices);
    grid->setColorArray(colors, osg::Array::BIND_PER_VERTEX);
    grid->addPrimitiveSet(new osg::DrawArrays(GL_LINES, 0, static_cast<int>(vertices->size())));
    grid->setUseDisplayList(false);
    grid->setUseVertexBufferObjects(true);
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->setName("ground grid");
    geode->addDrawable(grid);
    osg::StateSet *ss = geode->getOrCreateStateSet();
    ss->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
    ss->setAttributeAndModes(new osg::LineWidth(1.0f));
    return geode;
}

} // namespace gw::scene
