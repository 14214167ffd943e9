#pragma once

#include <QOpenGLWindow>

namespace gw::widgets {

class Viewport;

/// Draws the Viewport's scene straight into a native window's framebuffer (QOpenGLWindow in a window
/// container): no offscreen FBO and no composition of it into the top-level window, which on software
/// GL costs as much as drawing the scene.
class GlWindowSurface : public QOpenGLWindow {
public:
    explicit GlWindowSurface(Viewport *viewport);
    /// Draws a frame now (as a paint would) and returns it.
    QImage renderNow();

protected:
    void paintGL() override;
    bool event(QEvent *event) override;

private:
    Viewport *m_viewport;
};

} // namespace gw::widgets
