// [SECTION] Geometry
// [SECTION] Plot: description
// [SECTION] Plot: drawing
#include "app/ui/plot_widget.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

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

ImU32 activation_colour(double value) {
  if (!std::isfinite(value)) value = 0;
  value = std::clamp(value, 0.0, 1.0);
  struct Stop {
    double at;
    float r, g, b;
  };
  // Dark at 0, a clear green at the threshold range (0.3-0.5), pale at 1.
  static constexpr Stop kStops[] = {{0.00, 0.16f, 0.18f, 0.22f},
                                    {0.20, 0.12f, 0.36f, 0.22f},
                                    {0.45, 0.16f, 0.62f, 0.30f},
                                    {0.75, 0.38f, 0.86f, 0.40f},
                                    {1.00, 0.85f, 0.98f, 0.60f}};
  for (std::size_t i = 1; i < std::size(kStops); ++i) {
    if (value <= kStops[i].at) {
      const Stop& a = kStops[i - 1];
      const Stop& b = kStops[i];
      const float u = static_cast<float>((value - a.at) / (b.at - a.at));
      return ImGui::ColorConvertFloat4ToU32(
          ImVec4(a.r + u * (b.r - a.r), a.g + u * (b.g - a.g), a.b + u * (b.b - a.b), 1.0f));
    }
  }
  const Stop& l = kStops[std::size(kStops) - 1];
  return ImGui::ColorConvertFloat4ToU32(ImVec4(l.r, l.g, l.b, 1.0f));
}

// ---- [SECTION] Plot: description ---------------------------------------------------------------
Plot::Plot(const char* id, ImVec2 size) : id_(id), size_(size) {}

namespace {
plot::Range sane(plot::Range r) {
  if (!std::isfinite(r.min) || !std::isfinite(r.max)) return {0, 1};
  if (r.min > r.max) std::swap(r.min, r.max);
  if (r.max - r.min <= 0) return plot::padded_range(r.min, r.max);
  return r;
}
}  // namespace

void Plot::x_axis(plot::Range range, std::string label, int ticks) {
  x_range_ = sane(range);
  x_label_ = std::move(label);
  x_ticks_ = ticks;
}

void Plot::y_axis(plot::Range range, std::string label, int ticks) {
  y_range_ = sane(range);
  y_label_ = std::move(label);
  y_ticks_ = ticks;
}

void Plot::readout_decimals(int x_decimals, int y_decimals) {
  x_decimals_ = x_decimals;
  y_decimals_ = y_decimals;
}

void Plot::line(std::string name, std::span<const double> x, std::span<const double> y,
                ImU32 colour, float thickness) {
  lines_.push_back({std::move(name), x, y, colour, thickness});
}

void Plot::bars(std::string name, std::span<const double> x, std::span<const double> height,
                double width, ImU32 colour, double offset) {
  bars_.push_back({std::move(name), x, height, width, offset, colour});
}

void Plot::x_span(double x0, double x1, ImU32 colour, std::string name) {
  bands_.push_back({true, std::min(x0, x1), std::max(x0, x1), colour, std::move(name)});
}

void Plot::y_band(double y0, double y1, ImU32 colour, std::string name) {
  bands_.push_back({false, std::min(y0, y1), std::max(y0, y1), colour, std::move(name)});
}

void Plot::hline(double y, ImU32 colour, std::string name, bool dashed) {
  hlines_.push_back({y, colour, std::move(name), dashed});
}

void Plot::vmarker(double x, ImU32 colour, std::string label) {
  markers_.push_back({true, x, 0, colour, std::move(label)});
}

void Plot::point(double x, double y, ImU32 colour, std::string label) {
  markers_.push_back({false, x, y, colour, std::move(label)});
}

void Plot::heatmap(std::string name, plot::Range x_range, plot::Range y_range, int cols, int rows,
                   std::span<const float> values) {
  if (cols <= 0 || rows <= 0 || values.size() < static_cast<std::size_t>(cols) * rows) return;
  heatmaps_.push_back({std::move(name), x_range, y_range, cols, rows, values});
}

// ---- [SECTION] Plot: drawing -------------------------------------------------------------------
namespace {
constexpr ImU32 kAreaBg = IM_COL32(22, 24, 29, 235);
constexpr ImU32 kGrid = IM_COL32(255, 255, 255, 22);
constexpr ImU32 kAxis = IM_COL32(150, 156, 168, 255);
constexpr ImU32 kTickText = IM_COL32(185, 190, 200, 255);
constexpr ImU32 kLabelText = IM_COL32(215, 220, 228, 255);
constexpr float kTick = 4.0f;

std::string format_value(double v, int decimals) {
  if (!std::isfinite(v)) return std::isnan(v) ? "-" : (v > 0 ? "inf" : "-inf");
  return plot::format_tick(v, decimals);
}

void dashed_hline(ImDrawList* dl, float x0, float x1, float y, ImU32 colour, float thickness) {
  for (float x = x0; x < x1; x += 10.0f)
    dl->AddLine(ImVec2(x, y), ImVec2(std::min(x + 6.0f, x1), y), colour, thickness);
}
}  // namespace

std::vector<std::string> Plot::hover_lines(double hx, double hy) const {
  const plot::AxisTicks xt = plot::axis_ticks(x_range_, x_ticks_);
  const plot::AxisTicks yt = plot::axis_ticks(y_range_, y_ticks_);
  const int xd = x_decimals_ >= 0 ? x_decimals_ : xt.decimals + 1;
  const int yd = y_decimals_ >= 0 ? y_decimals_ : yt.decimals + 2;
  std::vector<std::string> out;
  out.push_back((x_label_.empty() ? std::string("x") : x_label_) + "  " + format_value(hx, xd));
  for (const Line& l : lines_) {
    if (l.name.empty()) continue;
    const std::size_t n = std::min(l.x.size(), l.y.size());
    const int i = nearest_index(l.x.first(n), hx);
    if (i < 0) continue;
    out.push_back(l.name + "  " + format_value(l.y[static_cast<std::size_t>(i)], yd));
  }
  for (const Bars& b : bars_) {
    if (b.name.empty()) continue;
    const std::size_t n = std::min(b.x.size(), b.h.size());
    for (std::size_t i = 0; i < n; ++i) {
      const double c = b.x[i] + b.offset;
      if (hx >= c - b.width / 2 && hx < c + b.width / 2) {
        out.push_back(b.name + "  " + format_value(b.h[i], yd));
        break;
      }
    }
  }
  for (const Heatmap& h : heatmaps_) {
    if (hx < h.x.min || hx > h.x.max || hy < h.y.min || hy > h.y.max) continue;
    const int c = std::clamp(static_cast<int>((hx - h.x.min) / h.x.span() * h.cols), 0, h.cols - 1);
    const int r = std::clamp(static_cast<int>((hy - h.y.min) / h.y.span() * h.rows), 0, h.rows - 1);
    out.push_back((y_label_.empty() ? std::string("y") : y_label_) + "  " + format_value(hy, yd));
    out.push_back(h.name + "  " +
                  format_value(h.values[static_cast<std::size_t>(r) * h.cols + c], 2));
  }
  return out;
}

std::vector<Plot::LegendEntry> Plot::legend_entries() const {
  std::vector<LegendEntry> e;
  for (const Line& l : lines_)
    if (!l.name.empty() && legend_lines_) e.push_back({l.name, l.colour, 0});
  for (const Bars& b : bars_)
    if (!b.name.empty()) e.push_back({b.name, b.colour, 1});
  for (const HLine& h : hlines_)
    if (!h.name.empty()) e.push_back({h.name, h.colour, h.dashed ? 2 : 0});
  for (const Band& b : bands_)
    if (!b.name.empty()) e.push_back({b.name, b.colour, 1});
  return e;
}

namespace {
constexpr float kSwatch = 16.0f, kLegendPad = 5.0f, kLegendGap = 12.0f;

float legend_row_width(const std::vector<Plot::LegendEntry>& e) {
  float w = 0;
  for (const auto& x : e) w += kSwatch + 5.0f + ImGui::CalcTextSize(x.name.c_str()).x + kLegendGap;
  return e.empty() ? 0.0f : w - kLegendGap;
}

void draw_legend_entry(ImDrawList* dl, const Plot::LegendEntry& x, float sx, float y) {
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
}  // namespace

void Plot::draw_legend(ImDrawList* dl, const PlotTransform& t, const std::vector<LegendEntry>& e,
                       LegendPlace place, float row_y) const {
  if (e.empty()) return;
  if (place == LegendPlace::Above || place == LegendPlace::Below) {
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
  const float x0 = legend_left_ ? t.min.x + 6.0f : t.max.x - 6.0f - box_w;
  const float y0 = t.min.y + 6.0f;
  dl->AddRectFilled(ImVec2(x0, y0), ImVec2(x0 + box_w, y0 + box_h), IM_COL32(16, 18, 22, 200),
                    3.0f);
  for (std::size_t i = 0; i < e.size(); ++i)
    draw_legend_entry(dl, e[i], x0 + kLegendPad, y0 + kLegendPad + i * fh);
}

PlotResult Plot::draw() {
  PlotResult result;
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const float fh = ImGui::GetTextLineHeight();
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  ImVec2 size = size_;
  if (size.x <= 0) size.x = std::max(ImGui::GetContentRegionAvail().x, 60.0f);
  if (size.y <= 0) size.y = 120.0f;

  result.x_ticks = plot::axis_ticks(x_range_, x_ticks_);
  result.y_ticks = plot::axis_ticks(y_range_, y_ticks_);
  std::vector<std::string> ylabels;
  float ylabel_w = 0;
  for (double v : result.y_ticks.values) {
    ylabels.push_back(plot::format_tick(v, result.y_ticks.decimals));
    ylabel_w = std::max(ylabel_w, ImGui::CalcTextSize(ylabels.back().c_str()).x);
  }
  std::vector<std::string> xlabels;
  for (double v : result.x_ticks.values)
    xlabels.push_back(plot::format_tick(v, result.x_ticks.decimals));
  const float last_xlabel_w =
      xlabels.empty() ? 0.0f : ImGui::CalcTextSize(xlabels.back().c_str()).x;

  const float left = ylabel_w + kTick + 4.0f;
  const float top = y_label_.empty() ? 4.0f : fh + 3.0f;
  float bottom = kTick + fh + (x_label_.empty() ? 2.0f : fh + 2.0f);

  // The legend: in the row of the y label when it fits there, else in a row of its own
  // under the x axis when it fits the width, else in a box inside the plot.
  const std::vector<LegendEntry> legend = legend_entries();
  result.legend_entries = static_cast<int>(legend.size());
  const float legend_w = legend_row_width(legend);
  const float y_label_w = y_label_.empty() ? 0.0f : ImGui::CalcTextSize(y_label_.c_str()).x + 16.0f;
  LegendPlace legend_place = LegendPlace::Inside;
  if (!legend.empty() && !y_label_.empty() && y_label_w + legend_w <= size.x - 8.0f) {
    legend_place = LegendPlace::Above;
  } else if (!legend.empty() && legend_w <= size.x - 8.0f) {
    legend_place = LegendPlace::Below;
    bottom += fh + 2.0f;
  }
  float right = std::max(6.0f, last_xlabel_w * 0.5f + 2.0f);
  if (!heatmaps_.empty())
    right = std::max(right, 12.0f + 10.0f + ImGui::CalcTextSize("1.0").x + 4.0f);

  PlotTransform& t = result.transform;
  t.min = ImVec2(std::floor(origin.x + left), std::floor(origin.y + top));
  t.max = ImVec2(std::floor(origin.x + size.x - right), std::floor(origin.y + size.y - bottom));
  if (t.max.x < t.min.x + 10) t.max.x = t.min.x + 10;
  if (t.max.y < t.min.y + 10) t.max.y = t.min.y + 10;
  t.x = x_range_;
  t.y = y_range_;

  // The whole frame is one item: it takes the mouse, so dragging on a plot does not
  // turn the camera.
  ImGui::InvisibleButton(id_.c_str(), size);
  const ImVec2 mouse = ImGui::GetIO().MousePos;
  result.hovered = ImGui::IsItemHovered() && t.contains(mouse);

  // Area and grid.
  dl->AddRectFilled(t.min, t.max, kAreaBg);
  dl->PushClipRect(t.min, ImVec2(t.max.x + 1, t.max.y + 1), true);
  for (const Heatmap& h : heatmaps_) {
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
  for (double v : result.x_ticks.values) {
    const float x = std::round(t.to_pixel(v, 0).x);
    dl->AddLine(ImVec2(x, t.min.y), ImVec2(x, t.max.y), kGrid);
  }
  for (double v : result.y_ticks.values) {
    const float y = std::round(t.to_pixel(0, v).y);
    dl->AddLine(ImVec2(t.min.x, y), ImVec2(t.max.x, y), kGrid);
  }
  for (const Band& b : bands_) {
    if (b.vertical)
      dl->AddRectFilled(ImVec2(t.to_pixel(b.a, 0).x, t.min.y),
                        ImVec2(t.to_pixel(b.b, 0).x, t.max.y), b.colour);
    else
      dl->AddRectFilled(ImVec2(t.min.x, t.to_pixel(0, b.b).y),
                        ImVec2(t.max.x, t.to_pixel(0, b.a).y), b.colour);
  }
  const double base = std::clamp(0.0, y_range_.min, y_range_.max);
  for (const Bars& b : bars_) {
    const std::size_t n = std::min(b.x.size(), b.h.size());
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(b.h[i]) || b.h[i] == base) continue;
      const double c = b.x[i] + b.offset;
      ImVec2 p0 = t.to_pixel(c - b.width / 2, std::max(b.h[i], base));
      ImVec2 p1 = t.to_pixel(c + b.width / 2, std::min(b.h[i], base));
      p0.x = std::floor(p0.x) + 1.0f;  // a pixel of air between neighbouring bars
      p1.x = std::floor(p1.x);
      if (p1.x <= p0.x) p1.x = p0.x + 1.0f;
      dl->AddRectFilled(p0, p1, b.colour);
    }
  }
  for (const Line& l : lines_) {
    for (const auto& seg : polyline_segments(t, l.x, l.y))
      dl->AddPolyline(seg.data(), static_cast<int>(seg.size()), l.colour, ImDrawFlags_None,
                      l.thickness);
  }
  for (const HLine& h : hlines_) {
    const float y = std::round(t.to_pixel(0, h.y).y) + 0.5f;
    if (h.dashed)
      dashed_hline(dl, t.min.x, t.max.x, y, h.colour, 1.5f);
    else
      dl->AddLine(ImVec2(t.min.x, y), ImVec2(t.max.x, y), h.colour, 1.5f);
  }
  for (const Marker& m : markers_) {
    if (m.vertical) {
      const float x = std::round(t.to_pixel(m.x, 0).x) + 0.5f;
      dl->AddLine(ImVec2(x, t.min.y), ImVec2(x, t.max.y), m.colour, 1.5f);
      dl->AddTriangleFilled(ImVec2(x - 5, t.max.y), ImVec2(x + 5, t.max.y), ImVec2(x, t.max.y - 7),
                            m.colour);
      if (!m.label.empty()) {  // right of the line, or left of it near the right edge
        const float w = ImGui::CalcTextSize(m.label.c_str()).x;
        const float lx = x + 3 + w > t.max.x ? x - 3 - w : x + 3;
        dl->AddText(ImVec2(lx, t.min.y + 1), m.colour, m.label.c_str());
      }
    } else {
      const ImVec2 p = t.to_pixel(m.x, m.y);
      dl->AddCircle(p, 5.0f, IM_COL32(0, 0, 0, 200), 16, 3.5f);
      dl->AddCircle(p, 5.0f, m.colour, 16, 2.0f);
      if (!m.label.empty())
        dl->AddText(ImVec2(p.x + 7, p.y - fh * 0.5f), m.colour, m.label.c_str());
    }
  }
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
  if (!x_label_.empty()) {
    const float w = ImGui::CalcTextSize(x_label_.c_str()).x;
    dl->AddText(ImVec2((t.min.x + t.max.x - w) * 0.5f, t.max.y + kTick + fh + 1), kLabelText,
                x_label_.c_str());
  }
  if (!y_label_.empty()) dl->AddText(ImVec2(origin.x, origin.y), kLabelText, y_label_.c_str());

  // Colour scale of the heat map.
  if (!heatmaps_.empty()) {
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

  draw_legend(dl, t, legend, legend_place,
              legend_place == LegendPlace::Above ? origin.y : origin.y + size.y - fh - 1.0f);

  if (result.hovered) {
    result.hover_x = t.x_of(mouse.x);
    result.hover_y = t.y_of(mouse.y);
    result.readout = hover_lines(result.hover_x, result.hover_y);
    dl->AddLine(ImVec2(std::round(mouse.x) + 0.5f, t.min.y),
                ImVec2(std::round(mouse.x) + 0.5f, t.max.y), IM_COL32(255, 255, 255, 70));
    ImGui::BeginTooltip();
    for (const std::string& s : result.readout) ImGui::TextUnformatted(s.c_str());
    ImGui::EndTooltip();
  }
  return result;
}

}  // namespace periskin::app
