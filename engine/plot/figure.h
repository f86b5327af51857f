// Paper-style figures rendered to PNG on the CPU (no GL): a Figure is a grid of
// Panels; a Panel has axes with ticks and labels in units, a title, a legend, and
// series drawn in the order they were added.
//
//   plot::Figure fig(1200, 800, 2, 1);            // two rows, one column
//   auto& top = fig.panel(0, 0);
//   top.title = "distance"; top.x_label = "t [s]"; top.y_label = "D [m]";
//   top.add(plot::Band{t, lo, hi, plot::Color::hex(0x7b4fc9, 70), "commanded velocity"});
//   top.add(plot::Line{t, d, plot::Color::hex(0x1f77b4), 2.0, false, "taxel 3"});
//   auto& bottom = fig.panel(1, 0);
//   bottom.add(plot::HLine{0.4, plot::Color::hex(0x444444), 1.5, true, "threshold"});
//   bottom.add(plot::XSpan{2.1, 2.6, plot::Color::hex(0xd62728, 60), "touch"});
//   fig.save_png("fig10.png");
//
// Ranges are taken from the data (padded to nice ticks) unless fixed. Output is
// deterministic: the same figure gives the same pixels. Text uses DejaVu Sans
// (Font::default_font); rendering throws Error when the font is missing.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "core/image.h"
#include "plot/axis_ticks.h"
#include "plot/canvas.h"
#include "plot/font.h"

namespace periskin::plot {

// Bars from left[i] to right[i] (data x), from 0 up to height[i].
struct Bars {
  std::vector<double> left, right, height;
  Color fill = Color::hex(0x4a78c2, 160);
  Color edge = Color::hex(0x1f3f7a);
  std::string label;
};
struct Line {
  std::vector<double> x, y;  // NaN breaks the line
  Color color = Color::hex(0xd62728);
  double width = 2.0;  // px
  bool dashed = false;
  std::string label;
};
// A shaded band between lower[i] and upper[i] (e.g. mean +- std).
struct Band {
  std::vector<double> x, lower, upper;
  Color fill = Color::hex(0x1f77b4, 60);
  std::string label;
};
struct HLine {
  double y = 0;
  Color color = Color::hex(0x444444);
  double width = 1.5;
  bool dashed = true;
  std::string label;
};
struct VLine {
  double x = 0;
  Color color = Color::hex(0x444444);
  double width = 1.5;
  bool dashed = true;
  std::string label;
};
// A shaded span of x over the full height of the panel (e.g. "touch").
struct XSpan {
  double from = 0, to = 0;
  Color fill = Color::hex(0xd62728, 50);
  std::string label;
};
// Filled rectangles [x0, x1] x [y0, y1] (data units), e.g. a heat map of D x TTC.
struct Cells {
  std::vector<double> x0, x1, y0, y1;
  std::vector<Color> fill;
  std::string label;
};
// Text at a data position.
struct Text {
  double x = 0, y = 0;
  std::string text;
  Color color = Color::hex(0x222222);
  double size = 13;  // px
  HAlign align = HAlign::Left;
};

enum class LegendPlace { None, TopRight, TopLeft, BottomRight, BottomLeft };

using Series = std::variant<Bars, Line, Band, HLine, VLine, XSpan, Text, Cells>;

struct Panel {
  std::string title;
  std::string x_label, y_label;           // with units, e.g. "D [m]"
  std::optional<Range> x_range, y_range;  // fixed ranges; otherwise from the data
  LegendPlace legend = LegendPlace::TopRight;
  bool grid = true;
  std::vector<Series> series;

  template <typename S>
  Panel& add(S s) {
    series.emplace_back(std::move(s));
    return *this;
  }
  // The ranges the panel will show (data ranges padded and snapped to nice ticks).
  Range shown_x_range() const;
  Range shown_y_range() const;
};

class Figure {
 public:
  Figure(int width_px, int height_px, int rows = 1, int cols = 1);

  std::string title;
  double text_scale = 1.0;  // multiplies every font size

  Panel& panel(int row, int col);
  const Panel& panel(int row, int col) const;
  int rows() const { return rows_; }
  int cols() const { return cols_; }

  // Pixel rectangle of a panel's plotting area (inside the axes), as rendered.
  struct Rect {
    double x0, y0, x1, y1;
  };
  Rect plot_area(int row, int col) const;

  Image render() const;
  void save_png(const std::filesystem::path& path) const;  // atomic; throws Error

 private:
  int width_, height_, rows_, cols_;
  std::vector<Panel> panels_;
};

}  // namespace periskin::plot
