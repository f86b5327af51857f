// The window layout a user leaves: which panels are open, where they stand and how
// large they are, and projector mode. Kept per user in
// $XDG_CONFIG_HOME/periskin/window-layout.txt (default ~/.config/periskin/), written
// atomically when the window closes, read when it opens:
//
//   periskin_window_layout 1
//   scene /home/me/scenes/gui-learning.toml     # the scene it was left on
//   display 1280 720                            # the display the rectangles fit
//   projector off
//   panel inspector 940 32 330 300              # an open panel: x y width height (px)
//
// Projector mode comes back whatever the scene. The panels come back only on the scene
// they were left on (another scene opens the panels it names), and their rectangles
// only on a display of the same size (else the panels take their places in the layout).
// A malformed file is reported at file:line:col and ignored: the defaults, never a crash.
//
// [SECTION] The layout and its file
// [SECTION] The UI's layout
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "app/ui/panel_layout.h"

namespace periskin::app {

struct AppState;
struct UiState;

// ---- [SECTION] The layout and its file ---------------------------------------------------------
struct WindowLayout {
  std::string scene;  // the scene file's absolute path ("" for the built-in default scene)
  ImVec2 display{0, 0};
  bool projector = false;
  OpenPanels open{};
  PanelRects rects;  // of the open panels

  static constexpr int kMaxSide = 16384;  // px: a display or panel side (and a position's size)
};

// The layout's file for XDG_CONFIG_HOME / HOME (empty when neither is an absolute path).
std::filesystem::path window_layout_file(const char* xdg_config_home, const char* home);

// The file's text, and its reading: throws Error at file:line:col with the field
// ("window_layout.panel") for anything malformed (unknown key or panel, a count out of
// range, a panel given twice, text after a record). At most kMaxFileBytes (core/limits.h).
std::string format_window_layout(const WindowLayout& layout);
WindowLayout parse_window_layout(const std::string& text, const std::string& file_name);

// The layout in `file`: nullopt when there is none, or when it is malformed (then
// `warning` says where and why, and the caller keeps its defaults).
std::optional<WindowLayout> read_window_layout(const std::filesystem::path& file,
                                               std::string& warning);
// Atomic (core/file_io.h); "" or the error.
std::string save_window_layout(const std::filesystem::path& file, const WindowLayout& layout);

// ---- [SECTION] The UI's layout -----------------------------------------------------------------
// The layout the UI shows now (the panels' rectangles as drawn last frame).
WindowLayout current_window_layout(const AppState& state);
// Restores `layout` on a UI just opened on `state.scene` (see above for what comes back).
void restore_window_layout(AppState& state, const WindowLayout& layout);

}  // namespace periskin::app
