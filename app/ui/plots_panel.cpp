// Live plots (paper Fig. 10): for every pinned taxel, the distance D of the most
// activating object over time (top) and the activation with the threshold line
// (bottom), touches shaded in red. The time window scrolls with the simulation,
// or stays put while frozen (the simulation goes on and keeps recording).
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "app/ui/imgui_setup.h"
#include "app/ui/panels.h"
#include "app/ui/plot_export.h"
#include "app/ui/plot_widget.h"
#include "app/ui/user_actions.h"

namespace periskin::app {

ImU32 probe_colour(std::size_t i) {
  static constexpr ImU32 kColours[] = {IM_COL32(90, 185, 255, 255),  IM_COL32(255, 175, 60, 255),
                                       IM_COL32(205, 125, 255, 255), IM_COL32(250, 230, 90, 255),
                                       IM_COL32(110, 230, 205, 255), IM_COL32(255, 120, 170, 255)};
  return kColours[i % std::size(kColours)];
}

namespace {
constexpr double kCm = 100.0;
constexpr ImU32 kThreshold = IM_COL32(250, 170, 60, 255);
constexpr ImU32 kTouch = IM_COL32(235, 60, 50, 70);
constexpr double kLineWidth = 1.8;  // px

// The time axis both plots share; the taxels are named above the plots in their
// colours, so the legend leaves the lines out.
plot::Panel time_axes(double t0, double t1) {
  plot::Panel p;
  p.x_label = "time (s)";
  p.x_range = plot::Range{t0, t1};
  p.x_ticks = 6;
  p.legend_lists_lines = false;
  return p;
}

// One probe's samples inside [t0, t1], as plain arrays for the plot widget.
struct Trace {
  std::vector<double> time, distance_cm, activation;
  std::vector<std::pair<double, double>> touches;  // [start, end] intervals with pressure > 0
};

Trace trace(const std::deque<ProbeSample>& samples, double t0, double t1, double period) {
  Trace tr;
  auto first = std::lower_bound(samples.begin(), samples.end(), t0 - period,
                                [](const ProbeSample& s, double t) { return s.time < t; });
  bool touching = false;
  double touch_start = 0, last_time = t0;
  for (auto it = first; it != samples.end() && it->time <= t1 + period; ++it) {
    tr.time.push_back(it->time);
    tr.distance_cm.push_back(it->distance * kCm);  // NaN (no object) stays NaN: a gap
    tr.activation.push_back(it->activation);
    if (it->pressure > 0 && !touching) {
      touching = true;
      touch_start = it->time;
    } else if (it->pressure <= 0 && touching) {
      touching = false;
      tr.touches.emplace_back(touch_start, it->time);
    }
    last_time = it->time;
  }
  if (touching) tr.touches.emplace_back(touch_start, last_time);
  return tr;
}
}  // namespace

void draw_plots_panel(AppState& state, double now) {
  if (!begin_panel(PanelId::Plots, "Live plots", &state.ui.plots_panel)) return;
  World& world = *state.world;
  PlotControls& pc = state.ui.plots;
  const TaxelProbes& probes = world.probes();

  const float scale = ImGui::GetFontSize() / kUiFontSize;  // projector mode: larger text
  if (ImGui::Button(pc.frozen ? "Follow" : "Freeze", ImVec2(64 * scale, 0))) {
    pc.frozen = !pc.frozen;
    pc.frozen_at = world.time();
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("freeze the view while the simulation goes on");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(90 * scale);
  ImGui::DragFloat("##window", &pc.window, 0.2f, 1.0f, 60.0f, "last %.0f s",
                   ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("the time shown: drag to change");
  ImGui::SameLine();
  PanelExport exports(ImGui::SmallButton("Export"), "plots");
  pc.plots_export_button = item_rect();
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("both plots as PNG and CSV (or right-click one)");
  ImGui::SameLine();
  // What follows on this row goes to the next one when it would not fit (projector mode).
  const ImGuiStyle& style = ImGui::GetStyle();
  const auto fit = [&](float width) {
    if (ImGui::GetContentRegionAvail().x < width) ImGui::NewLine();
  };
  if (const auto t = state.inspected(); t && !is_pinned(state, *t)) {
    const char* pin = "Pin the inspected taxel (P)";
    fit(ImGui::CalcTextSize(pin).x + 2 * style.FramePadding.x);
    if (ImGui::SmallButton(pin)) toggle_pin(state, *t, now);
    ImGui::SameLine();
  }
  // The pinned taxels, in their plot colours; a click on [x] unpins.
  std::optional<TaxelRef> unpin;
  for (std::size_t i = 0; i < probes.size(); ++i) {
    const TaxelRef& ref = probes.taxels()[i];
    fit(ImGui::CalcTextSize((to_string(ref) + "x").c_str()).x + 2 * style.FramePadding.x + 2);
    ImGui::PushID(static_cast<int>(i));
    ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(probe_colour(i)), "%s",
                       to_string(ref).c_str());
    ImGui::SameLine(0, 2);
    if (ImGui::SmallButton("x")) unpin = ref;
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("unpin");
    ImGui::SameLine();
    ImGui::PopID();
  }
  ImGui::NewLine();
  if (unpin) toggle_pin(state, *unpin, now);

  if (probes.size() == 0) {
    if (exports.pressed()) state.message("no plot to export: pin a taxel first (P)", now, 6.0);
    ImGui::TextDisabled("No pinned taxel: select one and press P (or the inspector's Pin button).");
    ImGui::End();
    return;
  }

  const double t1 = pc.frozen ? pc.frozen_at : world.time();
  const double t0 = t1 - pc.window;
  std::vector<Trace> traces;
  for (std::size_t i = 0; i < probes.size(); ++i)
    traces.push_back(trace(probes.samples(i), t0, t1, probes.period()));
  const PpsParams& params = world.pps().params();
  std::vector<std::string> names;
  for (const TaxelRef& t : probes.taxels()) names.push_back(to_string(t));

  const float h =
      std::max(80.0f, (ImGui::GetContentRegionAvail().y - ImGui::GetStyle().ItemSpacing.y) / 2);
  {
    plot::Panel p = time_axes(t0, t1);
    p.y_label = "D of the nearest object (cm)";
    p.y_range = plot::Range{params.d_min * kCm, params.d_max * kCm};
    p.y_ticks = 3;
    p.add(plot::HLine{0, plot::Color{255, 255, 255, 60}, 1.5, false, ""});
    for (std::size_t i = 0; i < traces.size(); ++i)
      p.add(plot::Line{traces[i].time, traces[i].distance_cm, plot_colour(probe_colour(i)),
                       kLineWidth, false, names[i]});
    exports.add("distance", p);
    const PlotResult r = draw_plot("##distance", ImVec2(-1, h), p, {2, 1});
    if (!r.exported.empty()) state.message(r.exported, now, 6.0);
  }
  {
    plot::Panel p = time_axes(t0, t1);
    p.y_label = "activation";
    p.y_range = plot::Range{0, 1.05};
    p.y_ticks = 2;
    bool touched = false;
    for (const Trace& tr : traces)
      for (const auto& [a, b] : tr.touches) {
        p.add(plot::XSpan{a, b, plot_colour(kTouch), touched ? "" : "touch"});
        touched = true;
      }
    p.add(plot::HLine{params.threshold, plot_colour(kThreshold), 1.5, true, "threshold"});
    for (std::size_t i = 0; i < traces.size(); ++i)
      p.add(plot::Line{traces[i].time, traces[i].activation, plot_colour(probe_colour(i)),
                       kLineWidth, false, names[i]});
    exports.add("activation", p);
    const PlotResult r = draw_plot("##activation", ImVec2(-1, h), p, {2, 2});
    if (!r.exported.empty()) state.message(r.exported, now, 6.0);
  }
  if (!exports.message().empty()) state.message(exports.message(), now, 6.0);
  ImGui::End();
}

}  // namespace periskin::app
