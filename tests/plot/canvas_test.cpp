#include "plot/canvas.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace periskin::plot {
namespace {

// Darkness of a pixel drawn in black on white: 0 (untouched) .. 1 (fully covered).
double dark(const Image& img, int x, int y) {
  return 1.0 - img.pixel(x, y)[0] / 255.0;
}

double total_dark(const Image& img) {
  double s = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) s += dark(img, x, y);
  return s;
}

TEST(Canvas, RectanglesHaveExactCoverage) {
  Image img(40, 40, 0xffffffff);
  Canvas cv(img);
  cv.fill_rect(10.5, 10.0, 20.0, 20.25, Color::hex(0));
  EXPECT_NEAR(dark(img, 15, 15), 1.0, 1e-9);
  EXPECT_NEAR(dark(img, 10, 15), 0.5, 0.01);
  EXPECT_NEAR(dark(img, 15, 20), 0.25, 0.01);
  EXPECT_NEAR(dark(img, 10, 20), 0.125, 0.01);
  EXPECT_EQ(dark(img, 9, 15), 0.0);
  EXPECT_EQ(dark(img, 20, 15), 0.0);
  EXPECT_NEAR(total_dark(img), 9.5 * 10.25, 0.1);
}

TEST(Canvas, PolygonCoverageSumsToItsArea) {
  Image img(100, 100, 0xffffffff);
  Canvas cv(img);
  const Point tri[] = {{10.2, 10.7}, {90.4, 20.1}, {30.9, 85.3}};
  cv.fill_polygon(tri, Color::hex(0));
  const double area = 0.5 * std::abs((tri[1].x - tri[0].x) * (tri[2].y - tri[0].y) -
                                     (tri[2].x - tri[0].x) * (tri[1].y - tri[0].y));
  EXPECT_NEAR(total_dark(img), area, 0.01 * area);
  EXPECT_NEAR(dark(img, 40, 35), 1.0, 1e-9);  // inside
  EXPECT_EQ(dark(img, 80, 80), 0.0);          // outside
  // Anti-aliased: some edge pixels are partially covered.
  int partial = 0;
  for (int y = 0; y < 100; ++y)
    for (int x = 0; x < 100; ++x)
      if (dark(img, x, y) > 0.05 && dark(img, x, y) < 0.95) ++partial;
  EXPECT_GT(partial, 50);
}

TEST(Canvas, LinesAreAntiAliasedWithTheirWidth) {
  Image img(100, 60, 0xffffffff);
  Canvas cv(img);
  cv.line({10, 30}, {90, 30}, 3.0, Color::hex(0));  // y in [28.5, 31.5]
  EXPECT_NEAR(dark(img, 50, 29), 1.0, 1e-9);
  EXPECT_NEAR(dark(img, 50, 30), 1.0, 1e-9);
  EXPECT_NEAR(dark(img, 50, 28), 0.5, 0.01);
  EXPECT_NEAR(dark(img, 50, 31), 0.5, 0.01);
  EXPECT_EQ(dark(img, 50, 26), 0.0);
  EXPECT_NEAR(total_dark(img), 80 * 3 + 0.25 * 3.14159265 * 9, 5.0);
  Image diag(60, 60, 0xffffffff);
  Canvas cd(diag);
  cd.line({5, 5}, {55, 40}, 1.5, Color::hex(0));
  int partial = 0;
  for (int y = 0; y < 60; ++y)
    for (int x = 0; x < 60; ++x)
      if (dark(diag, x, y) > 0.05 && dark(diag, x, y) < 0.95) ++partial;
  EXPECT_GT(partial, 40);
}

TEST(Canvas, DashedLinesHaveGaps) {
  Image img(100, 20, 0xffffffff);
  Canvas cv(img);
  const Point pts[] = {{0, 10}, {100, 10}};
  const double dash[] = {10.0, 10.0};
  cv.stroke_polyline(pts, 2.0, Color::hex(0), dash);
  EXPECT_GT(dark(img, 5, 9), 0.9);
  EXPECT_EQ(dark(img, 15, 9), 0.0);
  EXPECT_GT(dark(img, 25, 9), 0.9);
}

TEST(Canvas, OverlappingSegmentsOfOnePolylineBlendOnce) {
  Image img(50, 50, 0xffffffff);
  Canvas cv(img);
  const Point there_and_back[] = {{5, 25}, {45, 25}, {5, 25}};
  cv.stroke_polyline(there_and_back, 3.0, Color::hex(0x000000, 128));
  EXPECT_NEAR(dark(img, 25, 25), 128 / 255.0, 0.01);  // not darkened twice
}

TEST(Canvas, NonFinitePointsBreakTheLine) {
  Image img(100, 20, 0xffffffff);
  Canvas cv(img);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Point pts[] = {{0, 10}, {40, 10}, {nan, 10}, {60, 10}, {100, 10}};
  cv.stroke_polyline(pts, 2.0, Color::hex(0));
  EXPECT_GT(dark(img, 20, 9), 0.9);
  EXPECT_EQ(dark(img, 50, 9), 0.0);
  EXPECT_GT(dark(img, 80, 9), 0.9);
}

TEST(Canvas, ClipLimitsDrawing) {
  Image img(50, 50, 0xffffffff);
  Canvas cv(img);
  cv.set_clip(10, 10, 20, 20);
  cv.fill_rect(0, 0, 50, 50, Color::hex(0));
  cv.line({0, 15}, {50, 15}, 2, Color::hex(0));
  EXPECT_EQ(dark(img, 5, 15), 0.0);
  EXPECT_EQ(dark(img, 30, 15), 0.0);
  EXPECT_NEAR(dark(img, 15, 15), 1.0, 1e-9);
  EXPECT_NEAR(total_dark(img), 100.0, 1e-6);
  cv.reset_clip();
  cv.fill_rect(40, 40, 60, 60, Color::hex(0));  // partly outside the image: clipped, no crash
  EXPECT_NEAR(dark(img, 45, 45), 1.0, 1e-9);
}

}  // namespace
}  // namespace periskin::plot
