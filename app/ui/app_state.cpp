#include "app/ui/app_state.h"

#include "core/error.h"

#include <algorithm>

namespace periskin::app {

AppState AppState::load(const std::filesystem::path& scene_file) {
  const RobotModel robot = RobotModel::icub_v2();
  return from_scene(load_scene(scene_file, robot));
}

AppState AppState::from_scene(SceneDescription scene) {
  AppState s;
  if (!periskin::camera_preset(scene.camera.preset)) {
    std::string names;
    for (const auto& n : camera_preset_names()) names += (names.empty() ? "" : ", ") + n;
    SourceLocation where = scene.camera.preset_location;
    if (where.file.empty()) where.file = scene.file.string();
    throw Error("unknown camera preset '" + scene.camera.preset + "' (known: " + names + ")",
                where);
  }
  s.scene = std::move(scene);
  s.world = std::make_unique<World>(s.scene);
  s.view = ViewOptions::from_scene(s.scene);
  s.camera_preset = s.scene.camera.preset;
  s.camera = s.scene_camera();
  const auto& panels = s.scene.view.panels;
  auto has = [&](const char* p) {
    return std::find(panels.begin(), panels.end(), p) != panels.end();
  };
  s.ui.robot_panel = has("robot");
  s.ui.skin_panel = has("skin");
  s.ui.view_panel = has("view");
  s.ui.simulation_panel = has("simulation");
  s.ui.objects_panel = has("objects");
  s.ui.inspector_panel = has("inspector");
  s.ui.plots_panel = has("plots");
  s.ui.parameters_panel = has("parameters");
  s.ui.controller_panel = has("controller");
  s.ui.help = has("help");
  s.ui.parameters.edited = s.world->pps().params();
  if (!s.view.selected.empty())
    s.ui.objects.part = static_cast<int>(
        std::find(std::begin(kAllSkinParts), std::end(kAllSkinParts), s.view.selected.back().part) -
        std::begin(kAllSkinParts));
  s.ui.panels_visible = s.scene.view.ui;
  return s;
}

Camera AppState::scene_camera() const {
  Camera c = *periskin::camera_preset(scene.camera.preset);
  const auto& spec = scene.camera;
  if (spec.azimuth) c.azimuth = *spec.azimuth;
  if (spec.elevation) c.elevation = *spec.elevation;
  if (spec.distance) c.distance = *spec.distance;
  if (spec.fovy) c.fovy = *spec.fovy;
  if (spec.target) c.target = *spec.target;
  return c;
}

void AppState::reset_camera() {
  camera = scene_camera();
  camera_preset = scene.camera.preset;
}

void AppState::set_camera_preset(const std::string& name) {
  if (auto c = periskin::camera_preset(name)) {
    camera = *c;
    camera_preset = name;
  }
}

std::optional<TaxelRef> AppState::inspected() const {
  if (view.selected.empty()) return std::nullopt;
  return view.selected.back();
}

void AppState::message(const std::string& text, double now, double seconds) {
  ui.status = text;
  ui.status_until = now + seconds;
}

RenderOptions AppState::render_options() const {
  RenderOptions o = ui.quality.options();
  o.taxel_scale = ui.taxel_scale;
  o.line_width = ui.line_width;
  return o;
}

}  // namespace periskin::app
