#include "viewport/gl_window_surface.h"

#include "viewport/gl_surface.h"
#include "widgets/viewport/viewport.h"

#include <QCoreApplication>
#include <QOpenGLContext>
#include <QOpenGLFunctions>

namespace gw::widgets {

GlWindowSurface::GlWindowSurface(Viewport *viewport)
    : m_viewport(viewport)
{
    setSurfaceType(QSurface::OpenGLSurface);
    setFormat(GlSurface::requiredFormat());
}

GlWindowSurface::~GlWindowSurface()
{
    delete m_context;
}

void GlWindowSurface::scheduleFrame()
{
    if (m_framePending)
        return;
    m_framePending = true;
    QCoreApplication::postEvent(this, new QEvent(QEvent::UpdateRequest));
}

bool GlWindowSurface::makeCurrent()
{
    if (!handle())
        create();
    if (!m_context) {
        m_context = new QOpenGLContext;
        m_context->setFormat(requestedFormat());
        if (!m_context->create()) {
            delete m_context;
            m_context = nullptr;
            return false;
        }
    }
    return m_context->makeCurrent(this);
}

void GlWindowSurface::doneCurrent()
{
    if (m_context)
        m_context->doneCurrent();
}

void GlWindowSurface::draw(QImage *image)
{
    if (!makeCurrent())
        return;
    const qreal ratio = devicePixelRatio();
    const int w = qMax(1, qRound(width() * ratio)), h = qMax(1, qRound(height() * ratio));
    m_viewport->drawFrame(w, h, m_context->defaultFramebufferObject());
    if (image) {
        // The back buffer, bottom row first, before the swap leaves it undefined.
        QImage frame(w, h, QImage::Format_RGBA8888);
        QOpenGLFunctions *gl = m_context->functions();
        gl->glPixelStorei(GL_PACK_ALIGNMENT, 4);
        gl->glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, frame.bits());
        *image = frame.mirrored().convertToFormat(QImage::Format_RGB32);
    }
    if (isExposed()) {
        m_context->swapBuffers(this);
        m_viewport->noteFrame();
    }
}

QImage GlWindowSurface::renderNow()
{
    QImage image;
    draw(&image);
    return image;
}

bool GlWindowSurface::event(QEvent *event)
{
    if (event->type() == QEvent::UpdateRequest) {
        m_framePending = false;
        if (isExposed())
            draw(nullptr);
        return true;
    }
    if (m_viewport->handleInput(event, devicePixelRatio()))
        return true;
    return QWindow::event(event);
}

void GlWindowSurface::exposeEvent(QExposeEvent *)
{
    if (isExposed())
        draw(nullptr);
}

} // namespace gw::widgets
