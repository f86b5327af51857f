// [SECTION] Layout
// [SECTION] Robot panel     joint sliders and posture presets
// [SECTION] Skin panel      parts, receptive fields, selected taxel, position files
// [SECTION] View panel      camera and what is drawn
// [SECTION] Status bar and help
#include "app/ui/panels.h"

#include <imgui.h>
#include <imgui_internal.h>  // the content height of a panel (ImGuiWindow::ContentSize)

#include <array>
#include <cmath>
#include <cstdio>
#include <utility>

#include "app/ui/imgui_setup.h"
#include "app/ui/interaction.h"
#include "app/ui/lesson_runner.h"
#include "app/ui/panel_layout.h"
#include "app/ui/user_actions.h"
#include "core/error.h"
#include "perception/stereo_perception.h"
#include "sim/scene_check.h"
#include "skin/position_file.h"

namespace periskin::app {

// ---- [SECTION] Layout --------------------------------------------------------------------------
namespace {
constexpr float kLeftWidth = kLeftColumnWidth;
PanelRects g_rects;
bool g_relayout = true;
std::array<ImGuiWindow*, kPanelCount> g_measured{};  // this frame's panels of fixed content

std::string fmt_vec(const Vec3& v, const char* unit_fmt = "%+.3f") {
  char buf[96];
  std::string f = std::string("(") + unit_fmt + ", " + unit_fmt + ", " + unit_fmt + ")";
  std::snprintf(buf, sizeof buf, f.c_str(), v.x(), v.y(), v.z());
  return buf;
}

OpenPanels open_panels(const UiState& ui) {
  OpenPanels o{};
  for (std::size_t i = 0; i < kPanelCount; ++i)
    o[i] = ui.*panel_open_flag(static_cast<PanelId>(i)) && ui.panels_visible;
  return o;
}

// The panels whose content has a height of its own (no plot or list that fills the panel,
// no text that changes from step to step, as the lesson's).
bool fits_its_content(PanelId id) {
  switch (id) {
    case PanelId::Skin:
    case PanelId::Parameters:
    case PanelId::View:
    case PanelId::Objects:
    case PanelId::Controller:
    case PanelId::Connect:
    case PanelId::Robot:
      return true;
    default:
      return false;
  }
}

// The layout is untouched while every open panel stands where the last one put it.
bool layout_untouched(const UiState& ui, const OpenPanels& open) {
  for (std::size_t i = 0; i < kPanelCount; ++i) {
    if (!open[i] || !ui.laid_rects[i] || !ui.drawn_rects[i]) continue;
    const PanelRect& a = *ui.laid_rects[i];
    const PanelRect& b = *ui.drawn_rects[i];
    // ImGui keeps whole pixels of what it was given.
    if (std::abs(a.pos.x - b.pos.x) >= 1 || std::abs(a.pos.y - b.pos.y) >= 1 ||
        std::abs(a.size.x - b.size.x) >= 1 || std::abs(a.size.y - b.size.y) >= 1)
      return false;
  }
  return true;
}

unsigned mask_of(const OpenPanels& o) {
  unsigned m = 0;
  for (std::size_t i = 0; i < o.size(); ++i)
    if (o[i]) m |= 1u << i;
  return m;
}
}  // namespace

float status_bar_height() {
  return ImGui::GetFrameHeight() + 8.0f;
}

void place(PanelId id) {
  place_panel(g_rects, id, g_relayout);
}

namespace {
UiState* g_ui = nullptr;  // the UI draw_panels draws, for begin_panel
}  // namespace

bool begin_panel(PanelId id, const char* title, bool* open) {
  place(id);
  const auto i = static_cast<std::size_t>(id);
  if (g_ui) {
    // A restored layout's rectangle, once, on the display it was saved on.
    auto& restored = g_ui->restore_rects[i];
    const ImVec2 d = ImGui::GetIO().DisplaySize;
    if (restored && d.x == g_ui->restore_display.x && d.y == g_ui->restore_display.y) {
      ImGui::SetNextWindowPos(restored->pos, ImGuiCond_Always);
      ImGui::SetNextWindowSize(restored->size, ImGuiCond_Always);
    }
    restored.reset();
  }
  const bool shown = ImGui::Begin(title, open, ImGuiWindowFlags_NoSavedSettings);
  if (g_ui) g_ui->drawn_rects[i] = PanelRect{ImGui::GetWindowPos(), ImGui::GetWindowSize()};
  // The panels of fixed content say how tall it is once drawn (draw_panels reads it).
  if (g_ui) g_measured[i] = shown && fits_its_content(id) ? ImGui::GetCurrentWindow() : nullptr;
  if (shown) return true;
  ImGui::End();
  return false;
}

void next_section_open(UiState& ui, const char* name, bool open_by_default) {
  if (!ui.sections_placed.insert(name).second) return;
  ImGui::SetNextItemOpen(open_by_default && !ui.collapsed_sections.count(name), ImGuiCond_Always);
}

ImVec4 item_rect() {
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  return ImVec4(a.x, a.y, b.x, b.y);
}

void draw_panels(AppState& state, double now) {
  const ImVec2 d = ImGui::GetIO().DisplaySize;
  const OpenPanels open = open_panels(state.ui);
  // Projector mode lays the panels out again too (wider columns).
  const unsigned mask = mask_of(open) | (state.ui.projector ? 1u << 31 : 0u);
  g_relayout = d.x != state.ui.layout_width || d.y != state.ui.layout_height ||
               mask != state.ui.open_panels_mask;
  // In a lesson the panels take the height of their content, so that what a step asks
  // about shows whole: the layout follows their contents while the user leaves it alone.
  const bool fit = open[static_cast<std::size_t>(PanelId::Lesson)];
  PanelHeights wanted{};
  if (fit)
    for (std::size_t i = 0; i < kPanelCount; ++i)
      if (open[i]) wanted[i] = state.ui.content_heights[i];
  if (fit && wanted != state.ui.laid_heights && layout_untouched(state.ui, open)) g_relayout = true;
  state.ui.laid_heights = wanted;
  state.ui.layout_width = d.x;
  state.ui.layout_height = d.y;
  state.ui.open_panels_mask = mask;
  // In a lesson or not, the inspector keeps the height at which its plots are legible.
  const float scale = state.ui.projector ? kProjectorScale : 1.0f;
  PanelHeights least{};
  if (open[static_cast<std::size_t>(PanelId::Inspector)])
    least[static_cast<std::size_t>(PanelId::Inspector)] =
        inspector_least_height(kRightColumnWidth * scale);
  g_rects = layout_panels(d, status_bar_height(), open, menu_bar_height(), scale,
                          fit ? &wanted : nullptr, &least);
  state.ui.laid_rects = g_rects;
  g_ui = &state.ui;
  g_measured = {};
  state.ui.drawn_rects = {};
  draw_menu_bar(state, now);
  update_lesson(state);
  if (state.ui.panels_visible) {
    if (state.ui.lesson_panel) draw_lesson_panel(state, now);
    if (state.ui.connect_panel) draw_connect_panel(state, now);
    if (state.ui.simulation_panel) draw_simulation_panel(state, now);
    if (state.ui.objects_panel) draw_objects_panel(state, now);
    if (state.ui.controller_panel) draw_controller_panel(state, now);
    if (state.ui.robot_panel) draw_robot_panel(state, now);
    if (state.ui.skin_panel) draw_skin_panel(state, now);
    if (state.ui.inspector_panel) draw_inspector_panel(state, now);
    if (state.ui.parameters_panel) draw_parameters_panel(state, now);
    if (state.ui.view_panel) draw_view_panel(state, now);
    if (state.ui.plots_panel) draw_plots_panel(state, now);
    if (state.ui.eyes_panel) draw_eyes_panel(state, now);
  }
  // The height each panel of fixed content asked for this frame (its content, title bar and
  // padding), for the next frame's layout in a lesson.
  for (std::size_t i = 0; i < kPanelCount; ++i)
    if (const ImGuiWindow* w = std::exchange(g_measured[i], nullptr))
      state.ui.content_heights[i] = std::ceil(w->DC.CursorMaxPos.y - w->DC.CursorStartPos.y +
                                              2 * w->WindowPadding.y + w->TitleBarHeight());
  draw_status_bar(state, now);
  if (state.ui.help) draw_help(state);
  draw_parameter_modals(state, now);
  g_ui = nullptr;
}

// ---- [SECTION] Robot panel ---------------------------------------------------------------------
namespace {
struct JointGroup {
  const char* title;
  int first, count;
};
constexpr JointGroup kGroups[] = {
    {"Torso", kTorsoPitch, 3},
    {"Left arm", kLeftShoulderPitch, 7},
    {"Right arm", kRightShoulderPitch, 7},
    {"Head and eyes", kNeckPitch, 6},
};
}  // namespace

void draw_robot_panel(AppState& state, double now) {
  if (!begin_panel(PanelId::Robot, "Robot", &state.ui.robot_panel)) return;
  World& world = *state.world;
  const RobotModel& robot = world.robot();

  ImGui::TextDisabled("Postures");
  int n = 0;
  for (const auto& [name, q] : robot.postures()) {
    if (n++ % 3 != 0) ImGui::SameLine();
    if (ImGui::Button(name.c_str(), ImVec2((kLeftWidth - 40) / 3, 0))) {
      set_posture(state, name, now);
    }
  }
  ImGui::Separator();

  JointVector q = world.joints();
  bool changed = false;
  for (const JointGroup& g : kGroups) {
    if (!ImGui::CollapsingHeader(g.title, ImGuiTreeNodeFlags_DefaultOpen)) continue;
    ImGui::PushID(g.title);
    for (int j = g.first; j < g.first + g.count; ++j) {
      const JointInfo& info = robot.joints()[static_cast<std::size_t>(j)];
      float deg = static_cast<float>(rad2deg(q[j]));
      ImGui::SetNextItemWidth(kLeftWidth * 0.55f);
      if (ImGui::SliderFloat(info.name.c_str(), &deg, static_cast<float>(rad2deg(info.min)),
                             static_cast<float>(rad2deg(info.max)), "%.1f deg")) {
        q[j] = deg2rad(deg);
        changed = true;
      }
    }
    ImGui::PopID();
  }
  if (changed) set_joints(state, q);
  ImGui::End();
}

// ---- [SECTION] Skin panel ----------------------------------------------------------------------
namespace {
void selected_taxel_details(const AppState& state, const TaxelRef& ref) {
  const World& world = *state.world;
  const SkinPart* part = world.skin().find(ref.part);
  const Taxel* t = world.find_taxel(ref);
  if (!part || !t) return;
  const Vec3 p = world.taxel_position(*part, *t);
  const Vec3 nrm = world.taxel_normal(*part, *t);
  if (ImGui::BeginTable(("taxel" + to_string(ref)).c_str(), 2, ImGuiTableFlags_SizingFixedFit)) {
    auto row = [](const char* k, const std::string& v) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextDisabled("%s", k);
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(v.c_str());
    };
    row("part", part->name + "  (skinPart " + std::to_string(static_cast<int>(part->id)) + ")");
    row("slot id", std::to_string(t->slot));
    row("triangle", std::to_string(SkinPart::triangle_of(t->slot)) + "  (slot " +
                        std::to_string(t->slot % 12) + " of 12)");
    row("virtual taxel", t->representative >= 0 ? std::to_string(t->representative) : "none");
    row("position (link)", fmt_vec(t->position));
    row("position (root)", fmt_vec(p));
    row("normal (root)", fmt_vec(nrm, "%+.2f"));
    row("link", part->link);
    ImGui::EndTable();
  }
}
}  // namespace

void draw_skin_panel(AppState& state, double now) {
  if (!begin_panel(PanelId::Skin, "Skin", &state.ui.skin_panel)) return;
  World& world = *state.world;
  ViewOptions& view = state.view;

  if (ImGui::SmallButton("all"))
    view.visible_parts.insert(std::begin(kAllSkinParts), std::end(kAllSkinParts));
  ImGui::SameLine();
  if (ImGui::SmallButton("none")) view.visible_parts.clear();
  ImGui::SameLine();
  // The parts' table and the selected taxel's details fold (a lesson that does not use
  // them keeps them closed: [view] collapsed).
  constexpr ImGuiTreeNodeFlags kFold = ImGuiTreeNodeFlags_NoTreePushOnOpen;
  next_section_open(state.ui, "skin.parts", true);
  const bool parts_open = ImGui::TreeNodeEx("parts", kFold, "%d taxels in %zu parts",
                                            world.skin().total_taxels(), world.skin().parts().size());
  if (parts_open &&
      ImGui::BeginTable("parts", 3, ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_RowBg)) {
    for (const SkinPart& part : world.skin().parts()) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      bool on = view.visible_parts.count(part.id) > 0;
      if (ImGui::Checkbox(part.name.c_str(), &on)) {
        if (on)
          view.visible_parts.insert(part.id);
        else
          view.visible_parts.erase(part.id);
      }
      ImGui::TableNextColumn();
      ImGui::Text("%3zu taxels", part.taxels.size());
      ImGui::TableNextColumn();
      ImGui::TextDisabled("%2zu virtual%s", part.virtual_taxels.size(),
                          part.source == "procedural" ? "" : " (file)");
      if (ImGui::IsItemHovered())
        ImGui::SetTooltip("%s",
                          part.source == "procedural" ? "procedural layout" : part.source.c_str());
    }
    ImGui::EndTable();
  }
  ImGui::Checkbox("Receptive fields of the selection (F)", &view.show_receptive_fields);

  ImGui::Separator();
  if (view.selected.empty()) {
    ImGui::TextDisabled("Click a taxel to select it.");
  } else {
    next_section_open(state.ui, "skin.taxel", true);
    const bool details = ImGui::TreeNodeEx("taxel", kFold, "Selected: %zu taxel%s",
                                           view.selected.size(), view.selected.size() > 1 ? "s" : "");
    ImGui::SameLine();
    if (ImGui::SmallButton("clear")) view.selected.clear();
    if (details && !view.selected.empty()) selected_taxel_details(state, view.selected.back());
  }

  ImGui::Separator();
  next_section_open(state.ui, "skin.model_error", state.lesson != nullptr);
  if (ImGui::CollapsingHeader("Model error (what the robot believes)")) {
    if (view.selected.empty()) {
      ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
      ImGui::TextWrapped("Select a taxel: its part's skin moves along its normal.");
      ImGui::PopStyleColor();
    } else {
      float cm = static_cast<float>(skin_offset(state) * 100.0);
      ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.55f);
      if (ImGui::SliderFloat("believed offset", &cm, -8.0f, 8.0f, "%+.1f cm"))
        set_skin_offset(state, cm / 100.0, now);
      ImGui::SameLine();
      if (ImGui::SmallButton("true")) set_belief(state, BodyErrors{}, now);
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("the true calibration: no model error");
    }
  }
  next_section_open(state.ui, "skin.calibration", false);
  if (ImGui::CollapsingHeader("Calibration (skinGui position files)")) {
    const auto& ids = kAllSkinParts;
    ImGui::SetNextItemWidth(120);
    ImGui::Combo(
        "part", &state.ui.position_file_part,
        [](void*, int i, const char** out) {
          *out = skin_part_name(kAllSkinParts[i]).data();
          return true;
        },
        nullptr, static_cast<int>(std::size(ids)));
    ImGui::SetNextItemWidth(-1);
    ImGui::InputTextWithHint("##file", "positions/left_forearm_V2.txt", state.ui.position_file,
                             sizeof state.ui.position_file);
    const SkinPartId id = ids[static_cast<std::size_t>(state.ui.position_file_part)];
    if (ImGui::Button("Import")) {
      try {
        note_unrecorded(state, "a skin position file");
        SkinPart part = read_skin_position_file(state.ui.position_file, id);
        std::vector<Warning> warnings;
        drop_unplaceable_representatives(part, {}, &warnings);
        world.replace_skin_part(std::move(part));
        std::string text = "imported " + std::string(state.ui.position_file);
        for (const Warning& w : warnings) text += "; " + w.message;
        state.message(text, now, warnings.empty() ? 4.0 : 10.0);
      } catch (const Error& e) {
        state.message(e.what(), now, 10.0);
      }
    }
    ImGui::SameLine();
    if (ImGui::Button("Export")) {
      try {
        if (const SkinPart* part = world.skin().find(id))
          write_skin_position_file(state.ui.position_file, *part);
        state.message("exported " + std::string(state.ui.position_file), now);
      } catch (const Error& e) {
        state.message(e.what(), now, 10.0);
      }
    }
  }
  ImGui::End();
}

// ---- [SECTION] View panel ----------------------------------------------------------------------
namespace {
// What the robot believes beside the truth (sim/view_ghosts.h): auto shows it only where
// they differ, so an exact oracle's view stays as it is.
void ghosts_combo(AppState& state) {
  ImGui::SameLine();
  ImGui::SetNextItemWidth(58);
  GhostMode& mode = state.view.ghosts;
  if (ImGui::BeginCombo("ghosts", to_string(mode))) {
    for (GhostMode m : {GhostMode::Auto, GhostMode::On, GhostMode::Off})
      if (ImGui::Selectable(to_string(m), m == mode)) mode = m;
    ImGui::EndCombo();
  }
  if (ImGui::IsItemHovered()) {
    const GhostsShown shown = ghosts_shown(*state.world, mode);
    ImGui::SetTooltip(
        "what the robot believes, beside the truth:\n"
        "magenta: each object where it is perceived (the Eyes panel's estimate)\n"
        "blue: the arm, taxels and cameras where the robot believes them\n"
        "auto: only where belief and truth differ (now: %s)",
        shown.objects && shown.body ? "objects and body"
        : shown.objects             ? "objects"
        : shown.body                ? "body"
                                    : "none");
  }
}
}  // namespace

void draw_view_panel(AppState& state, double now) {
  if (!begin_panel(PanelId::View, "View", &state.ui.view_panel)) return;
  ImGui::SetNextItemWidth(150);
  if (ImGui::BeginCombo("camera", state.camera_preset.c_str())) {
    for (const auto& name : camera_preset_names())
      if (ImGui::Selectable(name.c_str(), name == state.camera_preset))
        state.set_camera_preset(name);
    ImGui::EndCombo();
  }
  ImGui::SameLine();
  if (ImGui::Button("reset")) {
    state.reset_camera();
    state.message("camera reset", now);
  }
  float fov = static_cast<float>(rad2deg(state.camera.fovy));
  ImGui::SetNextItemWidth(150);
  if (ImGui::SliderFloat("field of view", &fov, 15, 100, "%.0f deg"))
    state.camera.fovy = deg2rad(fov);
  ImGui::Checkbox("body", &state.view.show_body);
  ImGui::SameLine();
  ImGui::Checkbox("taxels", &state.view.show_taxels);
  ImGui::SameLine();
  ImGui::Checkbox("floor", &state.view.show_floor);
  float r_mm = state.view.taxel_radius * 1000.0f;
  ImGui::SetNextItemWidth(110);
  if (ImGui::SliderFloat("taxel size", &r_mm, 1.0f, 5.0f, "%.1f mm"))
    state.view.taxel_radius = r_mm / 1000.0f;
  ghosts_combo(state);
  if (ImGui::Button("Screenshot (Ctrl+P)")) state.screenshot_request = "periskin-screenshot.png";
  ImGui::SameLine();
  if (ImGui::Button(state.ui.recording ? "Stop the video (F12)" : "Record a video (F12)"))
    state.ui.record_request = true;
  ImGui::BeginDisabled(state.ui.recording);
  ImGui::Checkbox("video of the 3D view alone", &state.ui.record_view_only);
  ImGui::EndDisabled();
  // The quality level: high (the screenshots'), fast (software GL), auto (the window's
  // default: fast on llvmpipe, stepping down while frames take over 33 ms).
  ImGui::SetNextItemWidth(62 * ImGui::GetFontSize() / kUiFontSize);
  UiState& ui = state.ui;
  if (ImGui::BeginCombo("quality", to_string(ui.quality.choice()))) {
    for (QualityChoice c : {QualityChoice::High, QualityChoice::Fast, QualityChoice::Auto})
      if (ImGui::Selectable(to_string(c), c == ui.quality.choice())) {
        ui.quality.reset(c, ui.software_gl);
        state.message("quality: " + ui.quality.describe(), now);
      }
    ImGui::EndCombo();
  }
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "drawn at %s\nhigh: multisampling, shadows, highlights\nfast: for "
        "software GL (llvmpipe)\nauto: fast there, high elsewhere; steps down "
        "while frames take over 33 ms",
        ui.quality.describe().c_str());
  if (ImGui::CollapsingHeader("Panels (F2 ... F10, Ctrl+E)")) {
    ImGui::Checkbox("Simulation", &ui.simulation_panel);
    ImGui::SameLine(110);
    ImGui::Checkbox("Objects", &ui.objects_panel);
    ImGui::SameLine(210);
    ImGui::Checkbox("Inspector", &ui.inspector_panel);
    ImGui::Checkbox("Plots", &ui.plots_panel);
    ImGui::SameLine(110);
    ImGui::Checkbox("Parameters", &ui.parameters_panel);
    ImGui::SameLine(210);
    ImGui::Checkbox("Robot", &ui.robot_panel);
    ImGui::Checkbox("Skin", &ui.skin_panel);
    ImGui::SameLine(110);
    ImGui::Checkbox("Controller", &ui.controller_panel);
    ImGui::SameLine(210);
    ImGui::Checkbox("Eyes", &ui.eyes_panel);
  }
  ImGui::End();
}

// ---- [SECTION] Status bar and help -------------------------------------------------------------
namespace {
// The robot's eyes: their rate, what they measured and refused (the share of the
// measurements), pairs that never came, whether they track; the refusals by reason
// on hover.
void eyes_status(const StereoPerception& eyes) {
  const StereoCounters& k = eyes.pipeline().counters();
  const auto n = [](std::uint64_t v) { return static_cast<unsigned long long>(v); };
  ImGui::SameLine();
  ImGui::TextDisabled("|");
  ImGui::SameLine();
  const std::uint64_t tried = k.measurements + k.rejected();
  ImGui::Text("eyes %.0f Hz: %llu measured, %llu rejected (%.0f%%), %s", eyes.params().rate,
              n(k.measurements), n(k.rejected()),
              tried ? 100.0 * static_cast<double>(k.rejected()) / static_cast<double>(tried) : 0.0,
              eyes.objects().empty() ? "no track" : "tracking");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "%llu pairs seen\nrejected, by reason:\n  %llu not finite\n  %llu out of view\n  %llu "
        "behind the "
        "camera\n  %llu disparity too small\n  %llu reprojection error\n  %llu out of "
        "range\n  %llu occluded\n  %llu outside the filter's gate\n%llu pairs without the "
        "object in an eye, %llu tracks started, %llu lost",
        n(k.pairs), n(k.rejected_non_finite), n(k.rejected_out_of_view), n(k.rejected_behind),
        n(k.rejected_small_disparity), n(k.rejected_reprojection), n(k.rejected_out_of_range),
        n(k.rejected_occluded), n(k.rejected_gate), n(k.unseen), n(k.tracks_started),
        n(k.tracks_lost));
  if (eyes.missed_pairs() > 0) {
    ImGui::SameLine();
    ImGui::TextColored(ImVec4(0.98f, 0.70f, 0.30f, 1), "%llu pairs missed", n(eyes.missed_pairs()));
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("pairs that were due and never came (nothing rendered them)");
  }
}
}  // namespace

void draw_status_bar(AppState& state, double now) {
  const ImVec2 d = ImGui::GetIO().DisplaySize;
  const float h = status_bar_height();
  ImGui::SetNextWindowPos(ImVec2(0, d.y - h));
  ImGui::SetNextWindowSize(ImVec2(d.x, h));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowRounding, 0.0f);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(10, 4));
  const ImGuiWindowFlags flags =
      ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
      ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoBringToFrontOnFocus;
  if (ImGui::Begin("##status", nullptr, flags)) {
    ImGui::TextUnformatted(state.scene.name.c_str());
    ImGui::SameLine();
    ImGui::TextDisabled("|");
    ImGui::SameLine();
    if (state.ui.recording) {  // the recording indicator: a red dot and the time
      const float r = ImGui::GetTextLineHeight() * 0.35f;
      const ImVec2 p = ImGui::GetCursorScreenPos();
      ImGui::GetWindowDrawList()->AddCircleFilled(
          ImVec2(p.x + r, p.y + ImGui::GetTextLineHeight() * 0.5f), r, IM_COL32(235, 40, 40, 255));
      ImGui::Dummy(ImVec2(2 * r, ImGui::GetTextLineHeight()));
      ImGui::SameLine();
      ImGui::TextColored(ImVec4(1.0f, 0.35f, 0.35f, 1), "REC %.1f s", state.ui.recording_seconds);
      ImGui::SameLine();
      ImGui::TextDisabled("|");
      ImGui::SameLine();
    }
    if (state.ui.headless)
      ImGui::TextUnformatted("headless");
    else
      ImGui::Text("%.0f fps", state.ui.fps);
    ImGui::SameLine();
    ImGui::TextDisabled("|");
    ImGui::SameLine();
    ImGui::Text("t = %.3f s", state.world->time());
    ImGui::SameLine();
    const RealtimeStepper& st = state.stepper;
    if (st.paused()) {
      ImGui::TextColored(ImVec4(0.98f, 0.70f, 0.30f, 1), "paused");
    } else {
      const double achieved = st.achieved_speed();
      if (!state.ui.headless && achieved > 0 && std::abs(achieved - st.speed()) > 0.05 * st.speed())
        ImGui::TextColored(ImVec4(0.98f, 0.70f, 0.30f, 1), "%.2gx (achieved %.2gx)", st.speed(),
                           achieved);
      else
        ImGui::Text("%.2gx", st.speed());
    }
    if (state.robot) {
      // The robot's state, always in sight: losing it must show, never freeze the app.
      const RobotFeed& feed = state.robot->feed();
      ImGui::SameLine();
      ImGui::TextDisabled("|");
      ImGui::SameLine();
      const bool ok = feed.all_connected();
      ImGui::TextColored(ok ? ImVec4(0.55f, 0.85f, 0.55f, 1) : ImVec4(1.0f, 0.45f, 0.35f, 1), "%s",
                         feed.summary().c_str());
    }
    if (const std::size_t n = state.world->objects().size(); n > 0) {
      ImGui::SameLine();
      ImGui::TextDisabled("|");
      ImGui::SameLine();
      ImGui::Text("%zu object%s", n, n == 1 ? "" : "s");
    }
    if (const auto* eyes = dynamic_cast<const StereoPerception*>(&state.world->perception()))
      eyes_status(*eyes);
    if (const auto learned = state.world->counters().learned_events; learned > 0) {
      ImGui::SameLine();
      ImGui::TextDisabled("|");
      ImGui::SameLine();
      ImGui::Text("%llu learned", static_cast<unsigned long long>(learned));
    }
    if (!state.view.selected.empty()) {
      ImGui::SameLine();
      ImGui::TextDisabled("|");
      ImGui::SameLine();
      ImGui::Text("taxel %s", to_string(state.view.selected.back()).c_str());
    }
    if (!state.ui.status.empty() && now < state.ui.status_until) {
      ImGui::SameLine();
      ImGui::TextDisabled("|");
      ImGui::SameLine();
      ImGui::TextColored(ImVec4(0.95f, 0.85f, 0.45f, 1), "%s", state.ui.status.c_str());
    }
    // Right-aligned: the GL context when there is room for it, the help hint always.
    const char* hint = "F1 help";
    ImGui::SameLine();
    const float used = ImGui::GetCursorPosX() + 20;
    const float hint_w = ImGui::CalcTextSize(hint).x + 20;
    const float renderer_w = ImGui::CalcTextSize(state.ui.renderer.c_str()).x + 24;
    if (used + renderer_w + hint_w <= d.x) {
      ImGui::SameLine(d.x - renderer_w - hint_w);
      ImGui::TextDisabled("%s   %s", state.ui.renderer.c_str(), hint);
    } else {
      ImGui::SameLine(std::max(used, d.x - hint_w));
      ImGui::TextDisabled("%s", hint);
    }
  }
  ImGui::End();
  ImGui::PopStyleVar(2);
}

void draw_help(AppState& state) {
  const ImVec2 d = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(d.x * 0.5f, d.y * 0.5f), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
  const ImGuiWindowFlags flags = ImGuiWindowFlags_AlwaysAutoResize |
                                 ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoCollapse;
  if (ImGui::Begin("Help (F1)", &state.ui.help, flags)) {
    if (ImGui::BeginTable("shortcuts", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit)) {
      for (const Shortcut& s : shortcuts()) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextColored(ImVec4(0.55f, 0.80f, 1.0f, 1), "%s", s.keys);
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(s.action);
      }
      ImGui::EndTable();
    }
  }
  ImGui::End();
}

}  // namespace periskin::app
