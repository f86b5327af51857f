// Anti-aliased 2D drawing on a core Image, for the figure plotter (CPU only, no GL).
//
// Coordinates are pixels with (0, 0) the top-left corner of the top-left pixel;
// pixel (i, j) covers [i, i+1] x [j, j+1]. Shapes are blended with their exact
// (rectangles), sub-scanline (polygons) or distance-based (lines) coverage, so the
// output is smooth and deterministic. Everything is clipped to a clip rectangle.
#pragma once

#include <span>
#include <string_view>
#include <vector>

#include "core/image.h"
#include "plot/font.h"

namespace periskin::plot {

struct Point {
  double x = 0;
  double y = 0;
};

enum class HAlign { Left, Centre, Right };
enum class VAlign { Top, Middle, Baseline, Bottom };

class Canvas {
 public:
  explicit Canvas(Image& image);
  Image& image() { return image_; }

  // Drawing is limited to [x0, x1) x [y0, y1) (intersected with the image).
  void set_clip(double x0, double y0, double x1, double y1);
  void reset_clip();

  void fill(Color c);
  void fill_rect(double x0, double y0, double x1, double y1, Color c);
  // A rectangle outline of the given width, drawn inside [x0, x1] x [y0, y1].
  void stroke_rect(double x0, double y0, double x1, double y1, double width, Color c);
  // Even-odd fill of a closed polygon.
  void fill_polygon(std::span<const Point> points, Color c);
  // A polyline of the given width with round joins and caps; `dash` lists on/off
  // lengths in pixels (empty: solid). Overlapping parts of one call are blended once.
  void stroke_polyline(std::span<const Point> points, double width, Color c,
                       std::span<const double> dash = {});
  void line(Point a, Point b, double width, Color c) {
    const Point p[2] = {a, b};
    stroke_polyline(p, width, c);
  }
  // Text anchored at (x, y) by the given alignment. vertical: reads bottom to top,
  // with HAlign along the (vertical) baseline and VAlign across it.
  void text(const Font& font, std::string_view utf8, double x, double y, double pixel_height,
            Color c, HAlign h = HAlign::Left, VAlign v = VAlign::Baseline, bool vertical = false);

 private:
  struct Clip {
    int x0, y0, x1, y1;
  };
  Image& image_;
  Clip clip_;
  std::vector<float> coverage_;  // scratch, one value per pixel of a bounding box
};

}  // namespace periskin::plot
