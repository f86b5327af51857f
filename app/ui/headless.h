// Headless rendering of a scene to an Image: an EGL context (no display), the
// same Renderer and, with --ui, the same ImGui panels as the window.
#pragma once

#include <memory>

#include "app/ui/app_state.h"
#include "app/ui/frame.h"
#include "core/image.h"

namespace periskin::app {

class HeadlessRenderer {
 public:
  // Creates the EGL context (surfaceless Mesa, then device), the renderer and,
  // when `ui`, an ImGui context with the OpenGL3 backend. Throws Error.
  explicit HeadlessRenderer(bool ui);
  ~HeadlessRenderer();
  HeadlessRenderer(const HeadlessRenderer&) = delete;
  HeadlessRenderer& operator=(const HeadlessRenderer&) = delete;

  // Renders `state` at width x height. With ui, a few frames are run first so
  // auto-sized panels settle, exactly as a window's first frames would.
  Image render(AppState& state, int width, int height);
  // One frame into a framebuffer kept between calls, finished on the GPU but not
  // read back: the frame time a window would see (benchmarks). With `profile`, the
  // time of each pass (glFinish after each).
  void draw(AppState& state, int width, int height, FrameTimes* profile = nullptr);
  std::string description() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace periskin::app
