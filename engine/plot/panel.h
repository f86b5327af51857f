// One plot, described apart from drawing it (MuJoCo's mjv/mjr split, for plots):
// the axes, their ranges and labels, and the series in the order they were added.
// The CPU canvas draws it into the paper figures' PNGs (figure.h); the app draws the
// same description on ImGui's draw list (app/ui/plot_widget.h) for the live plots.
//
// [SECTION] Series   what a panel can hold
// [SECTION] Panel    axes, legend, series; the ranges shown
//
// Ranges are taken from the data (padded to nice ticks) unless fixed; ticks follow
// plot/axis_ticks.h and never let their labels overlap, even for empty or constant
// data. Colours are sRGB with alpha.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include "plot/axis_ticks.h"
#include "plot/canvas.h"
#include "plot/font.h"

namespace periskin::plot {

// ---- [SECTION] Series -------------------------------------------------------------------------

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
// Text at a data position.
struct Text {
  double x = 0, y = 0;
  std::string text;
  Color color = Color::hex(0x222222);
  double size = 13;  // px
  HAlign align = HAlign::Left;
};

enum class LegendPlace { None, TopRight, TopLeft, BottomRight, BottomLeft };

// A shaded span of y over the full width of the panel (e.g. a tolerance band).
struct YSpan {
  double from = 0, to = 0;
  Color fill = Color::hex(0x1f77b4, 50);
  std::string label;
};
// A marker on the x axis: a vertical line with a small triangle at the axis and a
// short tag beside its top (e.g. where an object is).
struct XMarker {
  double x = 0;
  Color color = Color::hex(0x444444);
  std::string tag;
};
// A ringed point with a short tag beside it.
struct PointMarker {
  double x = 0, y = 0;
  Color color = Color::hex(0x444444);
  std::string tag;
};
// A heat map over x x y: cols * rows values in [0, 1], row-major with row 0 at the
// bottom (y.min) and column 0 at x.min, coloured by activation_colour; a colour scale
// goes beside the panel.
struct Heatmap {
  Range x, y;
  int cols = 0, rows = 0;
  std::vector<float> values;
  std::string label;
};

using Series =
    std::variant<Bars, Line, Band, HLine, VLine, XSpan, Text, YSpan, XMarker, PointMarker, Heatmap>;

// Bars `width` wide centred at x[i] + offset, from 0 to height[i], without edges (a
// histogram by its bins' centres; offsets put two histograms side by side).
Bars centred_bars(std::span<const double> x, std::span<const double> height, double width,
                  Color fill, std::string label, double offset = 0);

// The heat maps' colour map for values in [0, 1] (non-finite: 0): dark blue-grey
// through green to pale yellow-green, matching the skin's green activation.
Color activation_colour(double value);

// ---- [SECTION] Panel --------------------------------------------------------------------------

struct Panel {
  std::string title;
  std::string x_label, y_label;           // with units, e.g. "D [m]"
  std::optional<Range> x_range, y_range;  // fixed ranges; otherwise from the data
  LegendPlace legend = LegendPlace::TopRight;
  bool grid = true;
  std::vector<Series> series;
  // About how many tick intervals each axis wants; 0: as many as its length suits.
  int x_ticks = 0, y_ticks = 0;
  // Ticks at whole numbers only (counts).
  bool x_integer = false, y_integer = false;
  // Lines are listed in the legend (false: they are named elsewhere, e.g. beside the
  // plot in their colours; the hover readout still names them).
  bool legend_lists_lines = true;

  template <typename S>
  Panel& add(S s) {
    series.emplace_back(std::move(s));
    return *this;
  }
  // The ranges the panel will show (data ranges padded and snapped to nice ticks).
  Range shown_x_range() const;
  Range shown_y_range() const;
};

}  // namespace periskin::plot
