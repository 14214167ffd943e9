#include "overlays.h"

#include <osg/BlendFunc>
#include <osg/Depth>
#include <osg/Geode>
#include <osg/Geometry>
#include <osg/LineWidth>
#include <osg/Material>
#include <osg/Point>
#include <osg/ShapeDrawable>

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

osg::ref_ptr<osg::Node> makeHandles(const std::vector<Eigen::Vector3d> &positions, double radius, int highlighted)
{
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->setName("handles");
    for (std::size_t i = 0; i < positions.size(); ++i) {
        osg::ref_ptr<osg::ShapeDrawable> s = new osg::ShapeDrawable(new osg::Sphere(toOsg(positions[i]), float(radius)));
        s->setColor(int(i) == highlighted ? osg::Vec4(1.0f, 0.85f, 0.2f, 0.85f) : osg::Vec4(1.0f, 0.5f, 0.1f, 0.6f));
        s->setUseDisplayList(false);
        geode->addDrawable(s);
    }
    osg::StateSet *ss = geode->getOrCreateStateSet();
    drawOnTop(ss);
    ss->setMode(GL_BLEND, osg::StateAttribute::ON);
    // Blend the colour, but keep the framebuffer opaque: Qt composes the viewport's FBO with its alpha.
    ss->setAttributeAndModes(new osg::BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA));
    osg::ref_ptr<osg::Material> m = new osg::Material;
    m->setColorMode(osg::Material::AMBIENT_AND_DIFFUSE);
    ss->setAttributeAndModes(m);
    return geode;
}

osg::ref_ptr<osg::Node> makeContacts(const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> &contacts,
                                     double length)
{
    const osg::Vec4 red(0.9f, 0.1f, 0.1f, 1.0f);
    std::vector<std::pair<osg::Vec3, osg::Vec4>> ends;
    for (const auto &[p, n] : contacts) {
        ends.push_back({toOsg(p), red});
        ends.push_back({toOsg(p + length * n.normalized()), red});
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
    const osg::Vec4 colours[3] = {{0.9f, 0.15f, 0.15f, 1}, {0.15f, 0.75f, 0.2f, 1}, {0.2f, 0.35f, 0.95f, 1}};
    std::vector<std::pair<osg::Vec3, osg::Vec4>> ends;
    for (const Eigen::Isometry3d &f : frames)
        for (int a = 0; a < 3; ++a) {
            ends.push_back({toOsg(f.translation()), colours[a]});
            ends.push_back({toOsg(f * (length * Eigen::Vector3d::Unit(a))), colours[a]});
        }
    osg::ref_ptr<osg::Geode> geode = lines(ends, 2.5f);
    geode->setName("frames");
    drawOnTop(geode->getOrCreateStateSet());
    return geode;
}

} // namespace gw::scene
