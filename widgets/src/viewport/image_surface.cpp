#include "viewport/image_surface.h"

#include "widgets/viewport/viewport.h"

#include <QPainter>

namespace gw::widgets {

ImageSurface::ImageSurface(Viewport *viewport)
    : QWidget(viewport)
    , m_viewport(viewport)
{
    setAttribute(Qt::WA_OpaquePaintEvent);
}

void ImageSurface::paintEvent(QPaintEvent *)
{
    QPainter painter(this);
    const QImage image = m_viewport->renderImage();
    if (image.isNull()) {
        painter.fillRect(rect(), QColor(60, 60, 66));
        painter.setPen(Qt::white);
        painter.drawText(rect().adjusted(12, 12, -12, -12), Qt::AlignCenter | Qt::TextWordWrap,
            tr("The 3D view cannot be drawn: %1").arg(m_viewport->renderError()));
        return;
    }
    painter.drawImage(rect(), image);
}

} // namespace gw::widgets
