#include "overlays.h"

#include <osg/BlendFunc>
#include <osg/Depth>
#include <osg/Geode>
#include <osg/Geometry>
#include <osg/LineWidth>
#include <osg/Material>
#include <osg/Point>
#include <osg/ShapeDrawable>

#include <cmath>

namespace gw::scene {

namespace {

osg::Vec3 toOsg(const Eigen::Vector3d &v)
{
    return osg::Vec3(float(v.x()), float(v.y()), float(v.z()));
}

/// Overlays are drawn last and over the scene, so a handle inside a finger stays reachable.
void drawOnTop(osg::StateSet *ss)
{
    ss->setRenderBinDetails(100, "RenderBin");
    ss->setAttributeAndModes(new osg::Depth(osg::Depth::ALWAYS, 0.0, 1.0, false));
}

osg::ref_ptr<osg::Geode> lines(const std::vector<std::pair<osg::Vec3, osg::Vec4>> &ends, float width)
{
    osg::ref_ptr<osg::Geometry> g = new osg::Geometry;
    osg::ref_ptr<osg::Vec3Array> v = new osg::Vec3Array;
    osg::ref_ptr<osg::Vec4Array> c = new osg::Vec4Array;
    for (const auto &[p, colour] : ends) {
        v->push_back(p);
        c->push_back(colour);
    }
    g->setVertexArray(v);
    g->setColorArray(c, osg::Array::BIND_PER_VERTEX);
    g->addPrimitiveSet(new osg::DrawArrays(GL_LINES, 0, int(v->size())));
    g->setUseDisplayList(false);
    g->setUseVertexBufferObjects(true);
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->addDrawable(g);
    osg::StateSet *ss = geode->getOrCreateStateSet();
    ss->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
    ss->setAttributeAndModes(new osg::LineWidth(width));
    return geode;
}

} // namespace

Handles::Handles(std::size_t count, double radius)
    : m_group(new osg::Group)
    , m_radius(radius)
{
    m_group->setName("handles");
    auto sphere = [radius](const osg::Vec4 &colour) {
        osg::ref_ptr<osg::ShapeDrawable> s = new osg::ShapeDrawable(new osg::Sphere(osg::Vec3(), float(radius)));
        s->setColor(colour);
        s->setUseDisplayList(false);
        s->setUseVertexBufferObjects(true);
        osg::ref_ptr<osg::Geode> geode = new osg::Geode;
        geode->addDrawable(s);
        return geode;
    };
    m_normal = sphere(osg::Vec4(1.0f, 0.5f, 0.1f, 0.6f));
    m_bright = sphere(osg::Vec4(1.0f, 0.85f, 0.2f, 0.85f));
    for (std::size_t i = 0; i < count; ++i) {
        m_at.push_back(new osg::MatrixTransform);
        m_at.back()->addChild(m_normal);
        m_group->addChild(m_at.back());
    }
    osg::StateSet *ss = m_group->getOrCreateStateSet();
    drawOnTop(ss);
    ss->setMode(GL_BLEND, osg::StateAttribute::ON);
    // Blend the colour, but keep the framebuffer opaque: Qt composes the viewport's FBO with its
    // alpha.
    ss->setAttributeAndModes(new osg::BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA));
    osg::ref_ptr<osg::Material> m = new osg::Material;
    m->setColorMode(osg::Material::AMBIENT_AND_DIFFUSE);
    ss->setAttributeAndModes(m);
}

void Handles::place(const std::vector<Eigen::Vector3d> &positions, int highlighted)
{
    for (std::size_t i = 0; i < m_at.size() && i < positions.size(); ++i) {
        m_at[i]->setMatrix(osg::Matrixd::translate(positions[i].x(), positions[i].y(), positions[i].z()));
        osg::Geode *look = int(i) == highlighted ? m_bright.get() : m_normal.get();
        if (m_at[i]->getChild(0) != look)
            m_at[i]->setChild(0, look);
    }
}

osg::ref_ptr<osg::Node> makeContacts(
    const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> &contacts, double length)
{
    const osg::Vec4 red(0.9f, 0.1f, 0.1f, 1.0f);
    std::vector<std::pair<osg::Vec3, osg::Vec4>> ends;
    for (const auto &[p, n] : contacts) {
        ends.push_back({ toOsg(p), red });
        ends.push_back({ toOsg(p + length * n.normalized()), red });
    }
    osg::ref_ptr<osg::Geode> geode = lines(ends, 2.0f);
    geode->setName("contacts");
    osg::ref_ptr<osg::Geometry> points = new osg::Geometry;
    osg::ref_ptr<osg::Vec3Array> v = new osg::Vec3Array;
    for (const auto &[p, n] : contacts)
        v->push_back(toOsg(p));
    osg::ref_ptr<osg::Vec4Array> c = new osg::Vec4Array;
    c->push_back(red);
    points->setVertexArray(v);
    points->setColorArray(c, osg::Array::BIND_OVERALL);
    points->addPrimitiveSet(new osg::DrawArrays(GL_POINTS, 0, int(v->size())));
    points->setUseDisplayList(false);
    geode->addDrawable(points);
    geode->getOrCreateStateSet()->setAttributeAndModes(new osg::Point(8.0f));
    drawOnTop(geode->getOrCreateStateSet());
    return geode;
}

osg::ref_ptr<osg::Node> makeFrames(const std::vector<Eigen::Isometry3d> &frames, double length)
{
    const osg::Vec4 colours[3] = { { 0.9f, 0.15f, 0.15f, 1 }, { 0.15f, 0.75f, 0.2f, 1 }, { 0.2f, 0.35f, 0.95f, 1 } };
    std::vector<std::pair<osg::Vec3, osg::Vec4>> ends;
    for (const Eigen::Isometry3d &f : frames)
        for (int a = 0; a < 3; ++a) {
            ends.push_back({ toOsg(f.translation()), colours[a] });
            ends.push_back({ toOsg(f * (length * Eigen::Vector3d::Unit(a))), colours[a] });
        }
    osg::ref_ptr<osg::Geode> geode = lines(ends, 2.5f);
    geode->setName("frames");
    drawOnTop(geode->getOrCreateStateSet());
    return geode;
}

osg::ref_ptr<osg::Node> makeForces(
    const std::vector<ForceArrow> &forces, double metresPerNewton, double friction, double coneHeight)
{
    osg::ref_ptr<osg::Group> group = new osg::Group;
    group->setName("forces");
    // Friction cones: translucent, apex at the contact, opening out of the object (against the
    // normal, which points into it), half-angle atan(mu).
    osg::ref_ptr<osg::Geometry> cones = new osg::Geometry;
    osg::ref_ptr<osg::Vec3Array> v = new osg::Vec3Array;
    osg::ref_ptr<osg::Vec3Array> nrm = new osg::Vec3Array;
    constexpr int kSides = 24;
    for (const ForceArrow &f : forces) {
        const Eigen::Vector3d n = f.normal.normalized();
        const Eigen::Vector3d t1 = n.unitOrthogonal(), t2 = n.cross(t1);
        const Eigen::Vector3d centre = f.point - coneHeight * n;
        const double r = coneHeight * friction;
        for (int i = 0; i < kSides; ++i) {
            const double a0 = 2.0 * 3.14159265358979323846 * i / kSides,
                         a1 = 2.0 * 3.14159265358979323846 * (i + 1) / kSides;
            const Eigen::Vector3d p0 = centre + r * (std::cos(a0) * t1 + std::sin(a0) * t2);
            const Eigen::Vector3d p1 = centre + r * (std::cos(a1) * t1 + std::sin(a1) * t2);
            for (const Eigen::Vector3d &p : { f.point, p0, p1 }) {
                v->push_back(toOsg(p));
                nrm->push_back(toOsg((p - f.point).cross(p1 - p0).normalized()));
            }
        }
    }
    osg::ref_ptr<osg::Vec4Array> c = new osg::Vec4Array;
    c->push_back(osg::Vec4(0.25f, 0.6f, 1.0f, 0.3f));
    cones->setVertexArray(v);
    cones->setNormalArray(nrm, osg::Array::BIND_PER_VERTEX);
    cones->setColorArray(c, osg::Array::BIND_OVERALL);
    cones->addPrimitiveSet(new osg::DrawArrays(GL_TRIANGLES, 0, int(v->size())));
    cones->setUseDisplayList(false);
    osg::ref_ptr<osg::Geode> coneGeode = new osg::Geode;
    coneGeode->setName("friction cones");
    coneGeode->addDrawable(cones);
    osg::StateSet *ss = coneGeode->getOrCreateStateSet();
    ss->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
    ss->setMode(GL_CULL_FACE, osg::StateAttribute::OFF);
    ss->setMode(GL_BLEND, osg::StateAttribute::ON);
    ss->setAttributeAndModes(new osg::BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA));
    drawOnTop(ss); // the cones sit inside the fingertips: show them through
    group->addChild(coneGeode);

    // Forces on the object: a shaft into the contact from outside and a head at the contact.
    const osg::Vec4 green(0.1f, 0.8f, 0.25f, 1.0f);
    std::vector<std::pair<osg::Vec3, osg::Vec4>> ends;
    for (const ForceArrow &f : forces) {
        const Eigen::Vector3d d = f.force * metresPerNewton;
        if (d.norm() < 1e-9)
            continue;
        const Eigen::Vector3d tail = f.point - d, u = d.normalized(), side = u.unitOrthogonal();
        const double head = std::min(0.25 * d.norm(), 0.006);
        ends.push_back({ toOsg(tail), green });
        ends.push_back({ toOsg(f.point), green });
        for (double s : { -1.0, 1.0 }) {
            ends.push_back({ toOsg(f.point), green });
            ends.push_back({ toOsg(f.point - head * u + s * 0.5 * head * side), green });
            ends.push_back({ toOsg(f.point), green });
            ends.push_back({ toOsg(f.point - head * u + s * 0.5 * head * u.cross(side)), green });
        }
    }
    osg::ref_ptr<osg::Geode> arrows = lines(ends, 3.0f);
    arrows->setName("force arrows");
    drawOnTop(arrows->getOrCreateStateSet());
    group->addChild(arrows);
    return group;
}

} // namespace gw::scene
