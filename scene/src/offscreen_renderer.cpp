#include "scene/offscreen_renderer.h"

#include "egl_context.h"
#include "gl_framebuffer.h"
#include "scene/scene_view.h"

#include <GL/gl.h>

namespace gw::scene {

struct OffscreenRenderer::Private {
    std::unique_ptr<EglContext> context;
    std::unique_ptr<GlFramebuffer> framebuffer;
};

OffscreenRenderer::OffscreenRenderer(std::unique_ptr<Private> p)
    : d(std::move(p))
{
}
OffscreenRenderer::~OffscreenRenderer()
{
    if (d->context)
        d->context->makeCurrent();
    d->framebuffer.reset();
}

std::unique_ptr<OffscreenRenderer> OffscreenRenderer::create(std::string *error)
{
    auto p = std::make_unique<Private>();
    p->context = EglContext::create(error);
    if (!p->context)
        return nullptr;
    return std::unique_ptr<OffscreenRenderer>(new OffscreenRenderer(std::move(p)));
}

bool OffscreenRenderer::makeCurrent()
{
    return d->context->makeCurrent();
}

Image OffscreenRenderer::render(SceneView &view, std::string *error)
{
    if (!d->context->makeCurrent()) {
        if (error)
            *error = "cannot make the headless OpenGL context current";
        return {};
    }
    const int w = view.width(), h = view.height();
    if (!d->framebuffer || d->framebuffer->width() != w || d->framebuffer->height() != h) {
        d->framebuffer.reset();
        const EglContext *ctx = d->context.get();
        auto load = [ctx](const char *name) { return ctx->procAddress(name); };
        // No multisampling: on Mesa's llvmpipe 4x costs half the frame rate (80 against 36 fps with the
        // Allegro hand at 1280x800, tests/benchmarks/bench_viewport).
        d->framebuffer = GlFramebuffer::create(load, w, h, 0, error);
        if (!d->framebuffer)
            return {};
    }
    d->framebuffer->bind();
    view.render(d->framebuffer->drawFramebuffer());
    glFinish();
    return d->framebuffer->read();
}

std::string OffscreenRenderer::glDescription()
{
    d->context->makeCurrent();
    auto str = [](GLenum e) {
        const auto *s = reinterpret_cast<const char *>(glGetString(e));
        return std::string(s ? s : "?");
    };
    return str(GL_RENDERER) + "; " + str(GL_VERSION);
}

} // namespace gw::scene
