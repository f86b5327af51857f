// Everything the GUI shows and edits, shared by the window and headless runs:
// the World, what is drawn (ViewOptions), the camera and the UI's own state.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "render/camera.h"
#include "sim/scene.h"
#include "sim/view_builder.h"
#include "sim/world.h"

namespace periskin::app {

struct UiState {
  bool panels_visible = true;  // Tab
  bool robot_panel = true;
  bool skin_panel = true;
  bool view_panel = true;
  bool help = false;           // F1
  std::string status;          // last message for the status bar
  double status_until = 0;     // wall time (s) until which the status message shows
  std::string renderer;        // GL context description, for the status bar
  bool headless = false;       // no window: the status bar shows no fps
  // Display size the panels were last laid out for; a new size lays them out again.
  float layout_width = 0, layout_height = 0;
  double fps = 0;
  // Skin panel: position-file import/export fields.
  char position_file[512] = "";
  int position_file_part = 1;  // index into kAllSkinParts
};

struct AppState {
  SceneDescription scene;
  std::unique_ptr<World> world;
  ViewOptions view;
  Camera camera;
  std::string camera_preset = "front";
  UiState ui;
  std::optional<std::filesystem::path> screenshot_request;  // set by Ctrl+P, taken by the frame loop

  // Loads a scene file; throws Error (file:line:col) when it is malformed.
  static AppState load(const std::filesystem::path& scene_file);
  static AppState from_scene(SceneDescription scene);

  // The camera the scene asks for (preset, then its overrides).
  Camera scene_camera() const;
  void reset_camera();
  void set_camera_preset(const std::string& name);  // unknown names are ignored
  void message(const std::string& text, double now, double seconds = 4.0);
};

}  // namespace periskin::app
