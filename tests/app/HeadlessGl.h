#pragma once
// An OpenGL 3.3 core context without a window or a display (EGL on Mesa's surfaceless platform),
// current on the calling thread, for tests that run StudioApp in-process: its panels render into
// their own framebuffers.
#include <string>

#include <EGL/egl.h>

namespace momask::test {

class HeadlessGl {
public:
    HeadlessGl();   // on failure ok() is false and error() says why
    ~HeadlessGl();
    HeadlessGl(const HeadlessGl&) = delete;
    HeadlessGl& operator=(const HeadlessGl&) = delete;

    bool ok() const { return context_ != EGL_NO_CONTEXT; }
    const std::string& error() const { return error_; }

private:
    EGLDisplay display_ = EGL_NO_DISPLAY;
    EGLContext context_ = EGL_NO_CONTEXT;
    std::string error_;
};

}  // namespace momask::test
