// A small plot widget drawn on ImDrawList, because ImGui 1.86's PlotLines has
// no axes: axes with "nice" ticks (plot/axis_ticks.h, shared with the PNG
// figures) and unit labels, line and bar series, shaded spans and bands,
// horizontal reference lines, vertical markers, point markers, a heat map, a
// legend and a hover readout. The taxel inspector and the live plots use it.
//
// [SECTION] Geometry   data <-> pixel mapping and polyline reduction (pure, tested alone)
// [SECTION] Plot       the immediate-mode widget: describe the items, then draw()
//
// Usage (between ImGui::Begin/End):
//
//   Plot p("##fD", {-1, 160});                  // width -1: the available width
//   p.x_axis({-10, 20}, "D (cm)");
//   p.y_axis({0, 1}, "f(D)");
//   p.bars("f(D)", centres, f, bin_width, colour);
//   p.line("smoothed", xs, ys, green);
//   p.hline(0.4, orange, "threshold");
//   const PlotResult r = p.draw();              // r.hovered, r.readout...
//
// The spans given to the series must stay alive until draw().
#pragma once

#include <imgui.h>

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "plot/axis_ticks.h"

namespace periskin::app {

// ---- [SECTION] Geometry ------------------------------------------------------------------------

// The mapping between data and pixels of one plot area (y grows downwards in pixels).
struct PlotTransform {
  ImVec2 min{0, 0}, max{1, 1};  // plot area, pixels
  plot::Range x, y;             // data shown in it

  ImVec2 to_pixel(double dx, double dy) const;
  double x_of(float px) const;
  double y_of(float py) const;
  bool contains(ImVec2 p) const {
    return p.x >= min.x && p.x <= max.x && p.y >= min.y && p.y <= max.y;
  }
};

// The polyline of (x[i], y[i]) in pixels, x ascending, cut where y is not finite
// and where x leaves the visible range, and reduced to at most four points per
// pixel column (first, lowest, highest, last) so that thousands of samples cost a
// few hundred vertices without losing a spike.
std::vector<std::vector<ImVec2>> polyline_segments(const PlotTransform& t,
                                                   std::span<const double> x,
                                                   std::span<const double> y);

// Index of the sample whose x is nearest to `value` (x ascending), -1 when x is empty.
int nearest_index(std::span<const double> x, double value);

// Colour map for values in [0, 1]: dark blue-grey through green to pale yellow-green,
// matching the skin's green activation.
ImU32 activation_colour(double value);

// ---- [SECTION] Plot ----------------------------------------------------------------------------

struct PlotResult {
  PlotTransform transform;
  plot::AxisTicks x_ticks, y_ticks;
  bool hovered = false;              // the pointer is over the plot area
  double hover_x = 0, hover_y = 0;   // data coordinates under the pointer
  std::vector<std::string> readout;  // the lines of the hover tooltip (empty when not hovered)
  int legend_entries = 0;
};

class Plot {
 public:
  // `id` is the ImGui id; size.x <= 0 takes the available width, size.y the height in pixels.
  Plot(const char* id, ImVec2 size);

  // Axes: the range shown, the label with its unit ("D (cm)"), about `ticks` intervals.
  void x_axis(plot::Range range, std::string label, int ticks = 5);
  void y_axis(plot::Range range, std::string label, int ticks = 4);
  // Decimals of the hover readout (default: two more than the ticks need).
  void readout_decimals(int x_decimals, int y_decimals);

  // A polyline; non-finite y values leave gaps. Empty name: not in the legend.
  void line(std::string name, std::span<const double> x, std::span<const double> y, ImU32 colour,
            float thickness = 1.8f);
  // Bars centred at x[i] + offset, `width` wide (data units), from 0 to height[i].
  void bars(std::string name, std::span<const double> x, std::span<const double> height,
            double width, ImU32 colour, double offset = 0.0);
  // A vertical band between x0 and x1 over the whole height (e.g. "touching").
  void x_span(double x0, double x1, ImU32 colour, std::string name = {});
  // A horizontal band between y0 and y1 over the whole width.
  void y_band(double y0, double y1, ImU32 colour, std::string name = {});
  // A horizontal reference line (e.g. the threshold), dashed when asked.
  void hline(double y, ImU32 colour, std::string name, bool dashed = true);
  // A vertical marker at x with a small triangle on the x axis and a short label.
  void vmarker(double x, ImU32 colour, std::string label);
  // A point marker (ring) at (x, y) with a short label.
  void point(double x, double y, ImU32 colour, std::string label);
  // A heat map over x_range x y_range: `values` has cols * rows entries, row-major with
  // row 0 at the BOTTOM (y_range.min) and column 0 at x_range.min, values in [0, 1]
  // drawn with activation_colour. Adds a colour scale at the right.
  void heatmap(std::string name, plot::Range x_range, plot::Range y_range, int cols, int rows,
               std::span<const float> values);
  // The legend goes in one row above the plot when it fits beside the y label, else in
  // a row under the x axis when it fits the width, else in a box inside the plot, top
  // right (or top left when asked).
  void legend_top_left(bool left) { legend_left_ = left; }
  // Leaves line series out of the legend (they stay in the hover readout), e.g. when
  // the panel names them already.
  void legend_without_lines() { legend_lines_ = false; }

  // Lays out, draws and handles the pointer. Call once.
  PlotResult draw();

 private:
  struct Line {
    std::string name;
    std::span<const double> x, y;
    ImU32 colour;
    float thickness;
  };
  struct Bars {
    std::string name;
    std::span<const double> x, h;
    double width, offset;
    ImU32 colour;
  };
  struct Band {
    bool vertical;
    double a, b;
    ImU32 colour;
    std::string name;
  };
  struct HLine {
    double y;
    ImU32 colour;
    std::string name;
    bool dashed;
  };
  struct Marker {
    bool vertical;
    double x, y;
    ImU32 colour;
    std::string label;
  };
  struct Heatmap {
    std::string name;
    plot::Range x, y;
    int cols = 0, rows = 0;
    std::span<const float> values;
  };

  std::vector<std::string> hover_lines(double hx, double hy) const;

 public:
  struct LegendEntry {
    std::string name;
    ImU32 colour;
    int kind;  // 0 line, 1 box, 2 dashed line
  };

 private:
  enum class LegendPlace { Above, Below, Inside };
  std::vector<LegendEntry> legend_entries() const;
  void draw_legend(ImDrawList* dl, const PlotTransform& t, const std::vector<LegendEntry>& e,
                   LegendPlace place, float row_y) const;

  std::string id_;
  ImVec2 size_;
  plot::Range x_range_{0, 1}, y_range_{0, 1};
  std::string x_label_, y_label_;
  int x_ticks_ = 5, y_ticks_ = 4;
  int x_decimals_ = -1, y_decimals_ = -1;
  bool legend_left_ = false;
  bool legend_lines_ = true;
  std::vector<Line> lines_;
  std::vector<Bars> bars_;
  std::vector<Band> bands_;
  std::vector<HLine> hlines_;
  std::vector<Marker> markers_;
  std::vector<Heatmap> heatmaps_;
};

}  // namespace periskin::app
