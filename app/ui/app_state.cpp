#include "app/ui/app_state.h"

#include <algorithm>

#include "core/error.h"
#include "render/camera_clamp.h"

namespace periskin::app {

AppState AppState::load(const std::filesystem::path& scene_file) {
  const RobotModel robot = RobotModel::icub_v2();
  return from_scene(load_scene(scene_file, robot));
}

namespace {
// The names a scene's [view] panels may use, the switch each opens and the placed panel it is
// (the help has no place of its own). The one table of panel names: the window layout file and
// the placement read it too.
struct PanelName {
  const char* name;
  bool UiState::*open;
  std::optional<PanelId> id;
};
constexpr PanelName kPanelNames[] = {
    {"robot", &UiState::robot_panel, PanelId::Robot},
    {"skin", &UiState::skin_panel, PanelId::Skin},
    {"view", &UiState::view_panel, PanelId::View},
    {"help", &UiState::help, std::nullopt},
    {"simulation", &UiState::simulation_panel, PanelId::Simulation},
    {"objects", &UiState::objects_panel, PanelId::Objects},
    {"inspector", &UiState::inspector_panel, PanelId::Inspector},
    {"plots", &UiState::plots_panel, PanelId::Plots},
    {"parameters", &UiState::parameters_panel, PanelId::Parameters},
    {"controller", &UiState::controller_panel, PanelId::Controller},
    {"lesson", &UiState::lesson_panel, PanelId::Lesson},
    {"connect", &UiState::connect_panel, PanelId::Connect},
    {"eyes", &UiState::eyes_panel, PanelId::Eyes},
};
static_assert(std::size(kPanelNames) == kPanelCount + 1, "every placed panel has a name");

const PanelName& entry_of(PanelId id) {
  for (const PanelName& p : kPanelNames)
    if (p.id == id) return p;
  throw Error("a panel without a name", {});
}
}  // namespace

bool UiState::*panel_switch(std::string_view name) {
  for (const PanelName& p : kPanelNames)
    if (name == p.name) return p.open;
  return nullptr;
}

const char* panel_name(PanelId id) {
  return entry_of(id).name;
}

bool UiState::*panel_open_flag(PanelId id) {
  return entry_of(id).open;
}

std::string panel_names() {
  std::string known;
  for (const PanelName& p : kPanelNames) known += (known.empty() ? "" : ", ") + std::string(p.name);
  return known;
}

namespace {
// The sections of the panels that fold, by the names [view] collapsed gives them.
constexpr const char* kSectionNames[] = {"skin.parts",       "skin.taxel",
                                         "skin.model_error", "skin.calibration",
                                         "parameters.rules", "parameters.files"};
}  // namespace

std::string section_names() {
  std::string known;
  for (const char* n : kSectionNames) known += (known.empty() ? "" : ", ") + std::string(n);
  return known;
}

void open_scene_panels(const SceneDescription& scene, UiState& ui) {
  for (const PanelName& p : kPanelNames) ui.*p.open = false;
  ui.collapsed_sections.clear();
  ui.sections_placed.clear();
  for (std::size_t i = 0; i < scene.view.collapsed.size(); ++i) {
    const std::string& name = scene.view.collapsed[i];
    if (std::find_if(std::begin(kSectionNames), std::end(kSectionNames),
                     [&](const char* n) { return name == n; }) == std::end(kSectionNames))
      throw Error("unknown section '" + name + "' (known: " + section_names() + ")",
                  scene.location_of("view.collapsed[" + std::to_string(i) + "]"));
    ui.collapsed_sections.insert(name);
  }
  for (std::size_t i = 0; i < scene.view.panels.size(); ++i) {
    const std::string& name = scene.view.panels[i];
    const auto open = panel_switch(name);
    if (!open)
      throw Error("unknown panel '" + name + "' (known: " + panel_names() + ")",
                  scene.location_of("view.panels[" + std::to_string(i) + "]"));
    ui.*open = true;
  }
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
  open_scene_panels(scene, s.ui);
  s.scene = std::move(scene);
  s.world = std::make_unique<World>(s.scene);
  s.view = ViewOptions::from_scene(s.scene);
  s.camera_preset = s.scene.camera.preset;
  s.camera = s.scene_camera();
  s.ui.parameters.edited = s.world->pps().params();
  if (!s.view.selected.empty())
    s.ui.objects.part = static_cast<int>(
        std::find(std::begin(kAllSkinParts), std::end(kAllSkinParts), s.view.selected.back().part) -
        std::begin(kAllSkinParts));
  s.ui.panels_visible = s.scene.view.ui;
  // A quirk of a file the scene reads stays readable for a while.
  if (!s.scene.warnings.empty()) s.message(s.scene.warnings.front().text(), 0.0, 10.0);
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

void AppState::keep_camera_clear(const SceneView& scene_view, double aspect) {
  std::vector<ViewShape> body;
  for (const ViewShape& s : scene_view.shapes)
    if (s.pick_id >= 0 && s.pick_id < kObjectPickBase) body.push_back(s);
  camera = keep_clear(camera, body, aspect);
}

RenderOptions AppState::render_options() const {
  RenderOptions o = ui.quality.options();
  o.taxel_scale = ui.taxel_scale;
  o.line_width = ui.line_width;
  return o;
}

}  // namespace periskin::app
