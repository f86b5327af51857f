// Where the panels go: a fixed layout relative to the display size, so that the
// window and headless renders of one size show the same thing, and the robot in
// the middle of the view stays visible.
//
//   left column (340 px)   Lesson, Connect, Simulation, Objects, Controller, Robot
//   right column (330 px)  Skin, Inspector, Parameters, View
//                          (with the Lesson open, the Controller heads the right column)
//   bottom, between them   Live plots
//   top, between them      Eyes (both eye images side by side, up to their own size)
//
// Each panel has a share of its column's height; when the open panels of a
// column ask for more than the column, their shares are scaled down (they scroll).
// Given the heights their contents ask for (`fit`, the window does so in a lesson), a
// panel that needs less than its share takes only that, and the others of its column
// share the rest. A panel that needs a least height to be legible (the inspector's plots)
// is held at it, in a lesson or not.
// Panels keep where the user moves them until the display size or the set of open
// panels changes, when they go back to their places.
#pragma once

#include <imgui.h>

#include <array>
#include <cstddef>
#include <optional>

namespace periskin::app {

enum class PanelId {
  Simulation,
  Objects,
  Robot,
  Skin,
  Inspector,
  Parameters,
  View,
  Plots,
  Controller,
  Connect,
  Lesson,
  Eyes
};
inline constexpr std::size_t kPanelCount = 12;

struct PanelRect {
  ImVec2 pos, size;
};
using PanelRects = std::array<std::optional<PanelRect>, kPanelCount>;
using OpenPanels = std::array<bool, kPanelCount>;
// The height (px) each panel's content asks for, its title bar and padding included; 0
// where it is not known, or where the panel fills what it gets (the inspector's plots).
using PanelHeights = std::array<float, kPanelCount>;

inline constexpr float kPanelMargin = 10.0f;
inline constexpr float kLeftColumnWidth = 340.0f;
inline constexpr float kRightColumnWidth = 330.0f;
// The Eyes panel: two 320 x 240 eye images side by side at most at their own size, and
// the height of what it shows besides them (mode, labels, legend, the track).
inline constexpr float kEyesImageWidth = 320.0f, kEyesImageHeight = 240.0f;
inline constexpr float kEyesChromeWidth = 28.0f, kEyesChromeHeight = 140.0f;

// The rectangles of the open panels on a display of `display` pixels whose bottom
// `status_bar` pixels are the status bar and whose top `menu_bar` pixels the menu.
// `scale` (projector mode) widens the columns. `least`: the height below which a panel's
// content is not legible (the inspector's plots, inspector_least_height), in a lesson or
// not; its column holds it there while the column can, as it holds every panel at 40 px.
PanelRects layout_panels(ImVec2 display, float status_bar, const OpenPanels& open,
                         float menu_bar = 0.0f, float scale = 1.0f,
                         const PanelHeights* fit = nullptr, const PanelHeights* least = nullptr);

// Before ImGui::Begin of a panel: its place from the layout of this frame, forced
// when `relayout` (see above), only the first time otherwise.
void place_panel(const PanelRects& rects, PanelId id, bool relayout);

}  // namespace periskin::app
