// The ImGui backend of the plot description (plot/panel.h): draws a plot::Panel on
// the window's draw list, because ImGui 1.86's PlotLines has no axes. The paper
// figures draw the same description into PNGs on the CPU (plot/figure.h); here it
// gets the GUI's dark style, a compact layout, a legend row and a hover readout.
// The taxel inspector and the live plots use it.
//
// [SECTION] Geometry   data <-> pixel mapping and polyline reduction (pure, tested alone)
// [SECTION] Widget     draw_plot
//
// Usage (between ImGui::Begin/End):
//
//   plot::Panel p;
//   p.x_range = plot::Range{-10, 20};  p.x_label = "D (cm)";
//   p.y_range = plot::Range{0, 1};     p.y_label = "f(D)";
//   p.add(plot::centred_bars(centres, f, bin_width, colour, "f(D)"));
//   p.add(plot::Line{xs, ys, green, 1.8, false, "smoothed"});
//   p.add(plot::HLine{0.4, orange, 1.5, true, "threshold"});
//   const PlotResult r = draw_plot("##fD", {-1, 160}, p);  // width -1: the available width
//
// Each kind of series is drawn in its layer whatever the order it was added in
// (heat maps, spans, bars, bands, lines, reference lines, markers); within a
// layer, in the order added.
#pragma once

#include <imgui.h>

#include <span>
#include <string>
#include <vector>

#include "plot/panel.h"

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

// Colours between the two worlds: plot::Color is sRGB bytes, ImU32 ImGui's packing.
ImU32 im_colour(plot::Color c);
plot::Color plot_colour(ImU32 c);

// plot::activation_colour as ImGui packs it.
ImU32 activation_colour(double value);

// ---- [SECTION] Widget --------------------------------------------------------------------------

struct PlotResult {
  PlotTransform transform;
  plot::AxisTicks x_ticks, y_ticks;
  bool hovered = false;              // the pointer is over the plot area
  double hover_x = 0, hover_y = 0;   // data coordinates under the pointer
  std::vector<std::string> readout;  // the lines of the hover tooltip (empty when not hovered)
  int legend_entries = 0;
  // The right-click menu's "Export PNG and CSV" (plot_export.h) this frame: what it wrote,
  // or why it could not ("" when not asked).
  std::string exported;
};

// Decimals of the hover readout (-1: two more than the ticks need for y, one for x).
struct PlotReadout {
  int x_decimals = -1, y_decimals = -1;
};

// Lays out, draws and handles the pointer for one panel at the cursor. `id` is the
// ImGui id; size.x <= 0 takes the available width, size.y is the height in pixels.
// The legend goes in one row above the plot when it fits beside the y label, else in
// a row under the x axis when it fits the width, else in a box inside the plot, top
// right (top left with LegendPlace::TopLeft; none with LegendPlace::None). Axes
// without a tick count want 5 (x) and 4 (y) intervals; ticks never overlap.
PlotResult draw_plot(const char* id, ImVec2 size, const plot::Panel& panel,
                     const PlotReadout& readout = {});

// The height of the rows draw_plot lays around the plot area on `width` px (<= 0: the
// available width): the y label, the x ticks and label, the legend where it takes a row.
// A plot drawn `chrome + h` px high has an area h px high (at least 10 px whatever the size).
float plot_chrome_height(const plot::Panel& panel, float width = -1);

}  // namespace periskin::app
