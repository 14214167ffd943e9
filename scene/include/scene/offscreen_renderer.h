#pragma once

#include "scene/image.h"

#include <memory>
#include <string>

namespace gw::scene {

class SceneView;

/// Renders SceneViews without a window or display server: its own headless OpenGL context (EGL on
/// Mesa's surfaceless platform) and a framebuffer object the size of the view. Use it from one
/// thread.
class OffscreenRenderer {
public:
    /// nullptr with `error` set when no headless context can be created here.
    static std::unique_ptr<OffscreenRenderer> create(std::string *error = nullptr);
    ~OffscreenRenderer();

    /// Makes this renderer's context current (SceneViews must be created and destroyed with it
    /// current).
    bool makeCurrent();
    /// Draws one frame of `view` at its size and reads it back; a null image with `error` on
    /// failure.
    Image render(SceneView &view, std::string *error = nullptr);
    /// The renderer and version of the context, e.g. "llvmpipe (LLVM 15.0.6, 256 bits); 4.5
    /// (Compatibility Profile) Mesa 22.3.6".
    std::string glDescription();

private:
    struct Private;
    explicit OffscreenRenderer(std::unique_ptr<Private> d);
    std::unique_ptr<Private> d;
};

} // namespace gw::scene
