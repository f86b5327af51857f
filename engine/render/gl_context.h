// GL contexts: the headless half (EGL, no display) and the window half (GLFW)
// behind one small interface, so an app or a test picks its context in a line
// (Magnum's WindowlessEglApplication / GlfwApplication).
#pragma once

#include <memory>
#include <string>

namespace periskin {

class GlContext {
 public:
  virtual ~GlContext() = default;
  virtual void make_current() = 0;
  // e.g. "EGL surfaceless (Mesa llvmpipe, OpenGL 4.5 core)".
  virtual std::string description() const = 0;
};

// An OpenGL 3.3 core context without any window or display: EGL on the
// surfaceless Mesa platform first, then the EGL device platform (each device
// in turn). Throws Error listing what was tried when neither works. Draw into
// a Framebuffer. PERISKIN_EGL_PLATFORM=device tries the devices first (to use
// a GPU, e.g. NVIDIA's EGL, where Mesa is installed too). The context is
// current on return; several may coexist (make_current switches).
// description(): "EGL surfaceless (<GL_RENDERER>, OpenGL <GL_VERSION>)" or
// "EGL device <n> [<drm file> | (software)] (...)".
std::unique_ptr<GlContext> create_headless_context();

}  // namespace periskin
