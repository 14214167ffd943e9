#include "scene/scene_view.h"

#include "body_nodes.h"
#include "overlays.h"

#include "model/kinematics/kinematic_model.h"
#include "model/kinematics/kinematic_state.h"

#include <osg/ComputeBoundsVisitor>
#include <osg/FrameBufferObject>
#include <osg/Light>
#include <osg/LightModel>
#include <osg/LightSource>
#include <osgGA/OrbitManipulator>
#include <osgUtil/IntersectionVisitor>
#include <osgUtil/LineSegmentIntersector>
#include <osgViewer/Viewer>

#include <cmath>
#include <map>
#include <stdexcept>

namespace gw::scene {

struct SceneView::Private {
    osg::ref_ptr<osgViewer::Viewer> viewer;
    osg::ref_ptr<osgViewer::GraphicsWindowEmbedded> window;
    osg::ref_ptr<osgGA::OrbitManipulator> manipulator;
    osg::ref_ptr<osg::Group> root;
    osg::ref_ptr<osg::Group> bodies;      // hands and objects
    osg::ref_ptr<osg::Group> environment; // tables, walls, ...
    osg::ref_ptr<osg::MatrixTransform> grid;
    osg::ref_ptr<osg::Group> overlays;
    osg::ref_ptr<osg::Node> handles, contacts, frames, forces;
    std::unique_ptr<Handles> handleSpheres; // its node is `handles`
    std::vector<Eigen::Vector3d> handlePositions;
    double handleRadius = 0.01;

    void replaceOverlay(osg::ref_ptr<osg::Node> &slot, osg::ref_ptr<osg::Node> node)
    {
        if (slot)
            overlays->removeChild(slot);
        slot = std::move(node);
        if (slot)
            overlays->addChild(slot);
    }
    /// Window coordinates (origin top left) of a world point, and its depth in [0, 1].
    osg::Vec3d project(const Eigen::Vector3d &p) const
    {
        const osg::Camera *camera = viewer->getCamera();
        const osg::Matrixd m
            = camera->getViewMatrix() * camera->getProjectionMatrix() * camera->getViewport()->computeWindowMatrix();
        const osg::Vec3d w = osg::Vec3d(p.x(), p.y(), p.z()) * m;
        return { w.x(), height - w.y(), w.z() };
    }
    std::map<int, std::unique_ptr<BodyNodes>> bodyNodes;
    int nextId = 1;
    int width = 640;
    int height = 480;

    osgGA::EventQueue *events() { return window->getEventQueue(); }
    osg::Group *groupFor(const BodyNodes &nodes)
    {
        return nodes.root()->getNumParents() > 0 ? nodes.root()->getParent(0) : bodies.get();
    }
    /// Puts the grid at the floor: the lowest point of everything shown, or z = 0 when that is
    /// empty.
    void placeGrid()
    {
        osg::ComputeBoundsVisitor bounds;
        bodies->accept(bounds);
        environment->accept(bounds);
        const osg::BoundingBox &box = bounds.getBoundingBox();
        const double floor = box.valid() ? std::min<double>(0.0, box.zMin()) : 0.0;
        grid->setMatrix(osg::Matrixd::translate(0, 0, floor));
    }
    BodyNodes &body(int id)
    {
        auto it = bodyNodes.find(id);
        if (it == bodyNodes.end())
            throw std::invalid_argument("SceneView: no body with id " + std::to_string(id));
        return *it->second;
    }
};

static osg::ref_ptr<osg::LightSource> makeSkyLight()
{
    // A second, world-fixed light from above and in front, so that the tops of things read as lit
    // wherever the camera is (the viewer's own headlight is light 0).
    osg::ref_ptr<osg::Light> light = new osg::Light(1);
    light->setPosition(osg::Vec4(0.4f, -0.6f, 1.0f, 0.0f));
    light->setDiffuse(osg::Vec4(0.45f, 0.45f, 0.43f, 1.0f));
    light->setSpecular(osg::Vec4(0.2f, 0.2f, 0.2f, 1.0f));
    light->setAmbient(osg::Vec4(0.1f, 0.1f, 0.1f, 1.0f));
    osg::ref_ptr<osg::LightSource> source = new osg::LightSource;
    source->setLight(light);
    return source;
}

SceneView::SceneView()
    : d(std::make_unique<Private>())
{
    d->viewer = new osgViewer::Viewer;
    // OSG pins a single-threaded viewer's thread to the first core. That thread is the GUI's: every
    // thread started from it afterwards (Mesa's llvmpipe rasterisers, the refinement worker) would
    // inherit the pin, and llvmpipe counts one core and rasterises alone at half the frame rate.
    d->viewer->setUseConfigureAffinity(false);
    d->viewer->setThreadingModel(osgViewer::ViewerBase::SingleThreaded);
    d->viewer->setKeyEventSetsDone(0);
    d->viewer->setQuitEventSetsDone(false);
    d->window = d->viewer->setUpViewerAsEmbeddedInWindow(0, 0, d->width, d->height);
    d->events()->getCurrentEventState()->setMouseYOrientation(osgGA::GUIEventAdapter::Y_INCREASING_DOWNWARDS);

    osg::Camera *camera = d->viewer->getCamera();
    camera->setClearColor(osg::Vec4(0.83f, 0.86f, 0.89f, 1.0f));
    camera->setProjectionMatrixAsPerspective(35.0, double(d->width) / d->height, 0.01, 100.0);
    camera->setNearFarRatio(0.0005);
    // The caller binds the framebuffer object to draw into (a QOpenGLWidget's, or the headless
    // renderer's): draw into its colour attachment, not a window buffer that an FBO does not have.
    camera->setDrawBuffer(GL_COLOR_ATTACHMENT0_EXT);
    camera->setReadBuffer(GL_COLOR_ATTACHMENT0_EXT);
    d->viewer->setLightingMode(osg::View::HEADLIGHT);
    if (osg::Light *head = d->viewer->getLight()) {
        head->setDiffuse(osg::Vec4(0.6f, 0.6f, 0.6f, 1.0f));
        head->setAmbient(osg::Vec4(0.3f, 0.3f, 0.32f, 1.0f));
    }

    d->root = new osg::Group;
    d->bodies = new osg::Group;
    d->environment = new osg::Group;
    d->grid = new osg::MatrixTransform;
    d->grid->addChild(makeGroundGrid(0.5, 0.05));
    osg::ref_ptr<osg::LightSource> sky = makeSkyLight();
    d->root->addChild(sky);
    d->root->addChild(d->grid);
    d->root->addChild(d->bodies);
    d->root->addChild(d->environment);
    d->overlays = new osg::Group;
    d->overlays->setName("overlays");
    d->root->addChild(d->overlays);
    osg::StateSet *ss = d->root->getOrCreateStateSet();
    ss->setMode(GL_LIGHT1, osg::StateAttribute::ON);
    ss->setMode(GL_DEPTH_TEST, osg::StateAttribute::ON);
    osg::ref_ptr<osg::LightModel> lightModel = new osg::LightModel;
    lightModel->setTwoSided(true); // meshes that are not closed show their back faces, lit
    ss->setAttributeAndModes(lightModel);
    d->viewer->setSceneData(d->root);

    d->manipulator = new osgGA::OrbitManipulator;
    d->manipulator->setAllowThrow(false);
    d->manipulator->setVerticalAxisFixed(true);
    d->manipulator->setWheelZoomFactor(0.1);
    d->viewer->setCameraManipulator(d->manipulator, false);
    d->viewer->realize();
    viewAll();
}

SceneView::~SceneView() = default;

int SceneView::addBody(
    std::shared_ptr<const model::KinematicModel> model, const model::KinematicState &state, Role role)
{
    auto nodes = std::make_unique<BodyNodes>(std::move(model));
    nodes->update(state);
    (role == Role::Environment ? d->environment : d->bodies)->addChild(nodes->root());
    d->placeGrid();
    const int id = d->nextId++;
    d->bodyNodes.emplace(id, std::move(nodes));
    return id;
}

void SceneView::updateBody(int id, const model::KinematicState &state)
{
    d->body(id).update(state);
}

Eigen::Isometry3d SceneView::linkPose(int id, int link) const
{
    // OSG's row-major matrix of row vectors holds the same bytes as Eigen's column-major one.
    Eigen::Isometry3d pose;
    pose.matrix() = Eigen::Map<const Eigen::Matrix4d>(d->body(id).linkMatrix(link).ptr());
    return pose;
}

void SceneView::removeBody(int id)
{
    BodyNodes &nodes = d->body(id);
    d->groupFor(nodes)->removeChild(nodes.root());
    d->bodyNodes.erase(id);
    d->placeGrid();
}

void SceneView::clearBodies()
{
    d->bodies->removeChildren(0, d->bodies->getNumChildren());
    d->environment->removeChildren(0, d->environment->getNumChildren());
    d->bodyNodes.clear();
    d->placeGrid();
}

int SceneView::bodyCount() const
{
    return static_cast<int>(d->bodyNodes.size());
}

void SceneView::setGridVisible(bool visible)
{
    d->grid->setNodeMask(visible ? ~0u : 0u);
}

bool SceneView::isGridVisible() const
{
    return d->grid->getNodeMask() != 0u;
}

void SceneView::setHandles(const std::vector<Eigen::Vector3d> &positions, double radius, int highlighted)
{
    d->handlePositions = positions;
    d->handleRadius = radius;
    if (positions.empty()) {
        d->handleSpheres.reset();
        d->replaceOverlay(d->handles, nullptr);
        return;
    }
    if (!d->handleSpheres || d->handleSpheres->count() != positions.size() || d->handleSpheres->radius() != radius) {
        d->handleSpheres = std::make_unique<Handles>(positions.size(), radius);
        d->replaceOverlay(d->handles, d->handleSpheres->node());
    }
    d->handleSpheres->place(positions, highlighted);
}

int SceneView::handleAt(double x, double y) const
{
    int best = -1;
    double bestDepth = 2.0;
    const osg::Camera *camera = d->viewer->getCamera();
    const osg::Vec3d eye = osg::Vec3d(0, 0, 0) * camera->getInverseViewMatrix();
    for (std::size_t i = 0; i < d->handlePositions.size(); ++i) {
        const Eigen::Vector3d &p = d->handlePositions[i];
        const osg::Vec3d centre = d->project(p);
        // the handle's radius in pixels: project a point one radius off, across the view
        const osg::Vec3d toEye = eye - osg::Vec3d(p.x(), p.y(), p.z());
        osg::Vec3d side = toEye ^ osg::Vec3d(0, 0, 1);
        if (side.length2() < 1e-12)
            side = osg::Vec3d(1, 0, 0);
        side.normalize();
        const Eigen::Vector3d edge = p + d->handleRadius * Eigen::Vector3d(side.x(), side.y(), side.z());
        const double pixels = std::max(6.0, (d->project(edge) - centre).length() + 3.0);
        if (std::hypot(centre.x() - x, centre.y() - y) <= pixels && centre.z() < bestDepth) {
            best = static_cast<int>(i);
            bestDepth = centre.z();
        }
    }
    return best;
}

SceneView::Pick SceneView::pick(double x, double y) const
{
    Pick result;
    osg::ref_ptr<osgUtil::LineSegmentIntersector> hits
        = new osgUtil::LineSegmentIntersector(osgUtil::Intersector::WINDOW, x, d->height - y);
    osgUtil::IntersectionVisitor visitor(hits.get());
    d->viewer->getCamera()->accept(visitor);
    for (const auto &hit : hits->getIntersections()) {
        // The node path runs root -> bodies group -> body -> link transform -> ...
        for (std::size_t i = 0; i + 1 < hit.nodePath.size(); ++i) {
            for (const auto &[id, nodes] : d->bodyNodes) {
                if (hit.nodePath[i] != nodes->root())
                    continue;
                const int link = nodes->linkOf(hit.nodePath[i + 1]);
                if (link < 0)
                    continue;
                const osg::Vec3d p = hit.getWorldIntersectPoint();
                return { id, link, { p.x(), p.y(), p.z() } };
            }
        }
    }
    return result;
}

Eigen::Vector3d SceneView::projectToWindow(const Eigen::Vector3d &world) const
{
    const osg::Vec3d w = d->project(world);
    return { w.x(), w.y(), w.z() };
}

Eigen::Vector3d SceneView::pointOnViewPlane(double x, double y, const Eigen::Vector3d &anchor) const
{
    const osg::Camera *camera = d->viewer->getCamera();
    const osg::Matrixd toWindow
        = camera->getViewMatrix() * camera->getProjectionMatrix() * camera->getViewport()->computeWindowMatrix();
    const osg::Matrixd fromWindow = osg::Matrixd::inverse(toWindow);
    const double depth = d->project(anchor).z();
    const osg::Vec3d p = osg::Vec3d(x, d->height - y, depth) * fromWindow;
    return { p.x(), p.y(), p.z() };
}

void SceneView::setForces(
    const std::vector<ForceArrow> &forces, double metresPerNewton, double friction, double coneHeight)
{
    d->replaceOverlay(d->forces, forces.empty() ? nullptr : makeForces(forces, metresPerNewton, friction, coneHeight));
}

void SceneView::setContacts(
    const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> &contacts, double normalLength)
{
    d->replaceOverlay(d->contacts, contacts.empty() ? nullptr : makeContacts(contacts, normalLength));
}

void SceneView::setFrames(const std::vector<Eigen::Isometry3d> &frames, double length)
{
    d->replaceOverlay(d->frames, frames.empty() ? nullptr : makeFrames(frames, length));
}

void SceneView::resize(int width, int height)
{
    if (width <= 0 || height <= 0 || (width == d->width && height == d->height))
        return;
    d->width = width;
    d->height = height;
    d->window->resized(0, 0, width, height);
    d->events()->windowResize(0, 0, width, height);
    osg::Camera *camera = d->viewer->getCamera();
    camera->setViewport(0, 0, width, height);
    double fovy, aspect, zNear, zFar;
    camera->getProjectionMatrixAsPerspective(fovy, aspect, zNear, zFar);
    camera->setProjectionMatrixAsPerspective(fovy, double(width) / height, zNear, zFar);
}

int SceneView::width() const
{
    return d->width;
}
int SceneView::height() const
{
    return d->height;
}

void SceneView::render(unsigned fbo)
{
    // A framebuffer object draws into its colour attachment; the window's own framebuffer (0) into
    // its back buffer.
    osg::Camera *camera = d->viewer->getCamera();
    const GLenum buffer = fbo != 0 ? GL_COLOR_ATTACHMENT0_EXT : GL_BACK;
    if (camera->getDrawBuffer() != buffer) {
        camera->setDrawBuffer(buffer);
        camera->setReadBuffer(buffer);
    }
    d->window->setDefaultFboId(fbo);
    d->viewer->frame();
}

void SceneView::viewAll(NamedView view)
{
    osg::ComputeBoundsVisitor bounds;
    d->bodies->accept(bounds);
    if (!bounds.getBoundingBox().valid())
        d->environment->accept(bounds);
    osg::BoundingSphere sphere(bounds.getBoundingBox());
    if (!sphere.valid() || sphere.radius() <= 0)
        sphere = osg::BoundingSphere(osg::Vec3(0, 0, 0), 0.3f);

    osg::Vec3d direction, up(0, 0, 1);
    switch (view) {
    case NamedView::Front:
        direction = { 1, 0, 0 };
        break;
    case NamedView::Back:
        direction = { -1, 0, 0 };
        break;
    case NamedView::Left:
        direction = { 0, 1, 0 };
        break;
    case NamedView::Right:
        direction = { 0, -1, 0 };
        break;
    case NamedView::Top:
        direction = { 0, 0, 1 };
        up = { 1, 0, 0 };
        break;
    case NamedView::Iso:
        direction = { 0.75, -1.0, 0.65 };
        break;
    }
    direction.normalize();
    double fovy = 35.0, aspect = 1.0, zNear = 0.01, zFar = 100.0;
    d->viewer->getCamera()->getProjectionMatrixAsPerspective(fovy, aspect, zNear, zFar);
    const double halfFov = osg::DegreesToRadians(std::min(fovy, fovy * aspect)) / 2.0;
    const double distance = 1.1 * sphere.radius() / std::sin(halfFov);
    const osg::Vec3d center = sphere.center();
    const osg::Vec3d eye = center + direction * distance;
    lookAt({ eye.x(), eye.y(), eye.z() }, { center.x(), center.y(), center.z() }, { up.x(), up.y(), up.z() });
}

void SceneView::lookAt(const Eigen::Vector3d &eye, const Eigen::Vector3d &center, const Eigen::Vector3d &up)
{
    const osg::Vec3d e(eye.x(), eye.y(), eye.z()), c(center.x(), center.y(), center.z()), u(up.x(), up.y(), up.z());
    d->manipulator->setHomePosition(e, c, u);
    d->manipulator->setTransformation(e, c, u);
}

void SceneView::cameraLookAt(Eigen::Vector3d &eye, Eigen::Vector3d &center, Eigen::Vector3d &up) const
{
    osg::Vec3d e, c, u;
    d->manipulator->getTransformation(e, c, u);
    eye = { e.x(), e.y(), e.z() };
    center = { c.x(), c.y(), c.z() };
    up = { u.x(), u.y(), u.z() };
}

static int osgButton(SceneView::Button b)
{
    switch (b) {
    case SceneView::Button::Left:
        return 1;
    case SceneView::Button::Middle:
        return 2;
    case SceneView::Button::Right:
        return 3;
    }
    return 1;
}

void SceneView::mousePress(double x, double y, Button button)
{
    d->events()->mouseButtonPress(float(x), float(y), osgButton(button));
}

void SceneView::mouseMove(double x, double y)
{
    d->events()->mouseMotion(float(x), float(y));
}

void SceneView::mouseRelease(double x, double y, Button button)
{
    d->events()->mouseButtonRelease(float(x), float(y), osgButton(button));
}

void SceneView::wheel(double steps)
{
    // Wheel forward (positive steps) zooms in, as in every CAD program; OSG's SCROLL_UP zooms out.
    d->events()->mouseScroll(steps > 0 ? osgGA::GUIEventAdapter::SCROLL_DOWN : osgGA::GUIEventAdapter::SCROLL_UP);
}

} // namespace gw::scene
