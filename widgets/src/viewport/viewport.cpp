#include "widgets/viewport/viewport.h"

#include "viewport/gl_surface.h"
#include "viewport/gl_window_surface.h"
#include "viewport/image_surface.h"

#include "scene/offscreen_renderer.h"
#include "scene/scene_view.h"

#include <QGuiApplication>
#include <QMouseEvent>
#include <QOpenGLWidget>
#include <QVBoxLayout>
#include <QWheelEvent>

namespace gw::widgets {

static Viewport::Backend resolve(Viewport::Backend requested)
{
    if (requested != Viewport::Backend::Auto)
        return requested;
    // Qt's offscreen platform (and minimal, vnc, ...) has no OpenGL: draw headless there.
    const QString platform = QGuiApplication::platformName();
    // On X a native GL window: it skips the composition of a QOpenGLWidget's framebuffer object into
    // the top-level window, about 50 against 36 fps with software GL (tests/benchmarks/bench_viewport).
    if (platform == "xcb")
        return Viewport::Backend::OpenGLWindow;
    return (platform == "wayland" || platform.startsWith("eglfs")) ? Viewport::Backend::OpenGLWidget
                                                                   : Viewport::Backend::Headless;
}

Viewport::Viewport(Backend backend, QWidget *parent)
    : QWidget(parent)
    , m_backend(resolve(backend))
{
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    if (m_backend == Backend::Headless) {
        std::string error;
        m_renderer = scene::OffscreenRenderer::create(&error);
        if (!m_renderer)
            m_renderError = QString::fromStdString(error);
        m_surface = new ImageSurface(this);
    } else if (m_backend == Backend::OpenGLWindow) {
        m_glWindow = new GlWindowSurface(this);
        m_surface = QWidget::createWindowContainer(m_glWindow, this);
    } else {
        m_surface = new GlSurface(this);
    }
    m_view = std::make_unique<scene::SceneView>();
    m_surface->setObjectName("ViewportSurface");
    m_surface->setMouseTracking(false);
    m_surface->installEventFilter(this);
    m_surface->setFocusPolicy(Qt::StrongFocus);
    layout->addWidget(m_surface);
    setMinimumSize(160, 120);
}

Viewport::~Viewport()
{
    // OpenGL objects of the scene belong to the context that drew them: release them with it
    // current.
    if (m_glWindow) {
        if (m_glWindow->hasContext() && m_glWindow->makeCurrent()) {
            m_view.reset();
            m_glWindow->doneCurrent();
        }
        // The native window sends events to this viewport: let it go while the viewport is whole.
        delete m_surface;
        m_surface = nullptr;
        m_glWindow = nullptr;
    } else if (auto *gl = qobject_cast<QOpenGLWidget *>(m_surface); gl && gl->context()) {
        gl->makeCurrent();
        m_view.reset();
        gl->doneCurrent();
    } else if (m_renderer) {
        m_renderer->makeCurrent();
        m_view.reset();
    }
}

QSurfaceFormat Viewport::requiredSurfaceFormat()
{
    return GlSurface::requiredFormat();
}

scene::SceneView &Viewport::view()
{
    return *m_view;
}

void Viewport::setHandles(const std::vector<Eigen::Vector3d> &positions, double radius)
{
    m_view->setHandles(positions, radius, m_dragHandle);
    redraw();
}

QWindow *Viewport::nativeWindow() const
{
    return m_glWindow;
}

void Viewport::redraw()
{
    if (m_glWindow)
        m_glWindow->scheduleFrame();
    else
        m_surface->update();
}

void Viewport::drawFrame(int width, int height, unsigned fbo)
{
    m_view->resize(width, height);
    m_view->render(fbo);
}

void Viewport::noteFrame()
{
    ++m_frames;
    emit frameRendered();
}

QImage Viewport::renderImage()
{
    if (m_glWindow)
        return m_glWindow->renderNow();
    if (auto *gl = qobject_cast<QOpenGLWidget *>(m_surface))
        return gl->grabFramebuffer();
    if (!m_renderer)
        return {};
    m_view->resize(std::max(1, m_surface->width()), std::max(1, m_surface->height()));
    std::string error;
    const scene::Image image = m_renderer->render(*m_view, &error);
    if (image.isNull()) {
        m_renderError = QString::fromStdString(error);
        return {};
    }
    noteFrame();
    return QImage(image.rgba.data(), image.width, image.height, 4 * image.width, QImage::Format_RGBA8888).copy();
}

static scene::SceneView::Button toButton(Qt::MouseButton b)
{
    switch (b) {
    case Qt::MiddleButton:
        return scene::SceneView::Button::Middle;
    case Qt::RightButton:
        return scene::SceneView::Button::Right;
    default:
        return scene::SceneView::Button::Left;
    }
}

bool Viewport::eventFilter(QObject *watched, QEvent *event)
{
    if (watched == m_surface && handleInput(event, m_surface->devicePixelRatioF()))
        return true;
    return QWidget::eventFilter(watched, event);
}

bool Viewport::handleInput(QEvent *event, qreal ratio)
{
    switch (event->type()) {
    case QEvent::MouseButtonPress: {
        auto *e = static_cast<QMouseEvent *>(event);
        const QPointF p = e->position() * ratio;
        if (e->button() == Qt::LeftButton) {
            const int handle = m_view->handleAt(p.x(), p.y());
            if (handle >= 0) { // a handle takes the drag from the camera
                m_dragHandle = handle;
                m_dragPress = p;
                ++m_dragSerial;
                return true;
            }
        }
        if (e->button() == Qt::LeftButton)
            m_leftPress = p;
        m_view->mousePress(p.x(), p.y(), toButton(e->button()));
        break;
    }
    case QEvent::MouseMove: {
        auto *e = static_cast<QMouseEvent *>(event);
        const QPointF p = e->position() * ratio;
        if (m_dragHandle >= 0) {
            emit handleDragged(m_dragHandle, m_dragPress, p, e->modifiers(), m_dragSerial);
            return true;
        }
        m_view->mouseMove(p.x(), p.y());
        break;
    }
    case QEvent::MouseButtonRelease: {
        auto *e = static_cast<QMouseEvent *>(event);
        const QPointF p = e->position() * ratio;
        if (m_dragHandle >= 0 && e->button() == Qt::LeftButton) {
            const int handle = m_dragHandle;
            m_dragHandle = -1;
            emit handleReleased(handle);
            return true;
        }
        m_view->mouseRelease(p.x(), p.y(), toButton(e->button()));
        if (e->button() == Qt::LeftButton && (p - m_leftPress).manhattanLength() <= 3.0)
            emit clicked(p);
        break;
    }
    case QEvent::Wheel: {
        auto *e = static_cast<QWheelEvent *>(event);
        m_view->wheel(e->angleDelta().y() / 120.0);
        break;
    }
    default:
        return false;
    }
    redraw();
    return true;
}

} // namespace gw::widgets
