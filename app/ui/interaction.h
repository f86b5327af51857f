// Mouse and keyboard handling for the 3D view, read from ImGui's IO so the
// same code serves every platform backend. Shortcuts are data, so the F1 help
// lists exactly what is handled.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "app/ui/app_state.h"

namespace periskin::app {

struct Shortcut {
  const char* keys;
  const char* action;
};
// Every shortcut and mouse gesture, in the order the help shows them.
const std::vector<Shortcut>& shortcuts();

struct InteractionResult {
  bool quit = false;
};

// Handles the keyboard shortcuts and, when ImGui does not want the mouse, the
// camera and taxel picking in a viewport of width x height pixels. `now` is
// wall time in seconds (for status messages).
InteractionResult handle_interaction(AppState& state, int width, int height, double now);

// "periskin-YYYYmmdd-HHMMSS.<extension>" at the local time now: the name a screenshot (Ctrl+P)
// or a video (F12) gets in the current directory.
std::string timestamped_name(std::string_view extension);

}  // namespace periskin::app
