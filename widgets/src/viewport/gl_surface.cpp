#include "viewport/gl_surface.h"

#include "widgets/viewport/viewport.h"

namespace gw::widgets {

GlSurface::GlSurface(Viewport *viewport)
    : QOpenGLWidget(viewport)
    , m_viewport(viewport)
{
    setFormat(requiredFormat());
    // A frame is finished when Qt has composed the widget into its window and swapped that.
    connect(this, &QOpenGLWidget::frameSwapped, viewport, [viewport] { viewport->noteFrame(); });
}

QSurfaceFormat GlSurface::requiredFormat()
{
    QSurfaceFormat format;
    format.setRenderableType(QSurfaceFormat::OpenGL);
    format.setProfile(QSurfaceFormat::CompatibilityProfile);
    format.setDepthBufferSize(24);
    format.setStencilBufferSize(8);
    // Software rendering (llvmpipe) halves its frame rate with 4x multisampling.
    format.setSamples(0);
    format.setSwapInterval(0);
    return format;
}

void GlSurface::paintGL()
{
    const qreal ratio = devicePixelRatioF();
    m_viewport->drawFrame(qRound(width() * ratio), qRound(height() * ratio), defaultFramebufferObject());
}

} // namespace gw::widgets
