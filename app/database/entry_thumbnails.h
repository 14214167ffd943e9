#pragma once

#include "model/bodies/hand.h"
#include "model/bodies/object.h"
#include "model/grasp/grasp.h"

#include <QImage>
#include <QSize>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace gw::app {

/// What one thumbnail shows: an object, and the hand holding it by a grasp (object frame) when
/// both are given.
struct ThumbnailScene {
    std::shared_ptr<const model::GraspObject> object;
    std::shared_ptr<const model::Hand> hand;
    std::optional<model::Grasp> grasp;
};

/// Renders thumbnails offscreen, on a thread of their own with a headless OpenGL context of
/// their own, so they never disturb the contexts of the windows (GLX or EGL) on the caller's
/// thread. One image per scene, in order; null images, with `error` set, when there is no
/// headless context here.
std::vector<QImage> renderThumbnails(
    const std::vector<ThumbnailScene> &scenes, QSize size, std::string *error = nullptr);

} // namespace gw::app
