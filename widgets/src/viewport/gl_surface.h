#pragma once

#include <QOpenGLWidget>

namespace gw::widgets {

class Viewport;

/// Draws the Viewport's scene into a QOpenGLWidget's framebuffer object.
class GlSurface : public QOpenGLWidget {
public:
    explicit GlSurface(Viewport *viewport);

    /// The format OSG 3.6's fixed-function build needs: a compatibility profile, depth,
    /// multisampling.
    static QSurfaceFormat requiredFormat();

protected:
    void paintGL() override;

private:
    Viewport *m_viewport;
};

} // namespace gw::widgets
