#pragma once

#include "scene/image.h"

#include <functional>
#include <memory>
#include <string>

namespace gw::scene {

/// A framebuffer object to render into where there is no window: a multisampled colour + depth
/// target, resolved into a single-sampled one for reading back. Needs a current context.
class GlFramebuffer {
public:
    using ProcLoader = std::function<void *(const char *)>;

    /// nullptr with `error` set when the context lacks framebuffer objects.
    static std::unique_ptr<GlFramebuffer> create(
        const ProcLoader &load, int width, int height, int samples, std::string *error);
    ~GlFramebuffer();

    int width() const { return m_width; }
    int height() const { return m_height; }
    /// Binds the FBO to draw into.
    void bind();
    /// The FBO to draw into.
    unsigned drawFramebuffer() const { return m_drawFbo; }
    /// Resolves the multisampled target and reads it back, top row first.
    Image read();

private:
    struct Functions;
    GlFramebuffer() = default;
    std::unique_ptr<Functions> m_gl;
    int m_width = 0, m_height = 0, m_samples = 0;
    unsigned m_drawFbo = 0, m_resolveFbo = 0;
    unsigned m_buffers[3] = { 0, 0, 0 };
};

} // namespace gw::scene
