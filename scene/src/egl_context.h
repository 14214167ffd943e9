#pragma once

#include <memory>
#include <string>

namespace gw::scene {

/// A desktop OpenGL context (compatibility profile, as OSG 3.6's GL2 build needs) without any
/// window or display server: EGL on Mesa's surfaceless platform.
class EglContext {
public:
    /// nullptr with `error` set when no headless context can be made on this machine.
    static std::unique_ptr<EglContext> create(std::string *error);
    ~EglContext();

    bool makeCurrent();
    void doneCurrent();
    /// A GL or EGL function of this context, nullptr when it has none.
    void *procAddress(const char *name) const;

private:
    EglContext() = default;
    void *m_display = nullptr;
    void *m_context = nullptr;
};

} // namespace gw::scene
