// Paper-style figures rendered to PNG on the CPU (no GL): a Figure is a grid of
// Panels (plot/panel.h: axes with ticks and labels in units, a title, a legend, and
// series drawn in the order they were added).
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
#include <string>
#include <vector>

#include "core/image.h"
#include "plot/panel.h"

namespace periskin::plot {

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
  // The ticks of a panel's axes, as rendered (they never let their labels overlap).
  struct Ticks {
    AxisTicks x, y;
  };
  Ticks ticks(int row, int col) const;

  Image render() const;
  void save_png(const std::filesystem::path& path) const;  // atomic; throws Error

 private:
  int width_, height_, rows_, cols_;
  std::vector<Panel> panels_;
};

}  // namespace periskin::plot
