// The window's frame loop: input, the World against the wall clock, one frame
// of the app (frame.h), the quality level, and rest while nothing changes.
//
// [SECTION] Redraw policy   when to draw and how long to wait (pure, tested alone)
// [SECTION] Window loop     the GLFW window, ImGui's GLFW half, the queued keys
//
// Each frame: wait for input when idle (or poll), hand this frame's queued key
// events to ImGui (input_queue.h), advance the World by the wall time since the
// last frame (RealtimeStepper, whatever the frame rate), draw (high: into a 4x
// multisampled framebuffer resolved into the window; fast: straight into the
// window), swap, and tell `auto` how long the frame took.
#pragma once

#include <functional>
#include <map>
#include <memory>

#include "app/ui/app_state.h"
#include "app/ui/input_queue.h"
#include "app/ui/interaction.h"
#include "core/image.h"
#include "render/window.h"

namespace periskin::app {

// ---- [SECTION] Redraw policy -------------------------------------------------------------------

// Whether a frame must be drawn, and how long the loop may sleep before the next
// one. While the World is paused or at rest (nothing moving, nothing due) the
// window draws only on input, when a status message ends, and, while the World
// runs at rest, twice a second for the clock readouts (its time still advances).
class RedrawPolicy {
 public:
  static constexpr double kRestRefresh = 0.5;  // s between frames while at rest and running
  static constexpr double kRestWake = 0.1;     // s between World steps while at rest and running
  static constexpr int kSettleFrames = 3;      // frames after input (ImGui settles in a few)

  struct Inputs {
    bool input = false;       // events arrived since the last frame
    bool paused = false;      // the World is paused
    bool at_rest = false;     // running, but nothing moves and nothing is scheduled
    double now = 0;           // wall time, s
    double status_until = 0;  // the status message's end, wall time
  };

  // True when this moment needs a frame drawn; say so with drawn() when it was.
  bool should_draw(const Inputs& in);
  void drawn(const Inputs& in);
  // The longest the loop may wait for input now (0: poll and go on at once).
  double wait_seconds(const Inputs& in) const;

 private:
  int settle_ = kSettleFrames;  // the first frames always draw
  double last_drawn_ = -1e300;
  double status_shown_until_ = 0;  // the status message end the last frame drew
};

// ---- [SECTION] Window loop ---------------------------------------------------------------------

struct WindowLoopOptions {
  QualityChoice quality = QualityChoice::Auto;
  // Scripted runs (--frames): every iteration draws (no rest), the pointer is ignored.
  bool scripted = false;
};

class WindowLoop {
 public:
  // Initialises ImGui's GLFW and OpenGL3 halves on the window (an ImGui context must
  // be current) and installs the queueing key callbacks.
  WindowLoop(AppState& state, Window& window, const WindowLoopOptions& options);
  ~WindowLoop();
  WindowLoop(const WindowLoop&) = delete;
  WindowLoop& operator=(const WindowLoop&) = delete;

  // One iteration. Returns whether a frame was drawn (and swapped); result() tells
  // whether the user asked to quit.
  bool iterate();
  const InteractionResult& result() const { return result_; }
  // Wall time (s) since the loop started.
  double now() const;
  int frames_drawn() const { return frames_; }
  // The key presses ImGui was handed, by GLFW key code (scripted tests count them).
  const std::map<int, int>& key_presses() const { return key_presses_; }
  // Reads the window's back buffer (after a frame, before the next swap).
  Image read_pixels() const;
  // Called before swapping when set (the command saves screenshots there).
  std::function<void()> before_swap;
  // Called when set after the 3D view is drawn and before the panels, with the view in
  // the window's back buffer (read_pixels gives the view alone: a video of the view).
  std::function<void()> after_scene;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  AppState& state_;
  InteractionResult result_;
  int frames_ = 0;
  std::map<int, int> key_presses_;
};

}  // namespace periskin::app
