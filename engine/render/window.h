// The GLFW window half of the GL contexts (needs a display; headless runs use
// create_headless_context instead, never GLFW).
#pragma once

#include <memory>
#include <string>

#include "render/gl_context.h"

struct GLFWwindow;

namespace periskin {

class Window : public GlContext {
 public:
  // Opens a window with an OpenGL 3.3 core context; throws Error when there is
  // no display or GLFW fails.
  Window(int width, int height, const std::string& title, int msaa_samples = 4);
  ~Window() override;
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  void make_current() override;
  std::string description() const override;

  GLFWwindow* handle() const { return window_; }
  bool should_close() const;
  void swap_buffers();
  void framebuffer_size(int& width, int& height) const;

 private:
  GLFWwindow* window_ = nullptr;
  std::string description_;  // read once at creation (no context switch later)
};

}  // namespace periskin
