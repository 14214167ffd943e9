#pragma once

#include <Eigen/Geometry>

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace gw::model {
class KinematicModel;
struct KinematicState;
} // namespace gw::model

namespace gw::scene {

/// A contact force for the view: where it acts, the contact's normal into the object and the force
/// on the object (newtons), world frame.
struct ForceArrow {
    Eigen::Vector3d point = Eigen::Vector3d::Zero();
    Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
    Eigen::Vector3d force = Eigen::Vector3d::Zero();
};

/// What a scene view shows and how it is looked at: bodies (hand, objects, environment) drawn from
/// their kinematic models, a ground grid, lights and an orbiting camera. It renders with whatever
/// OpenGL context is current into the framebuffer object it is given, so the same view serves an
/// on-screen widget and a headless renderer. One view belongs to one GL context for its whole life.
class SceneView {
public:
    enum class Button { Left, Middle, Right };
    enum class NamedView { Front, Back, Left, Right, Top, Iso };
    /// What a body is to the view: viewAll() frames hands and objects, and the environment only
    /// when there is nothing else.
    enum class Role { Hand, Object, Environment };

    SceneView();
    ~SceneView();
    SceneView(const SceneView &) = delete;
    SceneView &operator=(const SceneView &) = delete;

    /// Adds a body posed by `state` (link poses in its root frame, state.base in the world);
    /// returns its id.
    int addBody(std::shared_ptr<const model::KinematicModel> model, const model::KinematicState &state,
        Role role = Role::Object);
    /// Moves the links of a body to a new state of the same model.
    void updateBody(int id, const model::KinematicState &state);
    void removeBody(int id);
    /// Where link `link` of body `id` is drawn, world frame: what updateBody last set.
    Eigen::Isometry3d linkPose(int id, int link) const;
    void clearBodies();
    int bodyCount() const;

    /// The ground grid lies under everything shown, at the lowest point of the bodies' bounds.
    void setGridVisible(bool visible);
    bool isGridVisible() const;

    /// Draggable spheres at world positions (fingertip handles, the wrist handle), drawn over the
    /// scene; `highlighted` (-1: none) stands out.
    void setHandles(const std::vector<Eigen::Vector3d> &positions, double radius, int highlighted = -1);
    /// The handle under pixel (x, y) (origin top left), -1 when there is none.
    int handleAt(double x, double y) const;
    /// What is under pixel (x, y): the body's id (-1 for nothing) and the link's index in its model.
    struct Pick {
        int body = -1;
        int link = -1;
        Eigen::Vector3d point = Eigen::Vector3d::Zero(); ///< world frame
    };
    Pick pick(double x, double y) const;

    /// Window coordinates (x, y from the top left, in pixels) and depth (0 near, 1 far) of a world point.
    Eigen::Vector3d projectToWindow(const Eigen::Vector3d &world) const;
    /// Where the view ray through pixel (x, y) meets the plane through `anchor` facing the camera:
    /// how a dragged handle follows the mouse.
    Eigen::Vector3d pointOnViewPlane(double x, double y, const Eigen::Vector3d &anchor) const;
    /// Contacts as points with their normals, `normalLength` metres long.
    void setContacts(const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> &contacts, double normalLength);
    /// Contact forces as green arrows over translucent blue friction cones (half-angle atan(mu),
    /// `coneHeight` metres); an empty list removes them.
    void setForces(const std::vector<ForceArrow> &forces, double metresPerNewton, double friction, double coneHeight);
    /// Coordinate frames (world, palm, object, ...) as red, green and blue axes.
    void setFrames(const std::vector<Eigen::Isometry3d> &frames, double length);

    /// Sets the size of the area drawn into, in pixels.
    void resize(int width, int height);
    int width() const;
    int height() const;
    /// Draws one frame into framebuffer object `fbo` (0: the context's default framebuffer).
    void render(unsigned fbo);

    /// Places the camera so every body is in view, looking from `view`.
    void viewAll(NamedView view = NamedView::Iso);
    /// Places the camera at `eye` looking at `center`, `up` up (world frame, metres).
    void lookAt(const Eigen::Vector3d &eye, const Eigen::Vector3d &center, const Eigen::Vector3d &up);
    /// The camera's eye, centre and up vector in the world frame (metres).
    void cameraLookAt(Eigen::Vector3d &eye, Eigen::Vector3d &center, Eigen::Vector3d &up) const;

    // Mouse input in pixels, origin at the top left. Left drag orbits, middle drag pans, right drag
    // and the wheel zoom.
    void mousePress(double x, double y, Button button);
    void mouseMove(double x, double y);
    void mouseRelease(double x, double y, Button button);
    void wheel(double steps);

private:
    struct Private;
    std::unique_ptr<Private> d;
};

} // namespace gw::scene
