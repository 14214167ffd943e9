#pragma once

#include <QImage>
#include <QWindow>

class QOpenGLContext;

namespace gw::widgets {

class Viewport;

/// Draws the Viewport's scene straight into a native window's back buffer (a QWindow with its own
/// OpenGL context, in a window container): no offscreen FBO and no composition of it into the
/// top-level window, which on software GL costs as much as drawing the scene.
///
/// A redraw is a posted event, handled as soon as the event loop gets to it. QWindow::requestUpdate
/// would wait for Qt's 5 ms update timer first: a third of a frame's budget at 60 fps.
class GlWindowSurface : public QWindow {
public:
    explicit GlWindowSurface(Viewport *viewport);
    ~GlWindowSurface() override;

    /// Schedules one frame; calls before it is drawn add nothing.
    void scheduleFrame();
    /// Draws a frame now, shows it when the window is exposed, and returns it.
    QImage renderNow();
    /// Makes the window's context current (false when it has none yet, or the window is gone).
    bool makeCurrent();
    void doneCurrent();
    bool hasContext() const { return m_context != nullptr; }

protected:
    bool event(QEvent *event) override;
    void exposeEvent(QExposeEvent *event) override;

private:
    /// Draws into the back buffer; reads it back into `image` when given, then swaps when exposed.
    void draw(QImage *image);

    Viewport *m_viewport;
    QOpenGLContext *m_context = nullptr;
    bool m_framePending = false;
};

} // namespace gw::widgets
