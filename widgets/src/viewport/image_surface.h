#pragma once

#include <QWidget>

namespace gw::widgets {

class Viewport;

/// Paints the image the headless renderer drew of the Viewport's scene.
class ImageSurface : public QWidget {
public:
    explicit ImageSurface(Viewport *viewport);

protected:
    void paintEvent(QPaintEvent *event) override;

private:
    Viewport *m_viewport;
};

} // namespace gw::widgets
