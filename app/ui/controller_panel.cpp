// The Controller panel (paper II-D): the margin of safety (avoid) and the "magnet"
// (reach). The mode, the threshold (the peripersonal space's: one slider for both),
// speed, chain, turn (the part's orientation held or free), vote weighting, hold and
// return timing, maximum distance, and the gaze; then what the controller does this
// tick and how the approaches ended.
// In 3D (view_builder.cpp) P and the commanded direction are an arrow, and the
// voting taxels are outlined in cyan.
//
// [SECTION] Settings     mode, threshold, motion, timing, gaze
// [SECTION] Status       phase, part, voters, velocity, distance from home, speed scale
// [SECTION] Approaches   touched / bumped / kept clear, the closest distance kept
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "app/ui/panels.h"
#include "app/ui/row_label.h"
#include "app/ui/user_actions.h"
#include "sim/view_builder.h"

namespace periskin::app {

namespace {
constexpr RowLabelStyle kLabels{108.0f, true, true};
const ImVec4 kWarn(0.98f, 0.70f, 0.30f, 1.0f);
const ImVec4 kGood(0.45f, 0.85f, 0.50f, 1.0f);
const ImVec4 kBad(1.0f, 0.45f, 0.40f, 1.0f);

void label(const char* text) {
  row_label(text, kLabels);
}

ImVec4 imvec(const Vec4f& c) {
  return ImVec4(c.x(), c.y(), c.z(), 1.0f);
}

// A slider on a double, shown in `scale` units (e.g. 100 for cm); true when it changed.
bool slider(const char* id, double& value, double scale, float lo, float hi, const char* fmt,
            ImGuiSliderFlags flags = 0) {
  float v = static_cast<float>(value * scale);
  if (!ImGui::SliderFloat(id, &v, lo, hi, fmt, flags | ImGuiSliderFlags_AlwaysClamp)) return false;
  value = v / scale;
  return true;
}

// ---- [SECTION] Settings ------------------------------------------------------------------------
void mode_row(AppState& state, double now) {
  const ControlMode current = state.world->controller().mode();
  label("mode");
  const struct {
    const char* name;
    ControlMode mode;
    const char* tip;
  } modes[] = {
      {"off", ControlMode::Off, "the arm stays where it is"},
      {"avoid", ControlMode::Avoid, "margin of safety: P moves along -N, away from the object"},
      {"reach", ControlMode::Reach, "\"magnet\": P moves along +N, toward the object"},
  };
  for (const auto& m : modes) {
    if (&m != &modes[0]) ImGui::SameLine();
    if (ImGui::RadioButton(m.name, current == m.mode) && current != m.mode)
      set_control_mode(state, m.mode, now);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s (M cycles the modes)", m.tip);
  }
}

void settings(AppState& state, double now) {
  World& world = *state.world;
  mode_row(state, now);

  double threshold = world.pps().params().threshold;
  label("threshold");
  if (slider("##threshold", threshold, 1, 0.0f, 0.99f, "%.2f"))
    set_threshold(state, threshold, now);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "taxels whose activation exceeds it vote (paper: 0.4, a 40%% chance of contact);\n"
        "the same threshold as in Parameters and the live plots");

  AvoidReachParams p = world.controller().params();
  bool changed = false;
  label("speed");
  changed |= slider("##speed", p.speed, 100, 1.0f, 30.0f, "%.0f cm/s");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("of the point P (paper: 10 cm/s)");

  label("chain");
  int torso = p.use_torso ? 1 : 0;
  changed |= ImGui::RadioButton("arm only", &torso, 0);
  ImGui::SameLine();
  changed |= ImGui::RadioButton("arm + torso", &torso, 1);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("the torso joints help the arm parts (torso skin always uses the torso)");
  p.use_torso = torso == 1;

  label("turn");
  int orientation = p.orientation == ControlOrientation::Hold ? 0 : 1;
  changed |= ImGui::RadioButton("hold", &orientation, 0);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "the moving part keeps its orientation while P moves along N, as the iCub\n"
        "Cartesian controller given a zero angular velocity (the 2015 group's demo; default)");
  ImGui::SameLine();
  changed |= ImGui::RadioButton("free", &orientation, 1);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "only P's motion is commanded: the part turns as the least joint motion lets it\n"
        "(a palm tilts 10-16 degrees over a reach and leads with its edge)");
  p.orientation = orientation == 0 ? ControlOrientation::Hold : ControlOrientation::Free;

  label("vote");
  int weighting = p.weighting == VoteWeighting::WeightedMean ? 0 : 1;
  if (ImGui::Combo("##vote", &weighting, "weighted mean\0paper (1/k)\0")) {
    p.weighting = weighting == 0 ? VoteWeighting::WeightedMean : VoteWeighting::Paper;
    changed = true;
  }
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "same direction N; the paper's P = (1/k) sum a_i p_i shrinks toward the root when\n"
        "a_i < 1, the weighted mean sum a_i p_i / sum a_i stays on the skin");

  label("hold");
  changed |= slider("##hold", p.hold_time, 1, 0.0f, 3.0f, "%.2f s");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("the motion persists this long after the last vote");
  label("return");
  const float half = (ImGui::GetContentRegionAvail().x - ImGui::GetStyle().ItemSpacing.x) / 2;
  ImGui::SetNextItemWidth(half);
  changed |= slider("##delay", p.return_delay, 1, 0.0f, 5.0f, "after %.2f s");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("then the arm stays still this long");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-1);
  changed |= slider("##return", p.return_time, 1, 0.05f, 5.0f, "in %.2f s");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "and goes home smoothly, in at least this time (the speed limits may ask more)");
  label("max distance");
  changed |= slider("##maxdist", p.max_distance, 100, 1.0f, 50.0f, "%.0f cm");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("P stops this far from its home position");
  if (changed) apply_control_params(state, p, now);

  GazeParams g = world.gaze().params();
  label("gaze");
  bool gaze_changed = ImGui::Checkbox("##gaze", &g.enabled);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("the head and eyes follow the nearest object within reach");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-1);
  ImGui::BeginDisabled(!g.enabled);
  gaze_changed |= slider("##reach", g.reach_radius, 100, 20.0f, 150.0f, "reach %.0f cm");
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("objects nearer than this to the root can be looked at");
  if (gaze_changed) apply_gaze_params(state, g, now);
}

// ---- [SECTION] Status --------------------------------------------------------------------------
void status(const AppState& state) {
  const World& world = *state.world;
  const AvoidReachStatus& st = world.controller().status();
  const AvoidReachParams& p = world.controller().params();
  const ControlMode mode = world.controller().mode();
  if (!ImGui::BeginTable("control_status", 2, ImGuiTableFlags_SizingFixedFit)) return;
  auto key = [](const char* k) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextDisabled("%s", k);
    ImGui::TableNextColumn();
  };
  key("phase");
  if (mode == ControlMode::Off) {
    // Off, the controller does not run: its last status would be stale.
    ImGui::TextDisabled("off: the arm stays where it is");
  } else {
    const ImVec4 c = st.phase == ControlPhase::Moving ? imvec(control_arrow_colour(mode))
                                                      : ImGui::GetStyle().Colors[ImGuiCol_Text];
    ImGui::TextColored(c, "%s", std::string(to_string(st.phase)).c_str());
    ImGui::SameLine();
    if (st.active_part >= 0)
      ImGui::Text("%s", st.active_part_name.c_str());
    else
      ImGui::TextDisabled("no part");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("the part that leads: the most activated one");
    if (st.phase == ControlPhase::Moving && !st.triggered && std::isfinite(st.time_since_trigger)) {
      ImGui::SameLine();
      ImGui::TextDisabled("(vote %.2f s ago)", st.time_since_trigger);
    }

    key("voters");
    if (st.voters > 0) {
      ImGui::TextColored(imvec(voter_ring_colour()), "k = %d", st.voters);
      ImGui::SameLine();
      ImGui::TextDisabled("max a = %.2f", st.max_activation);
    } else {
      ImGui::TextDisabled("k = 0 (nothing above %.2f)", world.pps().params().threshold);
    }

    key("|v| commanded");
    ImGui::Text("%.1f cm/s", 100 * st.cartesian_velocity.norm());
    if (st.speed_scale < 1) {
      ImGui::SameLine();
      ImGui::TextColored(kWarn, "slowed x%.2f", st.speed_scale);
      if (ImGui::IsItemHovered())
        ImGui::SetTooltip("by the joint speed limits (P can reach %.1f cm/s this way)",
                          100 * st.max_speed);
    }
    if (st.frozen_joints > 0) {
      ImGui::SameLine();
      ImGui::TextColored(kWarn, "%d at a limit", st.frozen_joints);
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("joints held at a joint limit this tick");
    }

    key("from home");
    ImGui::Text("%.1f cm", 100 * st.distance_from_home);
    ImGui::SameLine();
    if (st.at_max_distance)
      ImGui::TextColored(kWarn, "stopped at the %.0f cm limit", 100 * p.max_distance);
    else
      ImGui::TextDisabled("of %.0f cm", 100 * p.max_distance);
  }

  const GazeStatus& g = world.gaze().status();
  key("gaze");
  if (!world.gaze().params().enabled)
    ImGui::TextDisabled("off");
  else if (g.tracking)
    ImGui::Text("object %d, off the axes %.1f cm", g.target_id, 100 * g.fixation_error);
  else
    ImGui::TextDisabled("ahead (nothing in reach)");
  ImGui::EndTable();
}

// ---- [SECTION] Approaches ----------------------------------------------------------------------
void approaches(AppState& state) {
  const auto& all = state.world->approach_outcomes();
  std::size_t& from = state.ui.controller.outcomes_from;
  from = std::min(from, all.size());
  int touched = 0, bumped = 0, clear = 0;
  double closest = std::numeric_limits<double>::infinity();
  for (std::size_t i = from; i < all.size(); ++i) {
    const ApproachOutcome& o = all[i];
    if (o.touched)
      ++touched;
    else if (o.bumped)
      ++bumped;
    else {
      ++clear;
      closest = std::min(closest, o.min_distance);
    }
  }
  // Avoiding, a touch is the failure; reaching, it is the goal.
  const bool reaching = state.world->controller().mode() == ControlMode::Reach;
  const ImVec4 touch_colour = reaching ? kGood : kBad, clear_colour = reaching ? kWarn : kGood;
  const ImVec4 none = ImGui::GetStyle().Colors[ImGuiCol_TextDisabled];
  ImGui::Text("%zu approach%s:", all.size() - from, all.size() - from == 1 ? "" : "es");
  ImGui::SameLine();
  ImGui::TextColored(touched ? touch_colour : none, "%d touched", touched);
  ImGui::SameLine();
  ImGui::TextColored(bumped ? kWarn : none, "%d bumped", bumped);
  ImGui::SameLine();
  ImGui::TextColored(clear ? clear_colour : none, "%d clear", clear);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "touched: pressed the skin; bumped: hit the body where there is no skin;\n"
        "clear: neither (avoiding: the margin of safety held)");
  if (all.size() == from) {
    ImGui::TextDisabled("no approach has ended yet");
    return;
  }
  ImGui::TextDisabled("closest distance kept:");
  ImGui::SameLine();
  if (std::isfinite(closest))
    ImGui::Text("%.1f cm", 100 * closest);
  else
    ImGui::TextDisabled("none kept clear");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("of the clear ones: the smallest distance from the object to the skin");
  ImGui::SameLine(ImGui::GetWindowContentRegionMax().x - 44);
  if (ImGui::SmallButton("reset")) from = all.size();
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("count from the next approach on");
  constexpr std::size_t kRows = 6;
  if (!ImGui::BeginTable("outcomes", 4,
                         ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp |
                             ImGuiTableFlags_BordersInnerH))
    return;
  ImGui::TableSetupColumn("#", ImGuiTableColumnFlags_WidthFixed, 28);
  ImGui::TableSetupColumn("target");
  ImGui::TableSetupColumn("outcome");
  ImGui::TableSetupColumn("closest", ImGuiTableColumnFlags_WidthFixed, 58);
  ImGui::TableHeadersRow();
  // Newest first.
  const std::size_t first = all.size() - std::min(kRows, all.size() - from);
  for (std::size_t i = all.size(); i-- > first;) {
    const ApproachOutcome& o = all[i];
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextDisabled("%zu", i + 1);
    ImGui::TableNextColumn();
    ImGui::Text("%s:%d", std::string(skin_part_name(o.part)).c_str(), o.slot);
    ImGui::TableNextColumn();
    if (o.touched)
      ImGui::TextColored(
          touch_colour, "touched %s",
          o.touched_part ? std::string(skin_part_name(*o.touched_part)).c_str() : "");
    else if (o.bumped)
      ImGui::TextColored(kWarn, "bumped %s", o.bumped_link.c_str());
    else
      ImGui::TextColored(clear_colour, "clear");
    ImGui::TableNextColumn();
    ImGui::Text("%.1f cm", 100 * o.min_distance);
  }
  ImGui::EndTable();
}
}  // namespace

void draw_controller_panel(AppState& state, double now) {
  if (!begin_panel(PanelId::Controller, "Controller", &state.ui.controller_panel)) return;
  settings(state, now);
  ImGui::Separator();
  status(state);
  ImGui::Checkbox("in 3D: the arrow at P and the voters' rings", &state.view.show_control);
  ImGui::Separator();
  approaches(state);
  ImGui::End();
}

}  // namespace periskin::app
