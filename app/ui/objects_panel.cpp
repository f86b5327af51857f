// The Objects panel: the object (shape, size, mass, colour) that is thrown,
// approached or showered; the throw speed; the approach (part or inspected taxel,
// speed range, spread); the shower (count, progress, stop); clear. The mouse
// gestures (throw with T / Ctrl+right click, drag with Ctrl+left) are in
// interaction.cpp.
#include <imgui.h>

#include <algorithm>
#include <cstdio>

#include "app/ui/panels.h"
#include "app/ui/row_label.h"
#include "app/ui/user_actions.h"

namespace periskin::app {

namespace {
constexpr RowLabelStyle kLabels{76.0f, true, false};
constexpr float kLabelColumn = kLabels.column;

void label(const char* text) {
  row_label(text, kLabels);
}

// Two widgets sharing the rest of a row.
float half_width() {
  return (ImGui::GetContentRegionAvail().x - ImGui::GetStyle().ItemSpacing.x) / 2;
}

void object_kind(ObjectControls& c) {
  label("object");
  int shape = static_cast<int>(c.kind.shape);
  ImGui::SetNextItemWidth(half_width());
  ImGui::Combo("##shape", &shape, "sphere\0cube\0toy\0");
  c.kind.shape = static_cast<ObjectShape>(shape);
  ImGui::SameLine();
  ImGui::ColorEdit3("colour##kind", c.kind.color.data(), ImGuiColorEditFlags_NoInputs);
  ImGui::SetCursorPosX(kLabelColumn);
  float size_cm = static_cast<float>(c.kind.size * 100);
  const char* size_fmt = c.kind.shape == ObjectShape::Cube  ? "edge %.1f cm"
                         : c.kind.shape == ObjectShape::Toy ? "half %.1f cm"
                                                            : "radius %.1f cm";
  ImGui::SetNextItemWidth(half_width());
  if (ImGui::DragFloat("##size", &size_cm, 0.05f, 0.5f, 15.0f, size_fmt,
                       ImGuiSliderFlags_AlwaysClamp))
    c.kind.size = size_cm / 100.0;
  ImGui::SameLine();
  float mass_g = static_cast<float>(c.kind.mass * 1000);
  ImGui::SetNextItemWidth(-1);
  if (ImGui::DragFloat("##mass", &mass_g, 1.0f, 5.0f, 2000.0f, "%.0f g",
                       ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp))
    c.kind.mass = mass_g / 1000.0;
}

void throw_controls(AppState& state, double now) {
  World& world = *state.world;
  ObjectControls& c = state.ui.objects;
  label("throw");
  ImGui::SetNextItemWidth(half_width());
  ImGui::DragFloat("##throw_speed", &c.throw_speed, 0.05f, 0.5f, 10.0f, "at %.1f m/s",
                   ImGuiSliderFlags_AlwaysClamp);
  ImGui::SameLine();
  ImGui::BeginDisabled(!state.inspected());
  if (ImGui::Button("at the taxel", ImVec2(-1, 0))) {
    // Along the line from the camera to the taxel: throw_target then finds the taxel itself.
    const TaxelRef t = *state.inspected();
    const SkinPart* part = world.skin().find(t.part);
    const Taxel* taxel = world.find_taxel(t);
    if (part && taxel) {
      const Vec3 eye = state.camera.eye();
      throw_along(state, Ray{eye, (world.taxel_position(*part, *taxel) - eye).normalized()}, now);
    }
  }
  ImGui::EndDisabled();
  ImGui::SetCursorPosX(kLabelColumn);
  ImGui::TextDisabled("T or Ctrl+right click: at the pointer");
}

void approach_controls(AppState& state, double now) {
  World& world = *state.world;
  ObjectControls& c = state.ui.objects;
  const auto inspected = state.inspected();
  label("approach");
  ImGui::Checkbox("##at_taxel", &c.at_selected_taxel);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("aim at the inspected taxel (else a random one of the part)");
  ImGui::SameLine();
  if (c.at_selected_taxel && inspected) {
    ImGui::AlignTextToFramePadding();
    ImGui::Text("at %s", to_string(*inspected).c_str());
  } else {
    int part = c.part;
    ImGui::SetNextItemWidth(-1);
    if (ImGui::Combo(
            "##part", &part,
            [](void*, int i, const char** out) {
              *out = skin_part_name(kAllSkinParts[i]).data();
              return true;
            },
            nullptr, static_cast<int>(std::size(kAllSkinParts))))
      c.part = part;
  }
  ImGui::SetCursorPosX(kLabelColumn);
  float speed_cm[2] = {c.speed_min * 100, c.speed_max * 100};
  ImGui::SetNextItemWidth(half_width());
  if (ImGui::DragFloat2("##speed", speed_cm, 0.2f, 1.0f, 100.0f, "%.0f cm/s",
                        ImGuiSliderFlags_AlwaysClamp)) {
    c.speed_min = std::min(speed_cm[0], speed_cm[1]) / 100;
    c.speed_max = std::max(speed_cm[0], speed_cm[1]) / 100;
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("speed, uniform between the two");
  ImGui::SameLine();
  float spread_cm = c.spread * 100;
  ImGui::SetNextItemWidth(-1);
  if (ImGui::DragFloat("##spread", &spread_cm, 0.05f, 0.0f, 15.0f, "spread %.1f cm",
                       ImGuiSliderFlags_AlwaysClamp))
    c.spread = spread_cm / 100;
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("sigma of the landing point about the target");

  ImGui::SetCursorPosX(kLabelColumn);
  if (ImGui::Button("Approach (A)")) approach(state, now);
  const ShowerStatus& sh = world.shower();
  ImGui::SameLine();
  if (sh.active) {
    if (ImGui::Button("Stop shower (S)", ImVec2(-1, 0))) toggle_shower(state, now);
  } else {
    if (ImGui::Button("Shower (S)")) toggle_shower(state, now);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(-1);
    // "Shower (S) of 100": what is left of the row holds "100 times" only in part.
    ImGui::DragInt("##count", &c.shower_count, 1.0f, 1, 10000, "of %d",
                   ImGuiSliderFlags_AlwaysClamp);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("approaches in a shower");
  }
  if (sh.active || sh.started > 0) {
    char text[96];
    std::snprintf(text, sizeof text, "%s %d/%d: %d touched, %d missed",
                  skin_part_name(sh.part).data(), sh.started, sh.count, sh.touched, sh.missed);
    const float done = sh.count > 0 ? static_cast<float>(sh.touched + sh.missed) / sh.count : 0.0f;
    ImGui::PushStyleColor(ImGuiCol_PlotHistogram, sh.active ? ImVec4(0.25f, 0.65f, 0.35f, 1.0f)
                                                            : ImVec4(0.40f, 0.45f, 0.50f, 1.0f));
    ImGui::ProgressBar(done, ImVec2(-1, 0), text);
    ImGui::PopStyleColor();
  }
}
}  // namespace

void draw_objects_panel(AppState& state, double now) {
  if (!begin_panel(PanelId::Objects, "Objects", &state.ui.objects_panel)) return;
  object_kind(state.ui.objects);
  ImGui::Separator();
  throw_controls(state, now);
  ImGui::Separator();
  approach_controls(state, now);
  ImGui::Separator();
  const std::size_t n = state.world->objects().size();
  if (ImGui::Button("Clear (Del)")) clear_objects(state, now);
  ImGui::SameLine();
  ImGui::TextDisabled("%zu object%s; Ctrl+left drag moves one", n, n == 1 ? "" : "s");
  ImGui::End();
}

}  // namespace periskin::app
