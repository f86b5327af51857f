#include "plot/figure.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/error.h"
#include "plot/canvas.h"

namespace periskin::plot {

namespace {

constexpr Color kInk = Color::hex(0x222222);
constexpr Color kAxis = Color::hex(0x333333);
constexpr Color kGrid = Color::hex(0xe3e3e3);

struct FontSizes {
  double title, panel_title, label, tick, legend;
};

FontSizes sizes(double scale) {
  return {22 * scale, 17 * scale, 15 * scale, 13 * scale, 13 * scale};
}

struct PanelLayout {
  double cell_x0, cell_y0, cell_x1, cell_y1;
  double x0, y0, x1, y1;  // plot area
  Range xr, yr;
  AxisTicks xt, yt;
};

}  // namespace

Figure::Figure(int width_px, int height_px, int rows, int cols)
    : width_(width_px), height_(height_px), rows_(rows), cols_(cols) {
  if (width_px < 50 || height_px < 50 || width_px > 20000 || height_px > 20000)
    throw Error("figure size must be in [50, 20000] px, got " + std::to_string(width_px) + "x" +
                std::to_string(height_px));
  if (rows < 1 || cols < 1 || rows > 20 || cols > 20)
    throw Error("a figure has 1 to 20 rows and columns of panels");
  panels_.resize(static_cast<std::size_t>(rows) * cols);
}

Panel& Figure::panel(int row, int col) {
  if (row < 0 || row >= rows_ || col < 0 || col >= cols_)
    throw Error("panel (" + std::to_string(row) + ", " + std::to_string(col) + ") is outside the " +
                std::to_string(rows_) + "x" + std::to_string(cols_) + " grid");
  return panels_[static_cast<std::size_t>(row) * cols_ + col];
}

const Panel& Figure::panel(int row, int col) const {
  return const_cast<Figure*>(this)->panel(row, col);
}

namespace {

PanelLayout layout_panel(const Panel& p, const Font& font, const FontSizes& fs, double cx0,
                         double cy0, double cx1, double cy1) {
  PanelLayout L{};
  L.cell_x0 = cx0;
  L.cell_y0 = cy0;
  L.cell_x1 = cx1;
  L.cell_y1 = cy1;
  L.xr = p.shown_x_range();
  L.yr = p.shown_y_range();
  const double plot_w_guess = std::max(50.0, (cx1 - cx0) - 100);
  const double plot_h_guess = std::max(50.0, (cy1 - cy0) - 80);
  const int x_target =
      p.x_ticks > 0 ? p.x_ticks : std::clamp(static_cast<int>(plot_w_guess / 90), 2, 10);
  const int y_target =
      p.y_ticks > 0 ? p.y_ticks : std::clamp(static_cast<int>(plot_h_guess / 60), 2, 10);
  // Labels never overlap: x labels need their width and a gap, y labels their height.
  double x_label_w = 0;
  const AxisTicks x_first = axis_ticks(L.xr, x_target);
  for (double v : x_first.values)
    x_label_w = std::max(x_label_w, font.text_width(format_tick(v, x_first.decimals), fs.tick));
  L.xt = fitted_axis_ticks(L.xr, x_target, plot_w_guess, x_label_w + 6, p.x_integer ? 1.0 : 0.0);
  L.yt = fitted_axis_ticks(L.yr, y_target, plot_h_guess, fs.tick * 1.1, p.y_integer ? 1.0 : 0.0);
  double tick_w = 0;
  for (double v : L.yt.values)
    tick_w = std::max(tick_w, font.text_width(format_tick(v, L.yt.decimals), fs.tick));
  const double pad = 8;
  const double left = pad + (p.y_label.empty() ? 0 : fs.label * 1.3) + tick_w + 10;
  const double bottom = pad + (p.x_label.empty() ? 0 : fs.label * 1.4) + fs.tick * 1.4 + 6;
  const double top = pad + (p.title.empty() ? 0 : fs.panel_title * 1.5);
  const double right = 18;
  L.x0 = cx0 + left;
  L.x1 = std::max(L.x0 + 10, cx1 - right);
  L.y0 = cy0 + top;
  L.y1 = std::max(L.y0 + 10, cy1 - bottom);
  return L;
}

struct Mapper {
  const PanelLayout& L;
  double x(double v) const { return L.x0 + (v - L.xr.min) / L.xr.span() * (L.x1 - L.x0); }
  double y(double v) const { return L.y1 - (v - L.yr.min) / L.yr.span() * (L.y1 - L.y0); }
};

const double kDash[2] = {7.0, 5.0};

void draw_series(Canvas& cv, const Font& font, const Mapper& m, const Series& s) {
  const PanelLayout& L = m.L;
  std::visit(
      [&](const auto& v) {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, Bars>) {
          const std::size_t n = std::min({v.left.size(), v.right.size(), v.height.size()});
          const double base = m.y(std::clamp(0.0, L.yr.min, L.yr.max));
          for (std::size_t i = 0; i < n; ++i) {
            if (!std::isfinite(v.height[i])) continue;
            const double xa = m.x(v.left[i]), xb = m.x(v.right[i]), top = m.y(v.height[i]);
            cv.fill_rect(xa, std::min(base, top), xb, std::max(base, top), v.fill);
            if (v.edge.a > 0 && std::abs(top - base) >= 1.0)
              cv.stroke_rect(xa, std::min(base, top), xb, std::max(base, top), 1.0, v.edge);
          }
        } else if constexpr (std::is_same_v<T, Line>) {
          std::vector<Point> pts;
          const std::size_t n = std::min(v.x.size(), v.y.size());
          for (std::size_t i = 0; i < n; ++i) {
            if (std::isfinite(v.x[i]) && std::isfinite(v.y[i]))
              pts.push_back({m.x(v.x[i]), m.y(v.y[i])});
            else
              pts.push_back({std::numeric_limits<double>::quiet_NaN(), 0});
          }
          if (v.dashed)
            cv.stroke_polyline(pts, v.width, v.color, kDash);
          else
            cv.stroke_polyline(pts, v.width, v.color);
        } else if constexpr (std::is_same_v<T, Band>) {
          const std::size_t n = std::min({v.x.size(), v.lower.size(), v.upper.size()});
          std::size_t i = 0;
          while (i < n) {  // one polygon per run of finite points
            std::vector<Point> up, lo;
            while (i < n && std::isfinite(v.x[i]) && std::isfinite(v.lower[i]) &&
                   std::isfinite(v.upper[i])) {
              up.push_back({m.x(v.x[i]), m.y(v.upper[i])});
              lo.push_back({m.x(v.x[i]), m.y(v.lower[i])});
              ++i;
            }
            if (up.size() >= 2) {
              std::vector<Point> poly = up;
              poly.insert(poly.end(), lo.rbegin(), lo.rend());
              cv.fill_polygon(poly, v.fill);
            }
            ++i;
          }
        } else if constexpr (std::is_same_v<T, HLine>) {
          if (!std::isfinite(v.y)) return;
          const Point p[2] = {{L.x0, m.y(v.y)}, {L.x1, m.y(v.y)}};
          if (v.dashed)
            cv.stroke_polyline(p, v.width, v.color, kDash);
          else
            cv.stroke_polyline(p, v.width, v.color);
        } else if constexpr (std::is_same_v<T, VLine>) {
          if (!std::isfinite(v.x)) return;
          const Point p[2] = {{m.x(v.x), L.y0}, {m.x(v.x), L.y1}};
          if (v.dashed)
            cv.stroke_polyline(p, v.width, v.color, kDash);
          else
            cv.stroke_polyline(p, v.width, v.color);
        } else if constexpr (std::is_same_v<T, XSpan>) {
          cv.fill_rect(m.x(v.from), L.y0, m.x(v.to), L.y1, v.fill);
        } else if constexpr (std::is_same_v<T, Text>) {
          if (std::isfinite(v.x) && std::isfinite(v.y))
            cv.text(font, v.text, m.x(v.x), m.y(v.y), v.size, v.color, v.align, VAlign::Middle);
        } else if constexpr (std::is_same_v<T, YSpan>) {
          cv.fill_rect(L.x0, m.y(std::max(v.from, v.to)), L.x1, m.y(std::min(v.from, v.to)),
                       v.fill);
        } else if constexpr (std::is_same_v<T, XMarker>) {
          if (!std::isfinite(v.x)) return;
          const double x = m.x(v.x);
          cv.line({x, L.y0}, {x, L.y1}, 1.5, v.color);
          const Point tri[3] = {{x - 6, L.y1}, {x + 6, L.y1}, {x, L.y1 - 8}};
          cv.fill_polygon(tri, v.color);
          if (!v.tag.empty()) {
            const double w = font.text_width(v.tag, 13);
            const bool left = x + 4 + w > L.x1;  // beside the line, inside the area
            cv.text(font, v.tag, left ? x - 4 : x + 4, L.y0 + 3, 13, v.color,
                    left ? HAlign::Right : HAlign::Left, VAlign::Top);
          }
        } else if constexpr (std::is_same_v<T, PointMarker>) {
          if (!std::isfinite(v.x) || !std::isfinite(v.y)) return;
          const double cx = m.x(v.x), cy = m.y(v.y);
          std::vector<Point> ring;
          for (int k = 0; k <= 24; ++k)
            ring.push_back({cx + 6 * std::cos(k * std::numbers::pi / 12),
                            cy + 6 * std::sin(k * std::numbers::pi / 12)});
          cv.stroke_polyline(ring, 4.0, Color::hex(0x000000, 200));
          cv.stroke_polyline(ring, 2.2, v.color);
          if (!v.tag.empty())
            cv.text(font, v.tag, cx + 9, cy, 13, v.color, HAlign::Left, VAlign::Middle);
        } else if constexpr (std::is_same_v<T, Heatmap>) {
          if (v.cols <= 0 || v.rows <= 0 ||
              v.values.size() < static_cast<std::size_t>(v.cols) * static_cast<std::size_t>(v.rows))
            return;
          for (int r = 0; r < v.rows; ++r)
            for (int c = 0; c < v.cols; ++c) {
              const double x0 = v.x.min + v.x.span() * c / v.cols;
              const double x1 = v.x.min + v.x.span() * (c + 1) / v.cols;
              const double y0 = v.y.min + v.y.span() * r / v.rows;
              const double y1 = v.y.min + v.y.span() * (r + 1) / v.rows;
              cv.fill_rect(m.x(x0), m.y(y1), m.x(x1), m.y(y0),
                           activation_colour(v.values[static_cast<std::size_t>(r) * v.cols + c]));
            }
        }
      },
      s);
}

struct LegendEntry {
  const Series* series;
  std::string label;
};

void draw_legend(Canvas& cv, const Font& font, const FontSizes& fs, const Panel& p,
                 const PanelLayout& L) {
  if (p.legend == LegendPlace::None) return;
  std::vector<LegendEntry> entries;
  for (const Series& s : p.series) {
    const std::string label = std::visit(
        [](const auto& v) -> std::string {
          if constexpr (requires { v.label; }) return v.label;
          return {};
        },
        s);
    if (!label.empty()) entries.push_back({&s, label});
  }
  if (entries.empty()) return;
  const double row_h = fs.legend * 1.5, swatch = 26, pad = 8;
  double text_w = 0;
  for (const auto& e : entries) text_w = std::max(text_w, font.text_width(e.label, fs.legend));
  const double w = pad * 3 + swatch + text_w, h = pad * 2 + row_h * entries.size();
  const bool right = p.legend == LegendPlace::TopRight || p.legend == LegendPlace::BottomRight;
  const bool top = p.legend == LegendPlace::TopRight || p.legend == LegendPlace::TopLeft;
  const double bx0 = right ? L.x1 - 10 - w : L.x0 + 10;
  const double by0 = top ? L.y0 + 10 : L.y1 - 10 - h;
  cv.fill_rect(bx0, by0, bx0 + w, by0 + h, Color::hex(0xffffff, 225));
  cv.stroke_rect(bx0, by0, bx0 + w, by0 + h, 1.0, Color::hex(0xaaaaaa));
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const double cy = by0 + pad + row_h * (k + 0.5);
    const double sx0 = bx0 + pad, sx1 = sx0 + swatch;
    std::visit(
        [&](const auto& v) {
          using T = std::decay_t<decltype(v)>;
          if constexpr (std::is_same_v<T, Bars>) {
            cv.fill_rect(sx0, cy - 6, sx1, cy + 6, v.fill);
            cv.stroke_rect(sx0, cy - 6, sx1, cy + 6, 1.0, v.edge);
          } else if constexpr (std::is_same_v<T, Band> || std::is_same_v<T, XSpan> ||
                               std::is_same_v<T, YSpan>) {
            cv.fill_rect(sx0, cy - 6, sx1, cy + 6, v.fill);
          } else if constexpr (std::is_same_v<T, Heatmap>) {
            for (int step = 0; step < 4; ++step)  // a few steps of the colour map
              cv.fill_rect(sx0 + step * (sx1 - sx0) / 4, cy - 6, sx0 + (step + 1) * (sx1 - sx0) / 4,
                           cy + 6, activation_colour((step + 0.5) / 4));
          } else if constexpr (std::is_same_v<T, Line> || std::is_same_v<T, HLine> ||
                               std::is_same_v<T, VLine>) {
            const Point seg[2] = {{sx0, cy}, {sx1, cy}};
            if (v.dashed)
              cv.stroke_polyline(seg, v.width, v.color, std::span<const double>(kDash, 2));
            else
              cv.stroke_polyline(seg, v.width, v.color);
          } else if constexpr (std::is_same_v<T, Text>) {
            cv.text(font, "Aa", sx0, cy, fs.legend, v.color, HAlign::Left, VAlign::Middle);
          }
        },
        *entries[k].series);
    cv.text(font, entries[k].label, sx1 + pad, cy, fs.legend, kInk, HAlign::Left, VAlign::Middle);
  }
}

void draw_panel(Canvas& cv, const Font& font, const FontSizes& fs, const Panel& p,
                const PanelLayout& L) {
  const Mapper m{L};
  cv.fill_rect(L.x0, L.y0, L.x1, L.y1, Color::hex(0xffffff));
  if (p.grid) {
    for (double v : L.xt.values) cv.fill_rect(m.x(v) - 0.5, L.y0, m.x(v) + 0.5, L.y1, kGrid);
    for (double v : L.yt.values) cv.fill_rect(L.x0, m.y(v) - 0.5, L.x1, m.y(v) + 0.5, kGrid);
  }
  cv.set_clip(L.x0, L.y0, L.x1, L.y1);
  for (const Series& s : p.series) draw_series(cv, font, m, s);
  cv.reset_clip();
  cv.stroke_rect(L.x0 - 1, L.y0 - 1, L.x1 + 1, L.y1 + 1, 1.2, kAxis);
  for (double v : L.xt.values) {
    const double x = m.x(v);
    cv.fill_rect(x - 0.6, L.y1 + 1, x + 0.6, L.y1 + 6, kAxis);
    cv.text(font, format_tick(v, L.xt.decimals), x, L.y1 + 8, fs.tick, kInk, HAlign::Centre,
            VAlign::Top);
  }
  for (double v : L.yt.values) {
    const double y = m.y(v);
    cv.fill_rect(L.x0 - 6, y - 0.6, L.x0 - 1, y + 0.6, kAxis);
    cv.text(font, format_tick(v, L.yt.decimals), L.x0 - 9, y, fs.tick, kInk, HAlign::Right,
            VAlign::Middle);
  }
  if (!p.x_label.empty())
    cv.text(font, p.x_label, 0.5 * (L.x0 + L.x1), L.cell_y1 - 8, fs.label, kInk, HAlign::Centre,
            VAlign::Bottom);
  if (!p.y_label.empty())
    cv.text(font, p.y_label, L.cell_x0 + 8, 0.5 * (L.y0 + L.y1), fs.label, kInk, HAlign::Centre,
            VAlign::Top, true);
  if (!p.title.empty())
    cv.text(font, p.title, 0.5 * (L.x0 + L.x1), L.y0 - 8, fs.panel_title, kInk, HAlign::Centre,
            VAlign::Bottom);
  draw_legend(cv, font, fs, p, L);
}

}  // namespace

namespace {
// The layout of the panel in cell (row, col) of a figure of `width` x `height`
// pixels, with a title row when the figure has a title.
PanelLayout cell_layout(const Panel& p, const FontSizes& fs, bool titled, int width, int height,
                        int rows, int cols, int row, int col) {
  const double head = titled ? fs.title * 1.8 : 0.0;
  const double cw = static_cast<double>(width) / cols;
  const double ch = (height - head) / rows;
  return layout_panel(p, Font::default_font(), fs, col * cw, head + row * ch, (col + 1) * cw,
                      head + (row + 1) * ch);
}
}  // namespace

Figure::Rect Figure::plot_area(int row, int col) const {
  const PanelLayout L = cell_layout(panel(row, col), sizes(text_scale), !title.empty(), width_,
                                    height_, rows_, cols_, row, col);
  return {L.x0, L.y0, L.x1, L.y1};
}

Figure::Ticks Figure::ticks(int row, int col) const {
  const PanelLayout L = cell_layout(panel(row, col), sizes(text_scale), !title.empty(), width_,
                                    height_, rows_, cols_, row, col);
  return {L.xt, L.yt};
}

Image Figure::render() const {
  const Font& font = Font::default_font();
  const FontSizes fs = sizes(text_scale);
  Image img(width_, height_, 0xffffffff);
  Canvas cv(img);
  const double head = title.empty() ? 0.0 : fs.title * 1.8;
  if (!title.empty())
    cv.text(font, title, 0.5 * width_, 0.5 * head + 4, fs.title, kInk, HAlign::Centre,
            VAlign::Middle);
  for (int r = 0; r < rows_; ++r)
    for (int c = 0; c < cols_; ++c) {
      const Panel& p = panel(r, c);
      const PanelLayout L = cell_layout(p, fs, !title.empty(), width_, height_, rows_, cols_, r, c);
      draw_panel(cv, font, fs, p, L);
    }
  return img;
}

void Figure::save_png(const std::filesystem::path& path) const {
  write_png(path, render());
}

}  // namespace periskin::plot
