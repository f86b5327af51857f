#include "app/ui/interaction.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <ctime>

namespace periskin::app {

const std::vector<Shortcut>& shortcuts() {
  static const std::vector<Shortcut> list = {
      {"Left drag", "rotate the camera"},
      {"Right drag, Shift+Left drag", "pan the camera"},
      {"Scroll", "zoom"},
      {"Click a taxel", "select it (Ctrl+click: add to the selection)"},
      {"F1", "show or hide this help"},
      {"Tab", "show or hide the panels"},
      {"Ctrl+P", "save a screenshot (PNG in the current directory)"},
      {"Ctrl+A", "reset the camera to the scene's view"},
      {"[  ]", "previous / next camera preset"},
      {"H", "robot to the home posture"},
      {"F", "show or hide the receptive fields of the selected taxels"},
      {"Esc", "clear the selection"},
      {"Ctrl+Q", "quit"},
  };
  return list;
}

namespace {

bool pressed(int key) { return ImGui::IsKeyPressed(key, false); }

void cycle_preset(AppState& s, int step) {
  const auto& names = camera_preset_names();
  auto it = std::find(names.begin(), names.end(), s.camera_preset);
  const int n = static_cast<int>(names.size());
  int i = it == names.end() ? 0 : static_cast<int>(it - names.begin());
  i = ((i + step) % n + n) % n;
  s.set_camera_preset(names[static_cast<std::size_t>(i)]);
}

std::string screenshot_name() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  localtime_r(&t, &tm);
  char buf[64];
  std::strftime(buf, sizeof buf, "periskin-%Y%m%d-%H%M%S.png", &tm);
  return buf;
}

void handle_keys(AppState& s, double now, InteractionResult& r) {
  const ImGuiIO& io = ImGui::GetIO();
  if (pressed(GLFW_KEY_F1)) s.ui.help = !s.ui.help;
  if (io.KeyCtrl && pressed(GLFW_KEY_P)) s.screenshot_request = screenshot_name();
  if (io.KeyCtrl && pressed(GLFW_KEY_Q)) r.quit = true;
  if (io.WantTextInput) return;  // typing in a field: plain keys belong to it
  if (pressed(GLFW_KEY_TAB)) s.ui.panels_visible = !s.ui.panels_visible;
  if (io.KeyCtrl && pressed(GLFW_KEY_A)) {
    s.reset_camera();
    s.message("camera reset", now);
  }
  if (pressed(GLFW_KEY_LEFT_BRACKET)) cycle_preset(s, -1);
  if (pressed(GLFW_KEY_RIGHT_BRACKET)) cycle_preset(s, +1);
  if (!io.KeyCtrl && pressed(GLFW_KEY_H)) {
    s.world->set_posture("home");
    s.message("home posture", now);
  }
  if (!io.KeyCtrl && pressed(GLFW_KEY_F)) s.view.show_receptive_fields = !s.view.show_receptive_fields;
  if (pressed(GLFW_KEY_ESCAPE)) s.view.selected.clear();
}

void handle_mouse(AppState& s, int width, int height, double now) {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantCaptureMouse) return;
  const ImVec2 d = io.MouseDelta;
  const bool pan_drag = ImGui::IsMouseDown(1) || (ImGui::IsMouseDown(0) && io.KeyShift);
  if (ImGui::IsMouseDragging(0) && !io.KeyShift) s.camera.rotate(d.x, d.y);
  if (pan_drag && (ImGui::IsMouseDragging(0) || ImGui::IsMouseDragging(1))) s.camera.pan(d.x, d.y, height);
  if (io.MouseWheel != 0) s.camera.zoom(io.MouseWheel);

  // A click is a press and release that never became a drag.
  if (ImGui::IsMouseReleased(0) && !io.KeyShift) {
    const ImVec2 drag = ImGui::GetMouseDragDelta(0, 0.0f);
    if (drag.x * drag.x + drag.y * drag.y < io.MouseDragThreshold * io.MouseDragThreshold) {
      const Ray ray = s.camera.ray(io.MousePos.x, io.MousePos.y, width, height);
      const auto hit = pick_taxel(*s.world, s.view, ray.origin, ray.direction);
      if (hit) {
        if (!io.KeyCtrl) s.view.selected.clear();
        auto& sel = s.view.selected;
        if (std::find(sel.begin(), sel.end(), *hit) == sel.end()) sel.push_back(*hit);
        s.message("selected " + to_string(*hit), now);
      } else if (!io.KeyCtrl) {
        s.view.selected.clear();
      }
    }
  }
}

}  // namespace

InteractionResult handle_interaction(AppState& state, int width, int height, double now) {
  InteractionResult r;
  handle_keys(state, now, r);
  handle_mouse(state, width, height, now);
  return r;
}

}  // namespace periskin::app
