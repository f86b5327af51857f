// The GUI's panels: Connect, Simulation, Objects, Controller, Robot, Skin, Taxel inspector,
// Parameters, View, Live plots, Eyes, the status bar and the F1 help. Where they go is
// app/ui/panel_layout.h; each panel lives in its own file (panels.cpp holds
// Robot, Skin, View, the status bar and the help).
#pragma once

#include "app/ui/app_state.h"
#include "app/ui/panel_layout.h"

namespace periskin::app {

// Draws every panel for this frame (between ImGui::NewFrame and ImGui::Render).
void draw_panels(AppState& state, double now);

// The individual panels (used by draw_panels).
void draw_simulation_panel(AppState& state, double now);  // simulation_panel.cpp
void draw_objects_panel(AppState& state, double now);     // objects_panel.cpp
void draw_controller_panel(AppState& state, double now);  // controller_panel.cpp
void draw_robot_panel(AppState& state, double now);
void draw_skin_panel(AppState& state, double now);
void draw_inspector_panel(AppState& state, double now);   // inspector_panel.cpp
// The inspector's least height (px, title bar and padding included) on a panel `width` px
// wide, at the current font: what it shows of a taxel with its plots at their least
// heights and one object in the table. The layout holds it there (panel_layout.h).
float inspector_least_height(float width);
void draw_parameters_panel(AppState& state, double now);  // parameters_panel.cpp
void draw_view_panel(AppState& state, double now);
void draw_plots_panel(AppState& state, double now);  // plots_panel.cpp
void draw_connect_panel(AppState& state, double now);  // connect_panel.cpp
void draw_eyes_panel(AppState& state, double now);     // eyes_panel.cpp
void draw_status_bar(AppState& state, double now);
// The confirmations the Parameters panel asks for (new bins, reset of the counts). They
// are begun last, at the top level: ImGui 1.86 asserts when a window first appears
// after a modal that opened in the same frame.
void draw_parameter_modals(AppState& state, double now);
void draw_help(AppState& state);
// lesson_panel.cpp: the Lesson panel, its actions (the keys N, B, Ctrl+R) and the menu bar.
void draw_lesson_panel(AppState& state, double now);
void lesson_next(AppState& state, double now, bool skip);
void lesson_back(AppState& state, double now);
void lesson_restart(AppState& state, double now);
void draw_menu_bar(AppState& state, double now);
float menu_bar_height();

// Before a panel's ImGui::Begin: puts it where this frame's layout says.
void place(PanelId id);
// place(id), then ImGui::Begin. False when the panel is collapsed: nothing to draw, and
// ImGui::End was called; true: draw the panel, then call ImGui::End.
bool begin_panel(PanelId id, const char* title, bool* open);
// Before the header of a collapsible section (a CollapsingHeader or TreeNode): the first
// time it is drawn since the scene opened, opens it as `open_by_default` says, or closes
// it when the scene's [view] collapsed names it (`name`: "skin.taxel"). Afterwards the
// user's clicks decide.
void next_section_open(UiState& ui, const char* name, bool open_by_default);
// The last item's rectangle (min x, min y, max x, max y; screen px).
ImVec4 item_rect();

// Height of the status bar in pixels (the 3D view is not covered by it).
float status_bar_height();

// Colour of the i-th pinned taxel in the live plots (and its label in the inspector).
ImU32 probe_colour(std::size_t i);

}  // namespace periskin::app
