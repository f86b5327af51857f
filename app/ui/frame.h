// One frame of the app, identical in the window and in headless renders:
// UI logic, then the 3D scene, then the ImGui draw data on top.
#pragma once

#include <functional>

#include "app/ui/app_state.h"
#include "app/ui/interaction.h"
#include "render/renderer.h"

namespace periskin::app {

struct FrameTimes {
  PassTimes scene;      // the renderer's passes
  double ui_logic = 0;  // the CPU's part before drawing: panels, interaction, the scene view
  double ui_draw = 0;   // the panels' draw data rendered by the OpenGL3 backend
};

struct FrameSettings {
  int width = 1280;  // framebuffer size in pixels
  int height = 720;
  double now = 0;             // wall time, s (status messages)
  bool ui = true;             // draw the ImGui panels
  bool interactive = true;    // handle mouse and keyboard
  bool ignore_mouse = false;  // scripted runs: the pointer is nowhere (no hover effects)
  // Called after the 3D view is drawn and before the panels (a recording of the view alone).
  std::function<void()> after_scene;
  // Benchmarks: the time of each pass of the 3D scene and of the panels (glFinish after
  // each, so it is what the pass costs; render_options.h: PassTimes).
  FrameTimes* profile = nullptr;
};

// Needs a current GL context, the ImGui context (when ui) with its OpenGL3
// backend initialised, and the platform half's NewFrame already called (or
// io.DisplaySize / DeltaTime set by hand, headless). Draws into the bound framebuffer
// with state.render_options() (its multisampling is the framebuffer's).
InteractionResult draw_frame(AppState& state, Renderer& renderer, const FrameSettings& settings);

}  // namespace periskin::app
