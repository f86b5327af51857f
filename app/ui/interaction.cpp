#include "app/ui/interaction.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <ctime>

#include "app/ui/object_gestures.h"
#include "app/ui/panels.h"
#include "app/ui/user_actions.h"

namespace periskin::app {

const std::vector<Shortcut>& shortcuts() {
  static const std::vector<Shortcut> list = {
      {"Left drag", "rotate the camera"},
      {"Right drag, Shift+Left drag", "pan the camera"},
      {"Scroll", "zoom"},
      {"Click a taxel", "select and inspect it (Ctrl+click: add to the selection)"},
      {"Ctrl+Left drag an object", "grab it and move it (released on mouse up, keeps its speed)"},
      {"T, Ctrl+Right click", "throw an object from the camera at the point under the mouse"},
      {"A", "approach the inspected taxel (or the Objects panel's part)"},
      {"S", "start or stop a shower of approaches"},
      {"Delete, Backspace", "remove all objects"},
      {"Space", "pause or run the simulation"},
      {"Right arrow", "one step of 1 ms (Shift: 50 ms)"},
      {"+  -", "faster / slower (0.1x to 10x)"},
      {"L", "learning on or off"},
      {"M", "controller mode: off, avoid, reach (Controller panel)"},
      {"P", "pin the inspected taxel to the live plots, or unpin it"},
      {"F1", "show or hide this help"},
      {"F2 ... F10",
       "Simulation, Objects, Inspector, Plots, Parameters, Robot, Skin, View, Controller panel"},
      {"Ctrl+K", "Connect panel (the robot or the log the World runs on)"},
      {"Ctrl+E", "Eyes panel (both eye images with what the stereo pipeline sees)"},
      {"V", "perception: the oracle or the robot's own eyes (the learned counts stay)"},
      {"Tab", "show or hide the panels"},
      {"Ctrl+P", "save a screenshot (PNG in the current directory)"},
      {"Ctrl+A", "reset the camera to the scene's view"},
      {"[  ]", "previous / next camera preset"},
      {"H", "robot to the home posture"},
      {"F", "show or hide the receptive fields of the selected taxels"},
      {"Esc", "clear the selection"},
      {"N, B", "lesson: next step (once its check holds; Shift+N skips) / back"},
      {"Ctrl+R", "lesson: restart it"},
      {"F11", "projector mode: larger UI, thicker lines, a colour-blind safe palette"},
      {"F12", "start or stop a video of the window (View panel: of the 3D view alone)"},
      {"Ctrl+Q", "quit (the learned representation is autosaved)"},
  };
  return list;
}

namespace {

bool pressed(int key) {
  return ImGui::IsKeyPressed(key, false);
}

void cycle_preset(AppState& s, int step) {
  const auto& names = camera_preset_names();
  auto it = std::find(names.begin(), names.end(), s.camera_preset);
  const int n = static_cast<int>(names.size());
  int i = it == names.end() ? 0 : static_cast<int>(it - names.begin());
  i = ((i + step) % n + n) % n;
  s.set_camera_preset(names[static_cast<std::size_t>(i)]);
}


void toggle_panels(AppState& s) {
  struct Key {
    int key;
    bool UiState::*panel;
  };
  static constexpr Key kPanelKeys[] = {
      {GLFW_KEY_F2, &UiState::simulation_panel},  {GLFW_KEY_F3, &UiState::objects_panel},
      {GLFW_KEY_F4, &UiState::inspector_panel},   {GLFW_KEY_F5, &UiState::plots_panel},
      {GLFW_KEY_F6, &UiState::parameters_panel},  {GLFW_KEY_F7, &UiState::robot_panel},
      {GLFW_KEY_F8, &UiState::skin_panel},        {GLFW_KEY_F9, &UiState::view_panel},
      {GLFW_KEY_F10, &UiState::controller_panel},
  };
  for (const Key& k : kPanelKeys)
    if (pressed(k.key)) {
      bool& on = s.ui.*k.panel;
      on = !on;
      if (on) s.ui.panels_visible = true;
    }
}

void handle_keys(AppState& s, int width, int height, double now, InteractionResult& r) {
  const ImGuiIO& io = ImGui::GetIO();
  if (pressed(GLFW_KEY_F1)) s.ui.help = !s.ui.help;
  toggle_panels(s);
  if (io.KeyCtrl && pressed(GLFW_KEY_P)) s.screenshot_request = timestamped_name("png");
  if (io.KeyCtrl && pressed(GLFW_KEY_Q)) r.quit = true;
  if (pressed(GLFW_KEY_F11)) toggle_projector(s, now);
  if (pressed(GLFW_KEY_F12)) s.ui.record_request = true;
  if (io.KeyCtrl && pressed(GLFW_KEY_K)) {
    s.ui.connect_panel = !s.ui.connect_panel;
    if (s.ui.connect_panel) s.ui.panels_visible = true;
  }
  if (io.KeyCtrl && pressed(GLFW_KEY_E)) {
    s.ui.eyes_panel = !s.ui.eyes_panel;
    if (s.ui.eyes_panel) s.ui.panels_visible = true;
  }
  if (io.WantTextInput) return;  // typing in a field: plain keys belong to it
  if (pressed(GLFW_KEY_TAB)) s.ui.panels_visible = !s.ui.panels_visible;
  if (io.KeyCtrl && pressed(GLFW_KEY_A)) {
    s.reset_camera();
    s.message("camera reset", now);
  }
  if (pressed(GLFW_KEY_LEFT_BRACKET)) cycle_preset(s, -1);
  if (pressed(GLFW_KEY_RIGHT_BRACKET)) cycle_preset(s, +1);
  if (!io.KeyCtrl && pressed(GLFW_KEY_H)) {
    set_posture(s, "home", now);
  }
  if (!io.KeyCtrl && pressed(GLFW_KEY_F))
    s.view.show_receptive_fields = !s.view.show_receptive_fields;
  if (pressed(GLFW_KEY_ESCAPE)) s.view.selected.clear();

  if (pressed(GLFW_KEY_SPACE)) toggle_pause(s, now);
  if (ImGui::IsKeyPressed(GLFW_KEY_RIGHT, true)) step_ticks(s, io.KeyShift ? 50 : 1);
  if (pressed(GLFW_KEY_EQUAL) || pressed(GLFW_KEY_KP_ADD)) speed_up(s, now);
  if (pressed(GLFW_KEY_MINUS) || pressed(GLFW_KEY_KP_SUBTRACT)) slow_down(s, now);
  if (pressed(GLFW_KEY_DELETE) || pressed(GLFW_KEY_BACKSPACE)) clear_objects(s, now);
  if (!io.KeyCtrl && pressed(GLFW_KEY_L)) toggle_learning(s, now);
  if (!io.KeyCtrl && pressed(GLFW_KEY_M)) cycle_control_mode(s, now);
  if (!io.KeyCtrl && pressed(GLFW_KEY_V)) toggle_perception_mode(s, now);
  if (!io.KeyCtrl && pressed(GLFW_KEY_A)) approach(s, now);
  if (!io.KeyCtrl && pressed(GLFW_KEY_S)) toggle_shower(s, now);
  if (!io.KeyCtrl && pressed(GLFW_KEY_N)) lesson_next(s, now, io.KeyShift);
  if (!io.KeyCtrl && pressed(GLFW_KEY_B)) lesson_back(s, now);
  if (io.KeyCtrl && pressed(GLFW_KEY_R)) lesson_restart(s, now);
  if (!io.KeyCtrl && pressed(GLFW_KEY_P)) {
    if (const auto t = s.inspected())
      toggle_pin(s, *t, now);
    else
      s.message("select a taxel first (click it), then P pins it", now);
  }
  // A throw aims at what is under the pointer, so only while it is over the 3D view.
  if (!io.KeyCtrl && pressed(GLFW_KEY_T) && !io.WantCaptureMouse && ImGui::IsMousePosValid())
    throw_along(s, s.camera.ray(io.MousePos.x, io.MousePos.y, width, height), now);
}

// Ctrl+left press on an object grabs it; it follows the pointer until the button is up.
// Returns true while an object is held (the camera then stays put).
bool handle_drag(AppState& s, int width, int height) {
  const ImGuiIO& io = ImGui::GetIO();
  World& world = *s.world;
  if (s.ui.drag) {
    if (!ImGui::IsMouseDown(0) || !world.object(s.ui.drag->object)) {
      release_drag(s);
      return true;  // the release of a drag is no click
    }
    const Ray ray = s.camera.ray(io.MousePos.x, io.MousePos.y, width, height);
    if (const auto p = intersect({s.ui.drag->plane_point, s.ui.drag->plane_normal}, ray))
      drag_object(s, s.ui.drag->object, *p);
    return true;
  }
  if (io.WantCaptureMouse || !io.KeyCtrl || !ImGui::IsMouseClicked(0)) return false;
  const Ray ray = s.camera.ray(io.MousePos.x, io.MousePos.y, width, height);
  const auto id = world.pick_object(ray.origin, ray.direction);
  if (!id) return false;
  const auto o = world.object(*id);
  if (!o) return false;
  const DragPlane plane = drag_plane(s.camera, o->pose.translation());
  s.ui.drag = ObjectDrag{*id, plane.point, plane.normal};
  drag_object(s, *id, o->pose.translation());
  return true;
}

void handle_mouse(AppState& s, int width, int height, double now) {
  const ImGuiIO& io = ImGui::GetIO();
  if (handle_drag(s, width, height)) return;
  if (io.WantCaptureMouse) return;
  if (io.KeyCtrl && ImGui::IsMouseReleased(1)) {  // Ctrl+right click (not a pan): throw
    const ImVec2 drag = ImGui::GetMouseDragDelta(1, 0.0f);
    if (drag.x * drag.x + drag.y * drag.y < io.MouseDragThreshold * io.MouseDragThreshold)
      throw_along(s, s.camera.ray(io.MousePos.x, io.MousePos.y, width, height), now);
  }
  const ImVec2 d = io.MouseDelta;
  const bool pan_drag = ImGui::IsMouseDown(1) || (ImGui::IsMouseDown(0) && io.KeyShift);
  if (ImGui::IsMouseDragging(0) && !io.KeyShift) s.camera.rotate(d.x, d.y);
  if (pan_drag && (ImGui::IsMouseDragging(0) || ImGui::IsMouseDragging(1)))
    s.camera.pan(d.x, d.y, height);
  if (io.MouseWheel != 0) s.camera.zoom(io.MouseWheel);

  // A click is a press and release that never became a drag.
  if (ImGui::IsMouseReleased(0) && !io.KeyShift) {
    const ImVec2 drag = ImGui::GetMouseDragDelta(0, 0.0f);
    if (drag.x * drag.x + drag.y * drag.y < io.MouseDragThreshold * io.MouseDragThreshold) {
      const Ray ray = s.camera.ray(io.MousePos.x, io.MousePos.y, width, height);
      const auto hit = pick_taxel(*s.world, s.view, ray.origin, ray.direction);
      if (hit) {
        select_taxel(s, *hit, io.KeyCtrl, now);
      } else if (!io.KeyCtrl) {
        s.view.selected.clear();
      }
    }
  }
}

}  // namespace

InteractionResult handle_interaction(AppState& state, int width, int height, double now) {
  InteractionResult r;
  handle_keys(state, width, height, now, r);
  handle_mouse(state, width, height, now);
  return r;
}

std::string timestamped_name(std::string_view extension) {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  localtime_r(&t, &tm);
  char buf[64];
  std::strftime(buf, sizeof buf, "periskin-%Y%m%d-%H%M%S", &tm);
  return std::string(buf) + "." + std::string(extension);
}

}  // namespace periskin::app
