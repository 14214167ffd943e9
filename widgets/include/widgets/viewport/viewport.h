#pragma once

#include <Eigen/Core>

#include <QPointF>
#include <QSurfaceFormat>
#include <QWidget>

class QWindow;

#include <vector>

#include <memory>

namespace gw::scene {
class SceneView;
class OffscreenRenderer;
} // namespace gw::scene

namespace gw::widgets {

/// The 3D view: a SceneView drawn either by a QOpenGLWidget (on screen) or by the scene library's
/// headless renderer into an image that this widget paints (offscreen, where Qt has no OpenGL). The
/// rest of the application cannot tell the two apart. Left drag orbits, middle drag pans, right
/// drag and the wheel zoom.
class Viewport : public QWidget {
    Q_OBJECT

public:
    enum class Backend {
        Auto,         ///< OpenGL widget when the platform has OpenGL, headless otherwise
        OpenGLWidget, ///< QOpenGLWidget with a compatibility-profile context
        OpenGLWindow, ///< a native OpenGL window in a window container: no composition step
        Headless      ///< EGL surfaceless context, image painted by a plain widget
    };

    explicit Viewport(Backend backend = Backend::Auto, QWidget *parent = nullptr);
    ~Viewport() override;

    /// The OpenGL format the on-screen backend needs (a compatibility profile: OSG 3.6 in Debian is
    /// a GL2 fixed-function build). Set it as the default before the QApplication is created.
    static QSurfaceFormat requiredSurfaceFormat();

    scene::SceneView &view();
    Backend backend() const { return m_backend; }
    /// Why the view cannot draw ("" when it can): no headless context here, for example.
    QString renderError() const { return m_renderError; }

    /// Draws the current view at the widget's size and returns it.
    QImage renderImage();
    /// The native window that takes mouse input with the OpenGLWindow backend, nullptr otherwise.
    QWindow *nativeWindow() const;
    /// Frames rendered since construction.
    int frameCount() const { return m_frames; }

    /// Shows draggable handles at world positions; a left press on one drags it instead of the camera.
    void setHandles(const std::vector<Eigen::Vector3d> &positions, double radius);

public slots:
    /// Schedules a redraw (after the scene changed).
    void redraw();

signals:
    void frameRendered();
    /// A handle is being dragged: pressed at pixel `press`, now at `pixel` (widget coordinates).
    /// Every move of one drag carries the same non-zero `mergeKey`.
    void handleDragged(int index, QPointF press, QPointF pixel, Qt::KeyboardModifiers modifiers, int mergeKey);
    void handleReleased(int index);
    /// A left click that did not drag (pixel in surface coordinates times the device pixel ratio).
    void clicked(QPointF pixel);

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    friend class GlSurface;
    friend class GlWindowSurface;
    /// Mouse and wheel input in surface pixels: handles, then the camera. True when it was used.
    bool handleInput(QEvent *event, qreal ratio);
    friend class ImageSurface;
    void noteFrame();
    /// Draws one frame of `width` x `height` pixels into `fbo` with the current context (both GL surfaces).
    void drawFrame(int width, int height, unsigned fbo);

    Backend m_backend;
    QString m_renderError;
    QWidget *m_surface = nullptr;
    class GlWindowSurface *m_glWindow = nullptr;          ///< OpenGLWindow backend only
    std::unique_ptr<scene::OffscreenRenderer> m_renderer; // headless only; outlives m_view
    std::unique_ptr<scene::SceneView> m_view;
    int m_frames = 0;
    int m_dragHandle = -1;
    int m_dragSerial = 0;
    QPointF m_dragPress;
    QPointF m_leftPress{ -1e9, -1e9 };
};

} // namespace gw::widgets
