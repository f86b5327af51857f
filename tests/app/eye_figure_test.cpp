#include "app/cli/eye_figure.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace periskin::app {
namespace {

EyeOverlay tracked_overlay() {
  EyeOverlay o;
  o.flow.push_back({Vec2(20, 20), Vec2(26, 20), false});
  o.flow.push_back({Vec2(100, 60), Vec2(104, 64), true});
  o.tracking = true;
  o.seen = true;
  o.particles = {Vec3(98, 60, 0.5), Vec3(101, 61, 1.0), Vec3(300, 200, 0.0)};
  o.blob = Vec2(100, 60);
  o.blob_radius = 12;
  o.reprojected = Vec2(150, 100);
  return o;
}

bool near_colour(const std::uint8_t* p, plot::Color c, int tolerance = 40) {
  return std::abs(p[0] - c.r) <= tolerance && std::abs(p[1] - c.g) <= tolerance &&
         std::abs(p[2] - c.b) <= tolerance;
}

TEST(EyeFigure, ShapesInDrawingOrder) {
  const auto shapes = eye_overlay_shapes(tracked_overlay());
  using Kind = EyeOverlayShape::Kind;
  // Each flow vector: a dot where the point is, a line from where it was.
  ASSERT_EQ(shapes.size(), 4u + 3u + 1u + 1u);
  EXPECT_EQ(shapes[0].kind, Kind::Dot);
  EXPECT_EQ(shapes[1].kind, Kind::Line);
  EXPECT_EQ(shapes[1].colour, eye_flow_colour(false));  // the eye's own motion first
  EXPECT_EQ(shapes[3].colour, eye_flow_colour(true));
  EXPECT_EQ(shapes[4].kind, Kind::Dot);
  EXPECT_LT(shapes[6].colour.a, shapes[5].colour.a);  // the lightest particle fainter
  EXPECT_GT(shapes[6].colour.a, 0);                   // ... but visible
  EXPECT_EQ(shapes[7].kind, Kind::Circle);
  EXPECT_DOUBLE_EQ(shapes[7].radius, 12);
  EXPECT_EQ(shapes[8].kind, Kind::Cross);
  // Not tracking: flow only (and no stale blob or particles).
  EyeOverlay idle = tracked_overlay();
  idle.tracking = false;
  idle.reprojected.reset();
  EXPECT_EQ(eye_overlay_shapes(idle).size(), 4u);
  // A point that did not move is a dot alone.
  EyeOverlay still;
  still.flow.push_back({Vec2(20, 20), Vec2(20, 20), false});
  EXPECT_EQ(eye_overlay_shapes(still).size(), 1u);
}

TEST(EyeFigure, OverlayLandsOnTheImagePixels) {
  const Image left(320, 240, 0x505860ff), right(320, 240, 0x505860ff);
  const int scale = 2;
  const Image fig = stereo_figure(left, right, tracked_overlay(), EyeOverlay{}, "title", scale);
  // Two images side by side, with margins, a title above and a legend below.
  EXPECT_GT(fig.width, 2 * 320 * scale);
  EXPECT_GT(fig.height, 240 * scale);
  // Find the left image's origin: its top-left pixel is the image colour, the figure's
  // background is lighter.
  int x0 = -1, y0 = -1;
  for (int y = 0; y < fig.height && x0 < 0; ++y)
    for (int x = 0; x < fig.width; ++x)
      if (near_colour(fig.pixel(x, y), plot::Color::hex(0x505860), 2)) {
        x0 = x;
        y0 = y;
        break;
      }
  ASSERT_GE(x0, 0);
  auto at = [&](double u, double v) {
    return fig.pixel(int(x0 + (u + 0.5) * scale), int(y0 + (v + 0.5) * scale));
  };
  EXPECT_TRUE(near_colour(at(100 + 12, 60), eye_blob_colour())) << "the blob's ring";
  EXPECT_TRUE(near_colour(at(100, 60 - 12), eye_blob_colour()));
  EXPECT_TRUE(near_colour(at(150, 100), eye_reprojection_colour())) << "the cross's centre";
  EXPECT_TRUE(near_colour(at(250, 30), plot::Color::hex(0x505860), 2)) << "untouched";
  // The right eye has no overlay: its pixels are the image's.
  const int right_x0 = x0 + 320 * scale + 16;
  EXPECT_TRUE(near_colour(fig.pixel(right_x0 + 200, y0 + 120), plot::Color::hex(0x505860), 2));
  // The same inputs, the same pixels.
  EXPECT_EQ(fig.rgba, stereo_figure(left, right, tracked_overlay(), EyeOverlay{}, "title").rgba);
}

TEST(EyeFigure, ImagesMustMatch) {
  EXPECT_THROW(stereo_figure(Image(320, 240), Image(160, 120), {}, {}, "t"), Error);
}

}  // namespace
}  // namespace periskin::app
