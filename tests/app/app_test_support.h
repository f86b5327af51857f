// Shared by the GUI's tests that need no GL: an AppState from a scene written in
// the test, and an ImGui context (the app's fonts and style, a built font atlas,
// no renderer backend: ImGui's core runs alone) in which frames are run with
// scripted keys and mouse.
#pragma once

#include <imgui.h>

#include <cfloat>
#include <functional>
#include <string>

#include "app/ui/app_state.h"
#include "app/ui/imgui_setup.h"
#include "robot/robot_model.h"

namespace periskin::testing {

// A scene from TOML text (the procedural skin; nothing read from disk).
inline app::AppState app_state(const std::string& toml) {
  static const RobotModel robot = RobotModel::icub_v2();
  return app::AppState::from_scene(parse_scene(toml, "test-scene.toml", robot));
}

class ImGuiFrames {
 public:
  explicit ImGuiFrames(ImVec2 display = ImVec2(1280, 720)) {
    ctx_ = app::create_imgui_context();
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = display;
    io.DeltaTime = 1.0f / 60.0f;
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
    io.MousePos = ImVec2(-FLT_MAX, -FLT_MAX);
  }
  ~ImGuiFrames() { ImGui::DestroyContext(ctx_); }
  ImGuiFrames(const ImGuiFrames&) = delete;
  ImGuiFrames& operator=(const ImGuiFrames&) = delete;

  // One frame: `body` runs between NewFrame and Render. Keys listed in `keys` are
  // held down during this frame only (pressed at its start).
  void frame(const std::function<void()>& body) {
    ImGui::NewFrame();
    body();
    ImGui::Render();
  }
  // Presses `key` (a GLFW key code, as the GLFW backend reports them) for one frame.
  void press(int key, const std::function<void()>& body, bool ctrl = false, bool shift = false) {
    ImGuiIO& io = ImGui::GetIO();
    io.KeysDown[key] = true;
    io.KeyCtrl = ctrl;
    io.KeyShift = shift;
    frame(body);
    io.KeysDown[key] = false;
    io.KeyCtrl = io.KeyShift = false;
    frame([] {});  // released
  }

 private:
  ImGuiContext* ctx_ = nullptr;
};

}  // namespace periskin::testing
