#include "gl_framebuffer.h"

#include <GL/gl.h>
#include <GL/glext.h>

#include <cstring>

namespace gw::scene {

struct GlFramebuffer::Functions {
    PFNGLGENFRAMEBUFFERSPROC genFramebuffers;
    PFNGLDELETEFRAMEBUFFERSPROC deleteFramebuffers;
    PFNGLBINDFRAMEBUFFERPROC bindFramebuffer;
    PFNGLGENRENDERBUFFERSPROC genRenderbuffers;
    PFNGLDELETERENDERBUFFERSPROC deleteRenderbuffers;
    PFNGLBINDRENDERBUFFERPROC bindRenderbuffer;
    PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC renderbufferStorageMultisample;
    PFNGLFRAMEBUFFERRENDERBUFFERPROC framebufferRenderbuffer;
    PFNGLCHECKFRAMEBUFFERSTATUSPROC checkFramebufferStatus;
    PFNGLBLITFRAMEBUFFERPROC blitFramebuffer;
};

std::unique_ptr<GlFramebuffer> GlFramebuffer::create(
    const ProcLoader &load, int width, int height, int samples, std::string *error)
{
    auto gl = std::make_unique<Functions>();
    bool ok = true;
    auto get = [&](auto &fn, const char *name) {
        fn = reinterpret_cast<std::remove_reference_t<decltype(fn)>>(load(name));
        ok = ok && fn;
    };
    get(gl->genFramebuffers, "glGenFramebuffers");
    get(gl->deleteFramebuffers, "glDeleteFramebuffers");
    get(gl->bindFramebuffer, "glBindFramebuffer");
    get(gl->genRenderbuffers, "glGenRenderbuffers");
    get(gl->deleteRenderbuffers, "glDeleteRenderbuffers");
    get(gl->bindRenderbuffer, "glBindRenderbuffer");
    get(gl->renderbufferStorageMultisample, "glRenderbufferStorageMultisample");
    get(gl->framebufferRenderbuffer, "glFramebufferRenderbuffer");
    get(gl->checkFramebufferStatus, "glCheckFramebufferStatus");
    get(gl->blitFramebuffer, "glBlitFramebuffer");
    if (!ok) {
        if (error)
            *error = "the OpenGL context has no framebuffer objects (OpenGL 3.0 or "
                     "ARB_framebuffer_object)";
        return nullptr;
    }

    std::unique_ptr<GlFramebuffer> fb(new GlFramebuffer);
    fb->m_gl = std::move(gl);
    fb->m_width = width;
    fb->m_height = height;
    fb->m_samples = samples;
    const Functions &f = *fb->m_gl;
    f.genRenderbuffers(3, fb->m_buffers);
    GLuint fbos[2];
    f.genFramebuffers(2, fbos);
    fb->m_drawFbo = fbos[0];
    fb->m_resolveFbo = fbos[1];

    auto storage = [&](GLuint buffer, int s, GLenum format) {
        f.bindRenderbuffer(GL_RENDERBUFFER, buffer);
        f.renderbufferStorageMultisample(GL_RENDERBUFFER, s, format, width, height);
    };
    storage(fb->m_buffers[0], samples, GL_RGBA8);
    storage(fb->m_buffers[1], samples, GL_DEPTH_COMPONENT24);
    storage(fb->m_buffers[2], 0, GL_RGBA8);
    f.bindFramebuffer(GL_FRAMEBUFFER, fb->m_drawFbo);
    f.framebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, fb->m_buffers[0]);
    f.framebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, fb->m_buffers[1]);
    const GLenum drawStatus = f.checkFramebufferStatus(GL_FRAMEBUFFER);
    f.bindFramebuffer(GL_FRAMEBUFFER, fb->m_resolveFbo);
    f.framebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, fb->m_buffers[2]);
    const GLenum resolveStatus = f.checkFramebufferStatus(GL_FRAMEBUFFER);
    f.bindFramebuffer(GL_FRAMEBUFFER, 0);
    if (drawStatus != GL_FRAMEBUFFER_COMPLETE || resolveStatus != GL_FRAMEBUFFER_COMPLETE) {
        if (error)
            *error = "the framebuffer object is incomplete (" + std::to_string(width) + "x" + std::to_string(height)
                + ", " + std::to_string(samples) + " samples)";
        return nullptr;
    }
    return fb;
}

GlFramebuffer::~GlFramebuffer()
{
    if (!m_gl)
        return;
    const GLuint fbos[2] = { m_drawFbo, m_resolveFbo };
    m_gl->deleteFramebuffers(2, fbos);
    m_gl->deleteRenderbuffers(3, m_buffers);
}

void GlFramebuffer::bind()
{
    m_gl->bindFramebuffer(GL_FRAMEBUFFER, m_drawFbo);
    glViewport(0, 0, m_width, m_height);
}

Image GlFramebuffer::read()
{
    const Functions &f = *m_gl;
    // The resolve copies every pixel whatever state the renderer left behind.
    glDisable(GL_SCISSOR_TEST);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    f.bindFramebuffer(GL_READ_FRAMEBUFFER, m_drawFbo);
    f.bindFramebuffer(GL_DRAW_FRAMEBUFFER, m_resolveFbo);
    f.blitFramebuffer(0, 0, m_width, m_height, 0, 0, m_width, m_height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    f.bindFramebuffer(GL_READ_FRAMEBUFFER, m_resolveFbo);

    Image image;
    image.width = m_width;
    image.height = m_height;
    image.rgba.resize(4 * static_cast<std::size_t>(m_width) * m_height);
    std::vector<std::uint8_t> bottomUp(image.rgba.size());
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, m_width, m_height, GL_RGBA, GL_UNSIGNED_BYTE, bottomUp.data());
    f.bindFramebuffer(GL_FRAMEBUFFER, 0);
    const std::size_t row = 4 * static_cast<std::size_t>(m_width);
    for (int y = 0; y < m_height; ++y)
        std::memcpy(image.rgba.data() + y * row, bottomUp.data() + (m_height - 1 - y) * row, row);
    return image;
}

} // namespace gw::scene
