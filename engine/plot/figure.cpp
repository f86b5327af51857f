#include "plot/figure.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "plot/canvas.h"

namespace periskin::plot {

namespace {

constexpr Color kInk = Color::hex(0x222222);
constexpr Color kAxis = Color::hex(0x333333);
constexpr Color kGrid = Color::hex(0xe3e3e3);

struct Extent {
  double min = std::numeric_limits<double>::infinity();
  double max = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    min = std::min(min, v);
    max = std::max(max, v);
  }
  void add(const std::vector<double>& v) {
    for (double x : v) add(x);
  }
  bool empty() const { return !(min <= max); }
};

Range shown(const std::optional<Range>& fixed, const Extent& e) {
  if (fixed) return *fixed;
  if (e.empty()) return {0.0, 1.0};
  // Snap to nice ticks when that costs little room; otherwise keep a small margin.
  const Range padded = padded_range(e.min, e.max, 0.03);
  const Range snapped = snapped_range(padded_range(e.min, e.max, 0.0));
  const double span = padded_range(e.min, e.max, 0.0).span();
  const bool cheap = snapped.min >= e.min - 0.08 * span && snapped.max <= e.max + 0.08 * span;
  return cheap ? snapped : padded;
}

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

Range Panel::shown_x_range() const {
  Extent e;
  for (const Series& s : series)
    std::visit(
        [&](const auto& v) {
          using T = std::decay_t<decltype(v)>;
          if constexpr (std::is_same_v<T, Bars>) {
            e.add(v.left);
            e.add(v.right);
          } else if constexpr (std::is_same_v<T, Line> || std::is_same_v<T, Band>) {
            e.add(v.x);
          } else if constexpr (std::is_same_v<T, VLine>) {
            e.add(v.x);
          } else if constexpr (std::is_same_v<T, XSpan>) {
            e.add(v.from);
            e.add(v.to);
          } else if constexpr (std::is_same_v<T, Text>) {
            e.add(v.x);
          } else if constexpr (std::is_same_v<T, Cells>) {
            e.add(v.x0);
            e.add(v.x1);
          }
        },
        s);
  return shown(x_range, e);
}

Range Panel::shown_y_range() const {
  Extent e;
  for (const Series& s : series)
    std::visit(
        [&](const auto& v) {
          using T = std::decay_t<decltype(v)>;
          if constexpr (std::is_same_v<T, Bars>) {
            e.add(0.0);
            e.add(v.height);
          } else if constexpr (std::is_same_v<T, Line>) {
            e.add(v.y);
          } else if constexpr (std::is_same_v<T, Band>) {
            e.add(v.lower);
            e.add(v.upper);
          } else if constexpr (std::is_same_v<T, HLine>) {
            e.add(v.y);
          } else if constexpr (std::is_same_v<T, Text>) {
            e.add(v.y);
          } else if constexpr (std::is_same_v<T, Cells>) {
            e.add(v.y0);
            e.add(v.y1);
          }
        },
        s);
  return shown(y_range, e);
}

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
  L.xt = axis_ticks(L.xr, std::clamp(static_cast<int>(plot_w_guess / 90), 2, 10));
  L.yt = axis_ticks(L.yr, std::clamp(static_cast<int>(plot_h_guess / 60), 2, 10));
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
        } else if constexpr (std::is_same_v<T, Cells>) {
          const std::size_t n =
              std::min({v.x0.size(), v.x1.size(), v.y0.size(), v.y1.size(), v.fill.size()});
          for (std::size_t i = 0; i < n; ++i) {
            const double xa = m.x(std::clamp(v.x0[i], L.xr.min, L.xr.max));
            const double xb = m.x(std::clamp(v.x1[i], L.xr.min, L.xr.max));
            const double ya = m.y(std::clamp(v.y0[i], L.yr.min, L.yr.max));
            const double yb = m.y(std::clamp(v.y1[i], L.yr.min, L.yr.max));
            if (!std::isfinite(xa + xb + ya + yb)) continue;
            // Whole pixels, so that neighbouring cells meet without an anti-aliased seam.
            const auto px = [](double q) { return std::floor(q + 0.5); };
            cv.fill_rect(px(std::min(xa, xb)), px(std::min(ya, yb)), px(std::max(xa, xb)),
                         px(std::max(ya, yb)), v.fill[i]);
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
          } else if constexpr (std::is_same_v<T, Band> || std::is_same_v<T, XSpan>) {
            cv.fill_rect(sx0, cy - 6, sx1, cy + 6, v.fill);
          } else if constexpr (std::is_same_v<T, Cells>) {
            if (!v.fill.empty()) cv.fill_rect(sx0, cy - 6, sx1, cy + 6, v.fill.back());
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

Figure::Rect Figure::plot_area(int row, int col) const {
  const Font& font = Font::default_font();
  const FontSizes fs = sizes(text_scale);
  const double head = title.empty() ? 0.0 : fs.title * 1.8;
  const double cw = static_cast<double>(width_) / cols_;
  const double ch = (height_ - head) / rows_;
  const PanelLayout L = layout_panel(panel(row, col), font, fs, col * cw, head + row * ch,
                                     (col + 1) * cw, head + (row + 1) * ch);
  return {L.x0, L.y0, L.x1, L.y1};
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
  const double cw = static_cast<double>(width_) / cols_;
  const double ch = (height_ - head) / rows_;
  for (int r = 0; r < rows_; ++r)
    for (int c = 0; c < cols_; ++c) {
      const Panel& p = panel(r, c);
      const PanelLayout L =
          layout_panel(p, font, fs, c * cw, head + r * ch, (c + 1) * cw, head + (r + 1) * ch);
      draw_panel(cv, font, fs, p, L);
    }
  return img;
}

void Figure::save_png(const std::filesystem::path& path) const {
  write_png(path, render());
}

}  // namespace periskin::plot
