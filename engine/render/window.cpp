#include "render/window.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <mutex>

#include "core/error.h"
#include "render/gl.h"

namespace periskin {

namespace {
// GLFW is process-global: initialised with the first window, terminated with
// the last, so a failed start (no display) leaves nothing behind.
std::mutex g_glfw_mutex;
int g_glfw_windows = 0;
std::string g_glfw_last_error;

void remember_glfw_error(int code, const char* description) {
  g_glfw_last_error = std::to_string(code) + ": " + (description ? description : "");
}

void release_glfw() {
  std::lock_guard lock(g_glfw_mutex);
  if (--g_glfw_windows == 0) glfwTerminate();
}

void apply_hints(int msaa_samples) {
  glfwDefaultWindowHints();
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_DEPTH_BITS, 24);
  glfwWindowHint(GLFW_STENCIL_BITS, 8);
  glfwWindowHint(GLFW_SAMPLES, msaa_samples > 1 ? msaa_samples : 0);
}
}  // namespace

Window::Window(int width, int height, const std::string& title, int msaa_samples) {
  if (width <= 0 || height <= 0 || width > 16384 || height > 16384)
    throw Error("window size " + std::to_string(width) + "x" + std::to_string(height) +
                " is out of range (1..16384)");
  {
    std::lock_guard lock(g_glfw_mutex);
    glfwSetErrorCallback(remember_glfw_error);
    if (g_glfw_windows == 0) {
      g_glfw_last_error.clear();
      if (!glfwInit())
        throw Error("cannot open a window: GLFW failed to start (" + g_glfw_last_error +
                    "); is there a display? Headless runs use EGL instead");
    }
    ++g_glfw_windows;
  }
  apply_hints(msaa_samples);
  window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!window_ && msaa_samples > 1) {
    // Some X servers (Xvfb among them) may offer no multisampled visual.
    apply_hints(0);
    window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  }
  if (!window_) {
    const std::string why = g_glfw_last_error;
    release_glfw();
    throw Error("cannot open an OpenGL 3.3 core window: " + why);
  }
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(1);  // vsync
  if (msaa_samples > 1) glEnable(GL_MULTISAMPLE);
  description_ = "GLFW window (" + gl::renderer_string() + ", OpenGL " + gl::version_string() + ")";
}

Window::~Window() {
  if (!window_) return;
  if (glfwGetCurrentContext() == window_) glfwMakeContextCurrent(nullptr);
  glfwDestroyWindow(window_);
  release_glfw();
}

void Window::make_current() {
  glfwMakeContextCurrent(window_);
}

std::string Window::description() const {
  return description_;
}

bool Window::should_close() const {
  return glfwWindowShouldClose(window_) != 0;
}

void Window::swap_buffers() {
  glfwSwapBuffers(window_);
}

void Window::framebuffer_size(int& width, int& height) const {
  glfwGetFramebufferSize(window_, &width, &height);
}

}  // namespace periskin
