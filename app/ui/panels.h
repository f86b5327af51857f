// The GUI's panels: Robot, Skin, View, the status bar and the F1 help.
// Layout is fixed relative to the display size, so window and headless
// renders of the same size show the same thing.
#pragma once

#include "app/ui/app_state.h"

namespace periskin::app {

// Draws every panel for this frame (between ImGui::NewFrame and ImGui::Render).
void draw_panels(AppState& state, double now);

// The individual panels (used by draw_panels).
void draw_robot_panel(AppState& state, double now);
void draw_skin_panel(AppState& state, double now);
void draw_view_panel(AppState& state, double now);
void draw_status_bar(AppState& state, double now);
void draw_help(AppState& state);

// Height of the status bar in pixels (the 3D view is not covered by it).
float status_bar_height();

}  // namespace periskin::app
