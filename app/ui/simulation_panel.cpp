// The Simulation panel (MuJoCo simulate's spirit): run/pause, single steps, the
// speed with its target and achieved values, time and counters, learning on or
// off, and the World's event log.
#include <imgui.h>

#include <cmath>
#include <cstdio>

#include "app/ui/panels.h"
#include "app/ui/user_actions.h"

namespace periskin::app {

namespace {
const ImVec4 kWarn(0.98f, 0.70f, 0.30f, 1.0f);

// The speed: a logarithmic drag from 0.1x to 10x (a drag shows its value unobstructed).
void speed_drag(AppState& state) {
  float s = static_cast<float>(state.stepper.speed());
  ImGui::SetNextItemWidth(70);
  if (ImGui::DragFloat("##speed", &s, 0.01f, static_cast<float>(RealtimeStepper::kMinSpeed),
                       static_cast<float>(RealtimeStepper::kMaxSpeed), s < 1 ? "%.2fx" : "%.1fx",
                       ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp))
    state.stepper.set_speed(s);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("target speed: drag, or + and -");
}
}  // namespace

void draw_simulation_panel(AppState& state, double now) {
  if (!begin_panel(PanelId::Simulation, "Simulation", &state.ui.simulation_panel)) return;
  World& world = *state.world;
  RealtimeStepper& stepper = state.stepper;

  if (ImGui::Button(stepper.paused() ? "Run" : "Pause", ImVec2(58, 0))) toggle_pause(state, now);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Space");
  ImGui::SameLine();
  if (ImGui::Button("Step")) step_ticks(state, 1);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("one tick of 1 ms (Right arrow)");
  ImGui::SameLine();
  if (ImGui::Button("+50 ms")) step_ticks(state, 50);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Shift+Right arrow");
  bool learning = world.learning();
  ImGui::SameLine(ImGui::GetWindowContentRegionMax().x - 88);
  if (ImGui::Checkbox("learning", &learning)) toggle_learning(state, now);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("L: contacts turn into examples (off: activations only)");

  ImGui::AlignTextToFramePadding();
  ImGui::TextUnformatted("speed");
  ImGui::SameLine();
  if (ImGui::ArrowButton("slower", ImGuiDir_Left)) slow_down(state, now);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("-");
  ImGui::SameLine(0, 2);
  speed_drag(state);
  ImGui::SameLine(0, 2);
  if (ImGui::ArrowButton("faster", ImGuiDir_Right)) speed_up(state, now);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("+");
  // Target and achieved speed, MuJoCo style: the achieved one only when it differs.
  ImGui::SameLine();
  if (stepper.paused()) {
    ImGui::TextColored(kWarn, "paused");
  } else if (!state.ui.headless) {
    const double target = stepper.speed(), achieved = stepper.achieved_speed();
    if (achieved > 0 && std::abs(achieved - target) > 0.05 * target) {
      ImGui::TextColored(kWarn, "achieved %.2gx", achieved);
      if (ImGui::IsItemHovered())
        ImGui::SetTooltip("the computer cannot keep up with the target speed");
    }
  }
  ImGui::Text("t = %.3f s", world.time());

  const World::Counters& c = world.counters();
  if (ImGui::BeginTable("counters", 4, ImGuiTableFlags_SizingStretchSame)) {
    auto cell = [](const char* k, unsigned long long v) {
      ImGui::TableNextColumn();
      ImGui::TextDisabled("%s", k);
      ImGui::SameLine();
      ImGui::Text("%llu", v);
    };
    cell("objects", world.objects().size());
    cell("contacts", c.contacts);
    cell("learned", c.learned_events);
    cell("throws", c.throws);
    cell("approach", c.approaches);
    cell("touched", c.approach_touches);
    cell("missed", c.approach_misses);
    cell("refused", c.refusals);
    ImGui::EndTable();
  }

  ImGui::TextDisabled("Events");
  const auto& events = world.events();
  if (ImGui::BeginChild("events", ImVec2(0, 0), true)) {
    if (events.empty()) ImGui::TextDisabled("nothing yet: throw an object (T) or start a shower");
    // Newest first, so the latest contact is always in sight.
    int shown = 0;
    for (auto it = events.rbegin(); it != events.rend() && shown < 60; ++it, ++shown) {
      ImGui::TextDisabled("%8.3f", it->time);
      ImGui::SameLine();
      ImGui::TextWrapped("%s", it->text.c_str());
    }
  }
  ImGui::EndChild();
  ImGui::End();
}

}  // namespace periskin::app
