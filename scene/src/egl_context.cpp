#include "egl_context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>

namespace gw::scene {

static std::string eglErrorName(EGLint code)
{
    switch (code) {
    case EGL_NOT_INITIALIZED:
        return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ALLOC:
        return "EGL_BAD_ALLOC";
    case EGL_BAD_CONFIG:
        return "EGL_BAD_CONFIG";
    case EGL_BAD_MATCH:
        return "EGL_BAD_MATCH";
    case EGL_BAD_ATTRIBUTE:
        return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_DISPLAY:
        return "EGL_BAD_DISPLAY";
    default:
        return "EGL error " + std::to_string(code);
    }
}

std::unique_ptr<EglContext> EglContext::create(std::string *error)
{
    auto fail = [error](const std::string &what) -> std::unique_ptr<EglContext> {
        if (error)
            *error = "cannot create a headless OpenGL context: " + what + " (" + eglErrorName(eglGetError()) + ")";
        return nullptr;
    };
    auto getPlatformDisplay
        = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!getPlatformDisplay)
        return fail("EGL has no eglGetPlatformDisplayEXT");
    EGLDisplay display = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display == EGL_NO_DISPLAY)
        return fail("Mesa's surfaceless EGL platform is not available");
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display, &major, &minor))
        return fail("eglInitialize failed");
    if (!eglBindAPI(EGL_OPENGL_API))
        return fail("EGL offers no desktop OpenGL");

    const EGLint configAttributes[] = { EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
        EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8, EGL_DEPTH_SIZE, 24, EGL_NONE };
    EGLConfig config = nullptr;
    EGLint count = 0;
    if (!eglChooseConfig(display, configAttributes, &config, 1, &count) || count == 0)
        return fail("no RGBA8 + depth 24 OpenGL configuration");
    const EGLint contextAttributes[]
        = { EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT, EGL_NONE };
    EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, contextAttributes);
    if (context == EGL_NO_CONTEXT)
        return fail("eglCreateContext failed");

    std::unique_ptr<EglContext> result(new EglContext);
    result->m_display = display;
    result->m_context = context;
    if (!result->makeCurrent())
        return fail("the context cannot be made current without a surface");
    return result;
}

EglContext::~EglContext()
{
    if (m_context) {
        eglMakeCurrent(m_display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(m_display, m_context);
    }
}

bool EglContext::makeCurrent()
{
    return eglMakeCurrent(m_display, EGL_NO_SURFACE, EGL_NO_SURFACE, m_context) == EGL_TRUE;
}

void EglContext::doneCurrent()
{
    eglMakeCurrent(m_display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
}

void *EglContext::procAddress(const char *name) const
{
    return reinterpret_cast<void *>(eglGetProcAddress(name));
}

} // namespace gw::scene
