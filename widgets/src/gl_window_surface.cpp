#include "gl_window_surface.h"

#include "gl_surface.h"
#include "widgets/viewport.h"

namespace gw::widgets {

GlWindowSurface::GlWindowSurface(Viewport *viewport) : QOpenGLWindow(NoPartialUpdate), m_viewport(viewport)
{
    setFormat(GlSurface::requiredFormat());
}

QImage GlWindowSurface::renderNow()
{
    if (!isExposed())
        return grabFramebuffer();
    makeCurrent();
    paintGL();
    return grabFramebuffer();
}

void GlWindowSurface::paintGL()
{
    const qreal ratio = devicePixelRatio();
    m_viewport->drawFrame(qRound(width() * ratio), qRound(height() * ratio), defaultFramebufferObject());
}

bool GlWindowSurface::event(QEvent *event)
{
    if (m_viewport->handleInput(event, devicePixelRatio()))
        return true;
    return QOpenGLWindow::event(event);
}

} // namespace gw::widgets
