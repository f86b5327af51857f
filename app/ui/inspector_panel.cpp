// The taxel inspector: the learned representation of the inspected taxel's
// virtual taxel, as in the paper's Fig. 6 (the frequencies f(D) as bars and the
// Parzen-smoothed activation as a curve, the threshold line), the positive and
// negative counts per bin, the current D of every perceived object as a marker,
// and in 2D (D x TTC) a heat map of the activation with the objects on it.
//
// [SECTION] Plots      1D and 2D
// [SECTION] Panel
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "app/ui/imgui_setup.h"
#include "app/ui/panels.h"
#include "app/ui/plot_export.h"
#include "app/ui/plot_widget.h"
#include "app/ui/user_actions.h"

namespace periskin::app {

namespace {
constexpr ImU32 kFreqBars = IM_COL32(95, 135, 200, 200);
constexpr ImU32 kSmoothed = IM_COL32(70, 225, 100, 255);
constexpr ImU32 kThreshold = IM_COL32(250, 170, 60, 255);
constexpr ImU32 kPositive = IM_COL32(235, 85, 70, 230);
constexpr ImU32 kNegative = IM_COL32(130, 150, 185, 230);
constexpr double kCm = 100.0;

plot::Color object_colour(const World& world, int id) {
  if (const auto o = world.object(id))
    return plot_colour(
        ImGui::ColorConvertFloat4ToU32(ImVec4(o->color.x(), o->color.y(), o->color.z(), 1.0f)));
  return plot::Color{255, 255, 255, 255};
}

// ---- [SECTION] Plots ---------------------------------------------------------------------------
// Bin centres in cm and the per-bin sums over TTC (1D: the bins themselves).
struct DBins {
  std::vector<double> centres_cm, positive, negative;
  double width_cm = 0;
};

DBins d_bins(const Representation& r) {
  DBins b;
  const BinAxis& d = r.d_axis();
  const int cols = r.ttc_axis().bins;
  b.width_cm = d.width() * kCm;
  const auto& pos = r.positive_counts();
  const auto& neg = r.negative_counts();
  for (int i = 0; i < d.bins; ++i) {
    b.centres_cm.push_back(d.centre(i) * kCm);
    double p = 0, n = 0;
    for (int j = 0; j < cols; ++j) {
      const auto k = static_cast<std::size_t>(i * cols + j);
      p += pos[k];
      n += neg[k];
    }
    b.positive.push_back(p);
    b.negative.push_back(n);
  }
  return b;
}

plot::Range d_range_cm(const Representation& r) {
  return {r.d_axis().min * kCm, r.d_axis().max * kCm};
}

// An inspector plot's axes: D (cm) across, `y_label` up.
plot::Panel d_frame(std::string y_label) {
  plot::Panel p;
  p.x_label = "D (cm)";
  p.y_label = std::move(y_label);
  return p;
}

// The 1D activation plot without the objects' markers: f(D) by bin, the smoothed curve and
// the threshold. Without data (the defaults) it has the same rows and legend, which
// inspector_least_height measures.
plot::Panel activation_frame_1d(const DBins& bins = {}, const std::vector<double>& f = {},
                                const std::vector<double>& xs = {},
                                const std::vector<double>& ys = {}, double threshold = 0.4) {
  plot::Panel p = d_frame("probability");
  p.y_range = plot::Range{0, 1.05};
  p.add(plot::centred_bars(bins.centres_cm, f, bins.width_cm, plot_colour(kFreqBars), "f(D)"));
  p.add(plot::Line{xs, ys, plot_colour(kSmoothed), 2.2, false, "smoothed"});
  p.add(plot::HLine{threshold, plot_colour(kThreshold), 1.5, true, "threshold"});
  return p;
}

// The counts plot's positive and negative bars side by side in each bin (the y range is
// the caller's); without data, as above, its rows and legend.
plot::Panel counts_frame(const DBins& bins = {}) {
  plot::Panel p = d_frame("samples");
  p.y_ticks = 3;
  p.y_integer = true;  // counts: no ticks between whole numbers
  p.add(plot::centred_bars(bins.centres_cm, bins.positive, bins.width_cm / 2,
                           plot_colour(kPositive), "positive", -bins.width_cm / 4));
  p.add(plot::centred_bars(bins.centres_cm, bins.negative, bins.width_cm / 2,
                           plot_colour(kNegative), "negative", bins.width_cm / 4));
  return p;
}

plot::Panel heatmap_frame_2d() {
  return d_frame("TTC (s)");
}

plot::Panel activation_plot_1d(const World& world, const Representation& r,
                               const std::vector<World::TaxelView>& views, const DBins& bins) {
  std::vector<double> xs, ys;
  constexpr int kPoints = 161;
  for (int i = 0; i < kPoints; ++i) {
    const double d = r.d_axis().min + (r.d_axis().max - r.d_axis().min) * i / (kPoints - 1);
    xs.push_back(d * kCm);
    ys.push_back(r.activation(d));
  }
  // f as the representation counts it (min_bin_samples applies).
  plot::Panel p = activation_frame_1d(bins, r.frequencies(), xs, ys, r.params().threshold);
  p.x_range = d_range_cm(r);
  for (const World::TaxelView& v : views) {
    if (!std::isfinite(v.observation.distance)) continue;
    const double d = v.observation.distance * kCm;
    if (d < d_range_cm(r).min || d > d_range_cm(r).max) continue;
    p.add(plot::XMarker{d, object_colour(world, v.object), "#" + std::to_string(v.object)});
  }
  return p;
}

plot::Panel counts_plot(const Representation& r, const DBins& bins) {
  const double top = std::max({1.0, *std::max_element(bins.positive.begin(), bins.positive.end()),
                               *std::max_element(bins.negative.begin(), bins.negative.end())});
  plot::Panel p = counts_frame(bins);
  p.x_range = d_range_cm(r);
  p.y_range = plot::snapped_range({0, top}, 3);
  return p;
}

plot::Panel heatmap_plot_2d(const World& world, const Representation& r,
                            const std::vector<World::TaxelView>& views) {
  constexpr int kCols = 60, kRows = 24;
  const BinAxis& d = r.d_axis();
  const BinAxis& t = r.ttc_axis();
  std::vector<float> values(static_cast<std::size_t>(kCols * kRows));
  for (int row = 0; row < kRows; ++row)
    for (int col = 0; col < kCols; ++col) {
      const double dd = d.min + (d.max - d.min) * (col + 0.5) / kCols;
      const double tt = t.min + (t.max - t.min) * (row + 0.5) / kRows;
      values[static_cast<std::size_t>(row * kCols + col)] =
          static_cast<float>(r.activation(dd, tt));
    }
  plot::Panel p = heatmap_frame_2d();
  p.x_range = d_range_cm(r);
  p.y_range = plot::Range{t.min, t.max};
  p.add(
      plot::Heatmap{d_range_cm(r), {t.min, t.max}, kCols, kRows, std::move(values), "activation"});
  for (const World::TaxelView& v : views) {
    const double dd = v.observation.distance, tt = v.observation.ttc;
    if (!std::isfinite(dd) || !std::isfinite(tt) || dd < d.min || dd > d.max || tt < t.min ||
        tt > t.max)
      continue;
    p.add(plot::PointMarker{dd * kCm, tt, object_colour(world, v.object),
                            "#" + std::to_string(v.object)});
  }
  return p;
}

// The least heights of the plots' areas (px at the UI's font size, in proportion to the
// font in projector mode): five ticks of probability or of TTC stand apart, and the counts'
// bars on three ticks can be compared. The layout gives the panel room for them
// (inspector_least_height) unless a lesson's step needs the column for panels it asks about;
// then the plots shrink, down to kFloorShare of these heights, below which the panel
// scrolls. With more room the plots share what the panel leaves them, 60% and 40%.
constexpr float kLeastActivationArea = 80.0f, kLeastCountsArea = 48.0f, kFloorShare = 0.25f;
float font_scale() { return ImGui::GetFontSize() / kUiFontSize; }

// The height of the rows under the plots: the objects' table (its header and a row per
// object, at most four, then "and N more"; or the line that says none is in sight), then
// the receptive-field checkbox and Export.
float rows_below_plots(std::size_t objects) {
  const ImGuiStyle& style = ImGui::GetStyle();
  const float row = ImGui::GetTextLineHeight() + 2 * style.CellPadding.y;
  float h = ImGui::GetFrameHeight();  // the checkbox, the last item
  if (objects == 0) return h + ImGui::GetTextLineHeightWithSpacing();
  h += row * static_cast<float>(1 + std::min<std::size_t>(objects, 4)) + style.ItemSpacing.y;
  if (objects > 4) h += ImGui::GetTextLineHeightWithSpacing();
  return h;
}

void objects_table(const World& world, const std::vector<World::TaxelView>& views) {
  if (views.empty()) {
    ImGui::TextDisabled("No object in sight.");
    return;
  }
  const ImGuiTableFlags flags = ImGuiTableFlags_SizingStretchProp | ImGuiTableFlags_RowBg;
  if (!ImGui::BeginTable("objects", 5, flags)) return;
  ImGui::TableSetupColumn("object");
  ImGui::TableSetupColumn("D (cm)");
  ImGui::TableSetupColumn("TTC (s)");
  ImGui::TableSetupColumn("in RF");
  ImGui::TableSetupColumn("activation");
  ImGui::TableHeadersRow();
  int rows = 0;
  for (const World::TaxelView& v : views) {
    if (++rows > 4) break;
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(im_colour(object_colour(world, v.object))),
                       "#%d", v.object);
    ImGui::TableNextColumn();
    ImGui::Text("%+.1f", v.observation.distance * kCm);
    ImGui::TableNextColumn();
    if (std::isfinite(v.observation.ttc))
      ImGui::Text("%.2f", v.observation.ttc);
    else
      ImGui::TextDisabled("never");
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(v.observation.inside ? "yes" : "no");
    ImGui::TableNextColumn();
    ImGui::Text("%.2f", v.activation);
  }
  ImGui::EndTable();
  if (views.size() > 4) ImGui::TextDisabled("and %zu more", views.size() - 4);
}
}  // namespace

// ---- [SECTION] Panel ---------------------------------------------------------------------------
void draw_inspector_panel(AppState& state, double now) {
  if (!begin_panel(PanelId::Inspector, "Taxel inspector", &state.ui.inspector_panel)) return;
  const World& world = *state.world;
  const auto ref = state.inspected();
  const auto part = ref ? world.part_index(ref->part) : std::nullopt;
  if (!ref || !part) {
    ImGui::TextDisabled("Click a taxel to inspect what it learned.");
    ImGui::End();
    return;
  }
  const PartRepresentation& rep = world.pps().part(*part);
  const int index = rep.representation_of_slot(ref->slot);
  ImGui::TextUnformatted(to_string(*ref).c_str());
  ImGui::SameLine();
  if (index < 0) {
    ImGui::TextDisabled("reports to no virtual taxel (thermal pad or empty slot)");
    ImGui::End();
    return;
  }
  const int virtual_id = rep.ids()[static_cast<std::size_t>(index)];
  ImGui::TextDisabled("virtual %d (%s)", virtual_id,
                      std::string(to_string(rep.modality())).c_str());
  // The Pin button at the end of this line, with the shorter label where the longer one
  // would cover the text, on a line of its own where neither fits (long part names, a
  // narrowed panel, projector mode's larger text).
  const bool pinned = is_pinned(state, *ref);
  const char* pin = pinned ? "Unpin (P)" : "Pin to plots (P)";
  const auto button_w = [](const char* label) {
    return ImGui::CalcTextSize(label).x + 2 * ImGui::GetStyle().FramePadding.x;
  };
  const float right = ImGui::GetWindowContentRegionMax().x;
  const float room = right - (ImGui::GetItemRectMax().x - ImGui::GetWindowPos().x) -
                     ImGui::GetStyle().ItemSpacing.x;
  if (room < button_w(pin) && !pinned) pin = "Pin (P)";
  if (room >= button_w(pin))
    ImGui::SameLine(right - button_w(pin));
  else
    ImGui::SetCursorPosX(right - button_w(pin));
  if (ImGui::SmallButton(pin)) toggle_pin(state, *ref, now);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("show this taxel in the live plots");

  const Representation& r = rep.representation(index);
  const DBins bins = d_bins(r);
  const double pos = std::accumulate(bins.positive.begin(), bins.positive.end(), 0.0);
  const double neg = std::accumulate(bins.negative.begin(), bins.negative.end(), 0.0);
  ImGui::Text("%.0f samples:", pos + neg);
  ImGui::SameLine();
  ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(kPositive), "%.0f positive", pos);
  ImGui::SameLine();
  ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(kNegative), "%.0f negative", neg);
  // The Export button sits at the end of the last row (drawn below), but must be known
  // before the plots are built: it acts on the frame after the click, as ImGui buttons do.
  std::string taxel_name = to_string(*ref);  // l_forearm:207 -> l_forearm-207 in file names
  std::replace(taxel_name.begin(), taxel_name.end(), ':', '-');
  PanelExport exports(state.ui.plots.inspector_export_pressed, "inspector-" + taxel_name);
  state.ui.plots.inspector_export_pressed = false;

  const std::vector<World::TaxelView> views = world.observe_taxel(*ref);
  const bool two_d = r.modality() == Modality::D2;
  const plot::Panel activation =
      two_d ? heatmap_plot_2d(world, r, views) : activation_plot_1d(world, r, views, bins);
  const plot::Panel counts = counts_plot(r, bins);
  exports.add("activation", activation);
  exports.add("counts", counts);
  // The plots take what the rows below them leave, so that the last row (the receptive
  // field, Export) shows whole; each area keeps its floor, below which the panel scrolls.
  const float spacing = ImGui::GetStyle().ItemSpacing.y;
  const float chrome_a = plot_chrome_height(activation), chrome_c = plot_chrome_height(counts);
  const float free_h = ImGui::GetContentRegionAvail().y - rows_below_plots(views.size()) -
                       chrome_a - chrome_c - 2 * spacing;
  const float floor_a = kFloorShare * kLeastActivationArea * font_scale();
  const float floor_c = kFloorShare * kLeastCountsArea * font_scale();
  const float area_a = std::floor(std::max(floor_a, 0.60f * free_h));
  const float area_c = std::floor(std::max(floor_c, free_h - area_a));
  const auto area = [](const PlotResult& drawn) {
    const PlotTransform& t = drawn.transform;
    return ImVec4(t.min.x, t.min.y, t.max.x, t.max.y);
  };
  const PlotResult a = draw_plot(two_d ? "##heatmap" : "##activation",
                                 ImVec2(-1, chrome_a + area_a), activation, {1, 2});
  const PlotResult c = draw_plot("##counts", ImVec2(-1, chrome_c + area_c), counts, {1, 0});
  state.ui.plots.inspector_areas[0] = area(a);
  state.ui.plots.inspector_areas[1] = area(c);
  std::string exported = c.exported.empty() ? a.exported : c.exported;  // a right-click export
  if (!exports.message().empty()) exported = exports.message();
  if (!exported.empty()) state.message(exported, now, 6.0);
  objects_table(world, views);
  ImGui::Checkbox("its receptive field in 3D (F)", &state.view.show_receptive_fields);
  ImGui::SameLine(ImGui::GetWindowContentRegionMax().x - ImGui::CalcTextSize("Export").x -
                  2 * ImGui::GetStyle().FramePadding.x);
  state.ui.plots.inspector_export_pressed = ImGui::SmallButton("Export");
  state.ui.plots.inspector_export_button = item_rect();
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("both plots as PNG and CSV (or right-click one)");
  ImGui::End();
}

float inspector_least_height(float width) {
  const ImGuiStyle& style = ImGui::GetStyle();
  const float spacing = style.ItemSpacing.y;
  width -= 2 * style.WindowPadding.x;
  const float title = ImGui::GetFontSize() + 2 * style.FramePadding.y;
  const float lines = 2 * ImGui::GetTextLineHeightWithSpacing();  // the taxel, its samples
  const float chrome_a = std::max(plot_chrome_height(activation_frame_1d(), width),
                                  plot_chrome_height(heatmap_frame_2d(), width));
  const float plots = chrome_a + plot_chrome_height(counts_frame(), width) + 2 * spacing +
                      (kLeastActivationArea + kLeastCountsArea) * font_scale();
  return std::ceil(title + 2 * style.WindowPadding.y + lines + plots + rows_below_plots(1));
}

}  // namespace periskin::app
