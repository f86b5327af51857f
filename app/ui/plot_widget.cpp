// [SECTION] Geometry
// [SECTION] Widget: layout   axes, ticks that fit, the legend's place
// [SECTION] Widget: drawing  the series by layer, ticks, labels, legend, readout
#include "app/ui/plot_widget.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <type_traits>
#include <variant>

#include "app/ui/plot_export.h"
#include "core/error.h"

namespace periskin::app {

// ---- [SECTION] Geometry ------------------------------------------------------------------------
ImVec2 PlotTransform::to_pixel(double dx, double dy) const {
  const double u = x.span() > 0 ? (dx - x.min) / x.span() : 0.5;
  const double v = y.span() > 0 ? (dy - y.min) / y.span() : 0.5;
  // Clamped far outside the area so that huge values stay drawable (the clip rect cuts them).
  const double px = std::clamp(min.x + u * (max.x - min.x), min.x - 4096.0, max.x + 4096.0);
  const double py = std::clamp(max.y - v * (max.y - min.y), min.y - 4096.0, max.y + 4096.0);
  return ImVec2(static_cast<float>(px), static_cast<float>(py));
}

double PlotTransform::x_of(float px) const {
  const float w = max.x - min.x;
  return w > 0 ? x.min + (px - min.x) / w * x.span() : x.min;
}

double PlotTransform::y_of(float py) const {
  const float h = max.y - min.y;
  return h > 0 ? y.min + (max.y - py) / h * y.span() : y.min;
}

std::vector<std::vector<ImVec2>> polyline_segments(const PlotTransform& t,
                                                   std::span<const double> x,
                                                   std::span<const double> y) {
  std::vector<std::vector<ImVec2>> out;
  const std::size_t n = std::min(x.size(), y.size());
  auto finite = [&](std::size_t i) { return std::isfinite(x[i]) && std::isfinite(y[i]); };
  auto in_range = [&](std::size_t i) { return x[i] >= t.x.min && x[i] <= t.x.max; };
  // A point is kept when it is visible or next to a visible one (so lines reach the edges).
  auto keep = [&](std::size_t i) {
    if (!finite(i)) return false;
    if (in_range(i)) return true;
    return (i > 0 && finite(i - 1) && in_range(i - 1)) ||
           (i + 1 < n && finite(i + 1) && in_range(i + 1));
  };

  std::vector<ImVec2> seg;
  // The points of the current pixel column: first, lowest, highest, last.
  struct Column {
    int px = 0;
    std::array<std::size_t, 4> idx{};  // first, min y, max y, last
    std::array<ImVec2, 4> pt{};
    bool used = false;
  } col;
  auto flush = [&] {
    if (!col.used) return;
    std::array<std::size_t, 4> order = {0, 1, 2, 3};
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return col.idx[a] < col.idx[b]; });
    std::size_t last_idx = static_cast<std::size_t>(-1);
    for (std::size_t k : order) {
      if (col.idx[k] == last_idx) continue;
      last_idx = col.idx[k];
      seg.push_back(col.pt[k]);
    }
    col.used = false;
  };
  auto end_segment = [&] {
    flush();
    if (seg.size() >= 2) out.push_back(std::move(seg));
    seg.clear();
  };

  for (std::size_t i = 0; i < n; ++i) {
    if (!keep(i)) {
      end_segment();
      continue;
    }
    const ImVec2 p = t.to_pixel(x[i], y[i]);
    const int px = static_cast<int>(std::floor(p.x));
    if (col.used && px != col.px) flush();
    if (!col.used) {
      col.used = true;
      col.px = px;
      col.idx.fill(i);
      col.pt.fill(p);
      continue;
    }
    if (p.y < col.pt[1].y) col.idx[1] = i, col.pt[1] = p;
    if (p.y > col.pt[2].y) col.idx[2] = i, col.pt[2] = p;
    col.idx[3] = i;
    col.pt[3] = p;
  }
  end_segment();
  return out;
}

int nearest_index(std::span<const double> x, double value) {
  if (x.empty()) return -1;
  const auto it = std::lower_bound(x.begin(), x.end(), value);
  if (it == x.begin()) return 0;
  if (it == x.end()) return static_cast<int>(x.size()) - 1;
  const auto i = it - x.begin();
  return (value - x[static_cast<std::size_t>(i - 1)] <= x[static_cast<std::size_t>(i)] - value)
             ? static_cast<int>(i - 1)
             : static_cast<int>(i);
}

ImU32 im_colour(plot::Color c) {
  return IM_COL32(c.r, c.g, c.b, c.a);
}

plot::Color plot_colour(ImU32 c) {
  return {static_cast<std::uint8_t>((c >> IM_COL32_R_SHIFT) & 0xFF),
          static_cast<std::uint8_t>((c >> IM_COL32_G_SHIFT) & 0xFF),
          static_cast<std::uint8_t>((c >> IM_COL32_B_SHIFT) & 0xFF),
          static_cast<std::uint8_t>((c >> IM_COL32_A_SHIFT) & 0xFF)};
}

ImU32 activation_colour(double value) {
  return im_colour(plot::activation_colour(value));
}

// ---- [SECTION] Widget: layout ------------------------------------------------------------------
namespace {
constexpr ImU32 kAreaBg = IM_COL32(22, 24, 29, 235);
constexpr ImU32 kGrid = IM_COL32(255, 255, 255, 22);
constexpr ImU32 kAxis = IM_COL32(150, 156, 168, 255);
constexpr ImU32 kTickText = IM_COL32(185, 190, 200, 255);
constexpr ImU32 kLabelText = IM_COL32(215, 220, 228, 255);
constexpr float kTick = 4.0f;
constexpr float kSwatch = 16.0f, kLegendPad = 5.0f, kLegendGap = 12.0f;
constexpr int kDefaultXTicks = 5, kDefaultYTicks = 4;

plot::Range sane(plot::Range r) {
  if (!std::isfinite(r.min) || !std::isfinite(r.max)) return {0, 1};
  if (r.min > r.max) std::swap(r.min, r.max);
  if (r.max - r.min <= 0) return plot::padded_range(r.min, r.max);
  return r;
}

std::string format_value(double v, int decimals) {
  if (!std::isfinite(v)) return std::isnan(v) ? "-" : (v > 0 ? "inf" : "-inf");
  return plot::format_tick(v, decimals);
}

void dashed_hline(ImDrawList* dl, float x0, float x1, float y, ImU32 colour, float thickness) {
  for (float x = x0; x < x1; x += 10.0f)
    dl->AddLine(ImVec2(x, y), ImVec2(std::min(x + 6.0f, x1), y), colour, thickness);
}

void dashed_vline(ImDrawList* dl, float x, float y0, float y1, ImU32 colour, float thickness) {
  for (float y = y0; y < y1; y += 10.0f)
    dl->AddLine(ImVec2(x, y), ImVec2(x, std::min(y + 6.0f, y1)), colour, thickness);
}

struct LegendEntry {
  std::string name;
  ImU32 colour;
  int kind;  // 0 line, 1 box, 2 dashed line
};

// Lines, bars, reference lines, spans, then what only figures used to have.
std::vector<LegendEntry> legend_entries(const plot::Panel& p) {
  std::vector<LegendEntry> e;
  auto each = [&](auto pick) {
    for (const plot::Series& s : p.series) std::visit(pick, s);
  };
  each([&](const auto& v) {
    using T = std::decay_t<decltype(v)>;
    if constexpr (std::is_same_v<T, plot::Line>)
      if (!v.label.empty() && p.legend_lists_lines) e.push_back({v.label, im_colour(v.color), 0});
  });
  each([&](const auto& v) {
    if constexpr (std::is_same_v<std::decay_t<decltype(v)>, plot::Bars>)
      if (!v.label.empty()) e.push_back({v.label, im_colour(v.fill), 1});
  });
  each([&](const auto& v) {
    if constexpr (std::is_same_v<std::decay_t<decltype(v)>, plot::HLine>)
      if (!v.label.empty()) e.push_back({v.label, im_colour(v.color), v.dashed ? 2 : 0});
  });
  each([&](const auto& v) {
    using T = std::decay_t<decltype(v)>;
    if constexpr (std::is_same_v<T, plot::XSpan> || std::is_same_v<T, plot::YSpan>)
      if (!v.label.empty()) e.push_back({v.label, im_colour(v.fill), 1});
  });
  each([&](const auto& v) {
    using T = std::decay_t<decltype(v)>;
    if constexpr (std::is_same_v<T, plot::Band>)
      if (!v.label.empty()) e.push_back({v.label, im_colour(v.fill), 1});
    if constexpr (std::is_same_v<T, plot::VLine>)
      if (!v.label.empty()) e.push_back({v.label, im_colour(v.color), v.dashed ? 2 : 0});
  });
  return e;
}

float legend_row_width(const std::vector<LegendEntry>& e) {
  float w = 0;
  for (const auto& x : e) w += kSwatch + 5.0f + ImGui::CalcTextSize(x.name.c_str()).x + kLegendGap;
  return e.empty() ? 0.0f : w - kLegendGap;
}

void draw_legend_entry(ImDrawList* dl, const LegendEntry& x, float sx, float y) {
  const float fh = ImGui::GetTextLineHeight();
  const float cy = y + fh * 0.5f;
  if (x.kind == 1)
    dl->AddRectFilled(ImVec2(sx + 2, y + 3), ImVec2(sx + kSwatch - 2, y + fh - 3), x.colour);
  else if (x.kind == 2)
    dashed_hline(dl, sx, sx + kSwatch, cy, x.colour, 2.0f);
  else
    dl->AddLine(ImVec2(sx, cy), ImVec2(sx + kSwatch, cy), x.colour, 2.0f);
  dl->AddText(ImVec2(sx + kSwatch + 5.0f, y), kLabelText, x.name.c_str());
}

enum class LegendRow { Above, Below, Inside };

// The rows around a plot's area on a width of `width` px: the y label (and maybe the legend)
// on top; the x ticks, the x label and maybe the legend under the area.
struct PlotRows {
  float top = 0, bottom = 0;
  LegendRow legend = LegendRow::Inside;
  std::vector<LegendEntry> entries;
};

PlotRows plot_rows(const plot::Panel& panel, float width) {
  PlotRows rows;
  const float fh = ImGui::GetTextLineHeight();
  rows.top = panel.y_label.empty() ? 4.0f : fh + 3.0f;
  rows.bottom = kTick + fh + (panel.x_label.empty() ? 2.0f : fh + 2.0f);
  if (panel.legend != plot::LegendPlace::None) rows.entries = legend_entries(panel);
  const float legend_w = legend_row_width(rows.entries);
  const float y_label_w =
      panel.y_label.empty() ? 0.0f : ImGui::CalcTextSize(panel.y_label.c_str()).x + 16.0f;
  if (!rows.entries.empty() && !panel.y_label.empty() && y_label_w + legend_w <= width - 8.0f) {
    rows.legend = LegendRow::Above;
  } else if (!rows.entries.empty() && legend_w <= width - 8.0f) {
    rows.legend = LegendRow::Below;
    rows.bottom += fh + 2.0f;
  }
  return rows;
}

void draw_legend(ImDrawList* dl, const PlotTransform& t, const std::vector<LegendEntry>& e,
                 LegendRow place, float row_y, bool left) {
  if (e.empty()) return;
  if (place == LegendRow::Above || place == LegendRow::Below) {
    // One row, right-aligned with the plot area: the data stay uncovered.
    float x = t.max.x - legend_row_width(e);
    for (const LegendEntry& en : e) {
      draw_legend_entry(dl, en, x, row_y);
      x += kSwatch + 5.0f + ImGui::CalcTextSize(en.name.c_str()).x + kLegendGap;
    }
    return;
  }
  const float fh = ImGui::GetTextLineHeight();
  float w = 0;
  for (const LegendEntry& x : e) w = std::max(w, ImGui::CalcTextSize(x.name.c_str()).x);
  const float box_w = kLegendPad + kSwatch + 5.0f + w + kLegendPad;
  const float box_h = kLegendPad + e.size() * fh + kLegendPad;
  const float x0 = left ? t.min.x + 6.0f : t.max.x - 6.0f - box_w;
  const float y0 = t.min.y + 6.0f;
  dl->AddRectFilled(ImVec2(x0, y0), ImVec2(x0 + box_w, y0 + box_h), IM_COL32(16, 18, 22, 200),
                    3.0f);
  for (std::size_t i = 0; i < e.size(); ++i)
    draw_legend_entry(dl, e[i], x0 + kLegendPad, y0 + kLegendPad + i * fh);
}

std::vector<std::string> hover_lines(const plot::Panel& p, const PlotResult& r,
                                     const PlotReadout& readout, double hx, double hy) {
  const int xd = readout.x_decimals >= 0 ? readout.x_decimals : r.x_ticks.decimals + 1;
  const int yd = readout.y_decimals >= 0 ? readout.y_decimals : r.y_ticks.decimals + 2;
  std::vector<std::string> out;
  out.push_back((p.x_label.empty() ? std::string("x") : p.x_label) + "  " + format_value(hx, xd));
  for (const plot::Series& s : p.series)
    if (const auto* l = std::get_if<plot::Line>(&s); l && !l->label.empty()) {
      const std::size_t n = std::min(l->x.size(), l->y.size());
      const int i = nearest_index(std::span<const double>(l->x).first(n), hx);
      if (i >= 0)
        out.push_back(l->label + "  " + format_value(l->y[static_cast<std::size_t>(i)], yd));
    }
  for (const plot::Series& s : p.series)
    if (const auto* b = std::get_if<plot::Bars>(&s); b && !b->label.empty()) {
      const std::size_t n = std::min({b->left.size(), b->right.size(), b->height.size()});
      for (std::size_t i = 0; i < n; ++i)
        if (hx >= b->left[i] && hx < b->right[i]) {
          out.push_back(b->label + "  " + format_value(b->height[i], yd));
          break;
        }
    }
  for (const plot::Series& s : p.series)
    if (const auto* h = std::get_if<plot::Heatmap>(&s)) {
      if (h->cols <= 0 || h->rows <= 0 ||
          h->values.size() < static_cast<std::size_t>(h->cols) * static_cast<std::size_t>(h->rows))
        continue;
      if (hx < h->x.min || hx > h->x.max || hy < h->y.min || hy > h->y.max) continue;
      const int c =
          std::clamp(static_cast<int>((hx - h->x.min) / h->x.span() * h->cols), 0, h->cols - 1);
      const int rr =
          std::clamp(static_cast<int>((hy - h->y.min) / h->y.span() * h->rows), 0, h->rows - 1);
      out.push_back((p.y_label.empty() ? std::string("y") : p.y_label) + "  " +
                    format_value(hy, yd));
      out.push_back(h->label + "  " +
                    format_value(h->values[static_cast<std::size_t>(rr) * h->cols + c], 2));
    }
  return out;
}

template <class T>
bool has(const plot::Panel& p) {
  return std::any_of(p.series.begin(), p.series.end(),
                     [](const plot::Series& s) { return std::holds_alternative<T>(s); });
}
}  // namespace

float plot_chrome_height(const plot::Panel& panel, float width) {
  if (width <= 0) width = std::max(ImGui::GetContentRegionAvail().x, 60.0f);
  const PlotRows rows = plot_rows(panel, width);
  return rows.top + rows.bottom;
}

// ---- [SECTION] Widget: drawing -----------------------------------------------------------------
PlotResult draw_plot(const char* id, ImVec2 size, const plot::Panel& panel,
                     const PlotReadout& readout) {
  PlotResult result;
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const float fh = ImGui::GetTextLineHeight();
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  if (size.x <= 0) size.x = std::max(ImGui::GetContentRegionAvail().x, 60.0f);
  if (size.y <= 0) size.y = 120.0f;
  const plot::Range xr = sane(panel.shown_x_range()), yr = sane(panel.shown_y_range());
  const int x_target = panel.x_ticks > 0 ? panel.x_ticks : kDefaultXTicks;
  const int y_target = panel.y_ticks > 0 ? panel.y_ticks : kDefaultYTicks;
  const bool heatmap = has<plot::Heatmap>(panel);

  // The rows around the area (plot_rows).
  const PlotRows rows = plot_rows(panel, size.x);
  const float top = rows.top, bottom = rows.bottom;
  const std::vector<LegendEntry>& legend = rows.entries;
  result.legend_entries = static_cast<int>(legend.size());
  const LegendRow legend_place = rows.legend;
  const float area_top = std::floor(origin.y + top);
  const float area_bottom = std::max(std::floor(origin.y + size.y - bottom), area_top + 10);

  // y ticks whose labels stand apart on this height; their widest label sets the left margin.
  result.y_ticks = plot::fitted_axis_ticks(yr, y_target, area_bottom - area_top, fh * 0.85f,
                                           panel.y_integer ? 1.0 : 0.0);
  std::vector<std::string> ylabels;
  float ylabel_w = 0;
  for (double v : result.y_ticks.values) {
    ylabels.push_back(plot::format_tick(v, result.y_ticks.decimals));
    ylabel_w = std::max(ylabel_w, ImGui::CalcTextSize(ylabels.back().c_str()).x);
  }
  const float left = ylabel_w + kTick + 4.0f;
  // x ticks likewise across the width; the last label may reach past the area.
  auto labels_of = [](const plot::AxisTicks& t, float& widest) {
    std::vector<std::string> out;
    widest = 0;
    for (double v : t.values) {
      out.push_back(plot::format_tick(v, t.decimals));
      widest = std::max(widest, ImGui::CalcTextSize(out.back().c_str()).x);
    }
    return out;
  };
  auto right_margin = [&](const std::vector<std::string>& labels) {
    const float last = labels.empty() ? 0.0f : ImGui::CalcTextSize(labels.back().c_str()).x;
    float right = std::max(6.0f, last * 0.5f + 2.0f);
    if (heatmap) right = std::max(right, 12.0f + 10.0f + ImGui::CalcTextSize("1.0").x + 4.0f);
    return right;
  };
  float xlabel_w = 0;
  const plot::AxisTicks x_first = plot::axis_ticks(xr, x_target);
  std::vector<std::string> xlabels = labels_of(x_first, xlabel_w);
  float right = right_margin(xlabels);
  result.x_ticks = plot::fitted_axis_ticks(
      xr, x_target, std::floor(origin.x + size.x - right) - std::floor(origin.x + left),
      xlabel_w + 8.0f, panel.x_integer ? 1.0 : 0.0);
  if (result.x_ticks.values != x_first.values) {
    xlabels = labels_of(result.x_ticks, xlabel_w);
    right = right_margin(xlabels);
  }

  PlotTransform& t = result.transform;
  t.min = ImVec2(std::floor(origin.x + left), area_top);
  t.max = ImVec2(std::floor(origin.x + size.x - right), std::floor(origin.y + size.y - bottom));
  if (t.max.x < t.min.x + 10) t.max.x = t.min.x + 10;
  if (t.max.y < t.min.y + 10) t.max.y = t.min.y + 10;
  t.x = xr;
  t.y = yr;

  // The whole frame is one item: it takes the mouse, so dragging on a plot does not
  // turn the camera.
  ImGui::InvisibleButton(id, size);
  const ImVec2 mouse = ImGui::GetIO().MousePos;
  result.hovered = ImGui::IsItemHovered() && t.contains(mouse);
  if (ImGui::BeginPopupContextItem()) {
    if (ImGui::MenuItem("Export PNG and CSV")) {
      std::string name = id;
      name.erase(0, name.find_first_not_of('#'));
      const std::filesystem::path stem = export_stem(name.empty() ? "plot" : name);
      try {
        export_panel(panel, stem);
        result.exported = "exported " + stem.string() + ".png and .csv";
      } catch (const Error& e) {
        result.exported = e.what();
      }
    }
    ImGui::EndPopup();
  }

  auto layer = [&](auto draw_one) {
    for (const plot::Series& s : panel.series) std::visit(draw_one, s);
  };
  // Area and grid.
  dl->AddRectFilled(t.min, t.max, kAreaBg);
  dl->PushClipRect(t.min, ImVec2(t.max.x + 1, t.max.y + 1), true);
  layer([&](const auto& h) {
    if constexpr (std::is_same_v<std::decay_t<decltype(h)>, plot::Heatmap>) {
      if (h.cols <= 0 || h.rows <= 0 ||
          h.values.size() < static_cast<std::size_t>(h.cols) * static_cast<std::size_t>(h.rows))
        return;
      for (int r = 0; r < h.rows; ++r)
        for (int c = 0; c < h.cols; ++c) {
          const double x0 = h.x.min + h.x.span() * c / h.cols,
                       x1 = h.x.min + h.x.span() * (c + 1) / h.cols;
          const double y0 = h.y.min + h.y.span() * r / h.rows,
                       y1 = h.y.min + h.y.span() * (r + 1) / h.rows;
          const ImVec2 a = t.to_pixel(x0, y1), b = t.to_pixel(x1, y0);
          dl->AddRectFilled(ImVec2(std::floor(a.x), std::floor(a.y)),
                            ImVec2(std::ceil(b.x), std::ceil(b.y)),
                            activation_colour(h.values[static_cast<std::size_t>(r) * h.cols + c]));
        }
    }
  });
  if (panel.grid) {
    for (double v : result.x_ticks.values) {
      const float x = std::round(t.to_pixel(v, 0).x);
      dl->AddLine(ImVec2(x, t.min.y), ImVec2(x, t.max.y), kGrid);
    }
    for (double v : result.y_ticks.values) {
      const float y = std::round(t.to_pixel(0, v).y);
      dl->AddLine(ImVec2(t.min.x, y), ImVec2(t.max.x, y), kGrid);
    }
  }
  layer([&](const auto& b) {
    using T = std::decay_t<decltype(b)>;
    if constexpr (std::is_same_v<T, plot::XSpan>)
      dl->AddRectFilled(ImVec2(t.to_pixel(std::min(b.from, b.to), 0).x, t.min.y),
                        ImVec2(t.to_pixel(std::max(b.from, b.to), 0).x, t.max.y),
                        im_colour(b.fill));
    if constexpr (std::is_same_v<T, plot::YSpan>)
      dl->AddRectFilled(ImVec2(t.min.x, t.to_pixel(0, std::max(b.from, b.to)).y),
                        ImVec2(t.max.x, t.to_pixel(0, std::min(b.from, b.to)).y),
                        im_colour(b.fill));
  });
  const double base = std::clamp(0.0, yr.min, yr.max);
  layer([&](const auto& b) {
    if constexpr (std::is_same_v<std::decay_t<decltype(b)>, plot::Bars>) {
      const std::size_t n = std::min({b.left.size(), b.right.size(), b.height.size()});
      for (std::size_t i = 0; i < n; ++i) {
        if (!std::isfinite(b.height[i]) || b.height[i] == base) continue;
        ImVec2 p0 = t.to_pixel(b.left[i], std::max(b.height[i], base));
        ImVec2 p1 = t.to_pixel(b.right[i], std::min(b.height[i], base));
        p0.x = std::floor(p0.x) + 1.0f;  // a pixel of air between neighbouring bars
        p1.x = std::floor(p1.x);
        if (p1.x <= p0.x) p1.x = p0.x + 1.0f;
        dl->AddRectFilled(p0, p1, im_colour(b.fill));
        if (b.edge.a > 0) dl->AddRect(p0, p1, im_colour(b.edge));
      }
    }
  });
  layer([&](const auto& b) {
    if constexpr (std::is_same_v<std::decay_t<decltype(b)>, plot::Band>) {
      const std::size_t n = std::min({b.x.size(), b.lower.size(), b.upper.size()});
      for (std::size_t i = 0; i + 1 < n; ++i) {
        const double xs[2] = {b.x[i], b.x[i + 1]};
        if (!std::isfinite(xs[0]) || !std::isfinite(xs[1]) || !std::isfinite(b.lower[i]) ||
            !std::isfinite(b.upper[i]) || !std::isfinite(b.lower[i + 1]) ||
            !std::isfinite(b.upper[i + 1]))
          continue;
        const ImVec2 quad[4] = {t.to_pixel(xs[0], b.lower[i]), t.to_pixel(xs[1], b.lower[i + 1]),
                                t.to_pixel(xs[1], b.upper[i + 1]), t.to_pixel(xs[0], b.upper[i])};
        dl->AddConvexPolyFilled(quad, 4, im_colour(b.fill));
      }
    }
  });
  layer([&](const auto& l) {
    if constexpr (std::is_same_v<std::decay_t<decltype(l)>, plot::Line>)
      for (const auto& seg : polyline_segments(t, l.x, l.y))
        dl->AddPolyline(seg.data(), static_cast<int>(seg.size()), im_colour(l.color),
                        ImDrawFlags_None, static_cast<float>(l.width));
  });
  layer([&](const auto& h) {
    using T = std::decay_t<decltype(h)>;
    if constexpr (std::is_same_v<T, plot::HLine>) {
      if (!std::isfinite(h.y)) return;
      const float y = std::round(t.to_pixel(0, h.y).y) + 0.5f;
      const float w = static_cast<float>(h.width);
      if (h.dashed)
        dashed_hline(dl, t.min.x, t.max.x, y, im_colour(h.color), w);
      else
        dl->AddLine(ImVec2(t.min.x, y), ImVec2(t.max.x, y), im_colour(h.color), w);
    }
    if constexpr (std::is_same_v<T, plot::VLine>) {
      if (!std::isfinite(h.x)) return;
      const float x = std::round(t.to_pixel(h.x, 0).x) + 0.5f;
      const float w = static_cast<float>(h.width);
      if (h.dashed)
        dashed_vline(dl, x, t.min.y, t.max.y, im_colour(h.color), w);
      else
        dl->AddLine(ImVec2(x, t.min.y), ImVec2(x, t.max.y), im_colour(h.color), w);
    }
  });
  layer([&](const auto& m) {
    using T = std::decay_t<decltype(m)>;
    if constexpr (std::is_same_v<T, plot::XMarker>) {
      const ImU32 colour = im_colour(m.color);
      const float x = std::round(t.to_pixel(m.x, 0).x) + 0.5f;
      dl->AddLine(ImVec2(x, t.min.y), ImVec2(x, t.max.y), colour, 1.5f);
      dl->AddTriangleFilled(ImVec2(x - 5, t.max.y), ImVec2(x + 5, t.max.y), ImVec2(x, t.max.y - 7),
                            colour);
      if (!m.tag.empty()) {  // right of the line, or left of it near the right edge
        const float w = ImGui::CalcTextSize(m.tag.c_str()).x;
        const float lx = x + 3 + w > t.max.x ? x - 3 - w : x + 3;
        dl->AddText(ImVec2(lx, t.min.y + 1), colour, m.tag.c_str());
      }
    }
    if constexpr (std::is_same_v<T, plot::PointMarker>) {
      const ImU32 colour = im_colour(m.color);
      const ImVec2 p = t.to_pixel(m.x, m.y);
      dl->AddCircle(p, 5.0f, IM_COL32(0, 0, 0, 200), 16, 3.5f);
      dl->AddCircle(p, 5.0f, colour, 16, 2.0f);
      if (!m.tag.empty()) dl->AddText(ImVec2(p.x + 7, p.y - fh * 0.5f), colour, m.tag.c_str());
    }
    if constexpr (std::is_same_v<T, plot::Text>) {
      if (!std::isfinite(m.x) || !std::isfinite(m.y)) return;
      const ImVec2 p = t.to_pixel(m.x, m.y);
      const float w = ImGui::CalcTextSize(m.text.c_str()).x;
      const float shift = m.align == plot::HAlign::Left     ? 0.0f
                          : m.align == plot::HAlign::Centre ? w * 0.5f
                                                            : w;
      dl->AddText(ImVec2(p.x - shift, p.y - fh * 0.5f), im_colour(m.color), m.text.c_str());
    }
  });
  dl->PopClipRect();
  dl->AddRect(ImVec2(t.min.x - 0.5f, t.min.y - 0.5f), ImVec2(t.max.x + 0.5f, t.max.y + 0.5f),
              kAxis);

  // Ticks and their labels.
  for (std::size_t i = 0; i < result.x_ticks.values.size(); ++i) {
    const float x = std::round(t.to_pixel(result.x_ticks.values[i], 0).x);
    dl->AddLine(ImVec2(x, t.max.y), ImVec2(x, t.max.y + kTick), kAxis);
    const float w = ImGui::CalcTextSize(xlabels[i].c_str()).x;
    dl->AddText(ImVec2(x - w * 0.5f, t.max.y + kTick + 1), kTickText, xlabels[i].c_str());
  }
  for (std::size_t i = 0; i < result.y_ticks.values.size(); ++i) {
    const float y = std::round(t.to_pixel(0, result.y_ticks.values[i]).y);
    dl->AddLine(ImVec2(t.min.x - kTick, y), ImVec2(t.min.x, y), kAxis);
    const float w = ImGui::CalcTextSize(ylabels[i].c_str()).x;
    dl->AddText(ImVec2(t.min.x - kTick - 3 - w, y - fh * 0.5f), kTickText, ylabels[i].c_str());
  }
  if (!panel.x_label.empty()) {
    const float w = ImGui::CalcTextSize(panel.x_label.c_str()).x;
    dl->AddText(ImVec2((t.min.x + t.max.x - w) * 0.5f, t.max.y + kTick + fh + 1), kLabelText,
                panel.x_label.c_str());
  }
  if (!panel.y_label.empty())
    dl->AddText(ImVec2(origin.x, origin.y), kLabelText, panel.y_label.c_str());
  if (!panel.title.empty()) {  // figures' titles: centred over the y label's row
    const float w = ImGui::CalcTextSize(panel.title.c_str()).x;
    dl->AddText(ImVec2((t.min.x + t.max.x - w) * 0.5f, origin.y), kLabelText, panel.title.c_str());
  }

  // Colour scale of the heat map.
  if (heatmap) {
    const float x0 = t.max.x + 12.0f, x1 = x0 + 10.0f;
    constexpr int kSteps = 24;
    for (int i = 0; i < kSteps; ++i) {
      const float y0 = t.max.y - (t.max.y - t.min.y) * (i + 1) / kSteps;
      const float y1 = t.max.y - (t.max.y - t.min.y) * i / kSteps;
      dl->AddRectFilled(ImVec2(x0, std::floor(y0)), ImVec2(x1, std::ceil(y1)),
                        activation_colour((i + 0.5) / kSteps));
    }
    dl->AddRect(ImVec2(x0 - 0.5f, t.min.y - 0.5f), ImVec2(x1 + 0.5f, t.max.y + 0.5f), kAxis);
    dl->AddText(ImVec2(x1 + 3, t.min.y - 2), kTickText, "1");
    dl->AddText(ImVec2(x1 + 3, t.max.y - fh + 2), kTickText, "0");
  }

  draw_legend(
      dl, t, legend, legend_place,
      legend_place == LegendRow::Above ? origin.y : origin.y + size.y - fh - 1.0f,
      panel.legend == plot::LegendPlace::TopLeft || panel.legend == plot::LegendPlace::BottomLeft);

  if (result.hovered) {
    result.hover_x = t.x_of(mouse.x);
    result.hover_y = t.y_of(mouse.y);
    result.readout = hover_lines(panel, result, readout, result.hover_x, result.hover_y);
    dl->AddLine(ImVec2(std::round(mouse.x) + 0.5f, t.min.y),
                ImVec2(std::round(mouse.x) + 0.5f, t.max.y), IM_COL32(255, 255, 255, 70));
    ImGui::BeginTooltip();
    for (const std::string& s : result.readout) ImGui::TextUnformatted(s.c_str());
    ImGui::EndTooltip();
  }
  return result;
}

}  // namespace periskin::app
