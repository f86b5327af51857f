// The app's window loop, shared by `periskin [SCENE]`, `periskin lesson`, `periskin connect` and
// `periskin replay`: the World stepped against the wall clock between frames (and, on a robot,
// Periskin's outputs published after each step), the 3D view and the panels, autosave when the
// state has one.
#pragma once

#include <optional>
#include <string>

#include "app/ui/app_state.h"
#include "app/ui/window_loop.h"

namespace periskin::app {

struct WindowRun {
  int width = 1280, height = 720;
  std::optional<long long> frames;        // run this many frames, then quit (smoke tests)
  std::optional<std::string> screenshot;  // with frames: the last frame to this PNG
  std::optional<std::string> report;      // with frames: frames, fps, quality, keys to this file
  QualityChoice quality = QualityChoice::Auto;
  std::string title;                      // the window's; empty: "Periskin - " and the scene's name
  bool projector = false;                 // start in projector mode (--projector)
  std::optional<std::string> record;      // record the session into this directory (--record)
};

// The scene's autosave (every 10 s when the representation changed, on quit); `restore` starts
// from it (throws Error when there is none).
void open_autosave(AppState& state, bool restore);

// Opens the window on `state` until it is closed (or `frames` ran); returns the exit code.
// Unscripted runs keep lesson progress and the recent files (File > Recent); F12 records a
// video; with `record`, the session is written there when the window closes.
int run_window(AppState& state, const WindowRun& run);

}  // namespace periskin::app
