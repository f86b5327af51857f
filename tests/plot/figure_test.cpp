#include "plot/figure.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <vector>

#include "core/error.h"
#include "support/test_support.h"

namespace periskin::plot {
namespace {

#define REQUIRE_DEFAULT_FONT()                    \
  if (!std::filesystem::exists(kDefaultFontPath)) \
  GTEST_SKIP() << kDefaultFontPath << " is absent (install fonts-dejavu-core): skipped"

// A two-panel figure like the simulation's Fig. 10/11 plots.
Figure two_panels() {
  Figure fig(800, 600, 2, 1);
  fig.title = "two panels";
  std::vector<double> t, d, a;
  for (int i = 0; i <= 100; ++i) {
    t.push_back(i * 0.1);
    d.push_back(0.2 - 0.015 * i * 0.1);
    a.push_back(std::min(1.0, 0.1 * i * 0.1));
  }
  Panel& top = fig.panel(0, 0);
  top.title = "distance";
  top.x_label = "t [s]";
  top.y_label = "D [m]";
  top.add(Band{t, std::vector<double>(t.size(), 0.05), std::vector<double>(t.size(), 0.1),
               Color::hex(0x7b4fc9, 80), "commanded velocity"});
  top.add(Line{t, d, Color::hex(0x1f77b4), 2.0, false, "taxel 3"});
  Panel& bottom = fig.panel(1, 0);
  bottom.x_label = "t [s]";
  bottom.y_label = "activation";
  bottom.y_range = Range{0.0, 1.0};
  bottom.add(XSpan{6.0, 8.0, Color::hex(0xd62728, 90), "touch"});
  bottom.add(Line{t, a, Color::hex(0x2ca02c), 2.0, false, "taxel 3"});
  bottom.add(HLine{0.4, Color::hex(0x444444), 1.5, true, "threshold"});
  bottom.add(Text{1.0, 0.8, "note", Color::hex(0x222222), 13, HAlign::Left});
  return fig;
}

TEST(Figure, RenderingIsDeterministic) {
  REQUIRE_DEFAULT_FONT();
  const Figure fig = two_panels();
  const Image a = fig.render(), b = fig.render();
  EXPECT_EQ(a.width, 800);
  EXPECT_EQ(a.height, 600);
  EXPECT_EQ(a.rgba, b.rgba);
}

TEST(Figure, SeriesLandWhereTheAxesSay) {
  REQUIRE_DEFAULT_FONT();
  Figure fig(600, 400);
  Panel& p = fig.panel(0, 0);
  p.x_range = Range{0.0, 10.0};
  p.y_range = Range{0.0, 1.0};
  p.legend = LegendPlace::None;
  p.grid = false;
  p.add(Bars{{2.0}, {4.0}, {0.5}, Color::hex(0x0000ff), Color::hex(0x0000ff, 0), ""});
  p.add(XSpan{7.0, 8.0, Color::hex(0xff0000), ""});
  const Image img = fig.render();
  const Figure::Rect r = fig.plot_area(0, 0);
  ASSERT_LT(r.x0, r.x1);
  ASSERT_LT(r.y0, r.y1);
  const auto at = [&](double x, double y) {
    const int px = static_cast<int>(r.x0 + x / 10.0 * (r.x1 - r.x0));
    const int py = static_cast<int>(r.y1 - y * (r.y1 - r.y0));
    return img.pixel(px, py);
  };
  const std::uint8_t* bar = at(3.0, 0.25);
  EXPECT_LT(bar[0], 10);
  EXPECT_GT(bar[2], 245);
  const std::uint8_t* above = at(3.0, 0.75);  // above the bar: background
  EXPECT_GT(above[0], 245);
  const std::uint8_t* span = at(7.5, 0.9);
  EXPECT_GT(span[0], 245);
  EXPECT_LT(span[1], 10);
  const std::uint8_t* outside = at(5.5, 0.5);
  EXPECT_GT(outside[1], 245);
}

TEST(Figure, AutomaticRangesCoverTheData) {
  Panel p;
  p.add(Line{{-3.0, 7.0}, {0.2, 0.9}, Color{}, 1.0, false, ""});
  const Range x = p.shown_x_range(), y = p.shown_y_range();
  EXPECT_LE(x.min, -3.0);
  EXPECT_GE(x.max, 7.0);
  EXPECT_LE(y.min, 0.2);
  EXPECT_GE(y.max, 0.9);
  p.x_range = Range{0.0, 1.0};
  EXPECT_EQ(p.shown_x_range().max, 1.0);
  Panel bars;
  bars.add(Bars{{1.0}, {2.0}, {5.0}, Color{}, Color{}, ""});
  EXPECT_LE(bars.shown_y_range().min, 0.0);  // bars start at zero
  EXPECT_EQ(Panel{}.shown_x_range().min, 0.0);
}

TEST(Figure, SavesAReadablePng) {
  REQUIRE_DEFAULT_FONT();
  periskin::testing::TempDir dir;
  const Figure fig = two_panels();
  fig.save_png(dir / "fig.png");
  const Image back = read_png(dir / "fig.png");
  EXPECT_EQ(back.width, 800);
  EXPECT_EQ(back.rgba, fig.render().rgba);
}

TEST(Figure, LegendAndLabelsLeaveInk) {
  REQUIRE_DEFAULT_FONT();
  Figure with(500, 300), without(500, 300);
  for (Figure* f : {&with, &without}) {
    f->panel(0, 0).x_range = Range{0, 1};
    f->panel(0, 0).y_range = Range{0, 1};
  }
  with.panel(0, 0).add(
      Line{{0.0, 1.0}, {0.5, 0.5}, Color::hex(0xd62728), 2.0, false, "a labelled line"});
  without.panel(0, 0).add(Line{{0.0, 1.0}, {0.5, 0.5}, Color::hex(0xd62728), 2.0, false, ""});
  const Image a = with.render(), b = without.render();
  EXPECT_NE(a.rgba, b.rgba);  // the legend was drawn
}

// Empty and constant series, and a short figure: the tick labels of the PNG stand
// apart as the live widget's do (both fit their ticks with fitted_axis_ticks).
TEST(Figure, EmptyAndConstantSeriesKeepLegibleAxes) {
  REQUIRE_DEFAULT_FONT();
  Figure fig(420, 190, 1, 3);
  fig.panel(0, 1).add(Line{{0.0, 1.0, 2.0}, {0.4, 0.4, 0.4}, Color{}, 1.0, false, ""});
  fig.panel(0, 2).add(Bars{{0.0}, {1.0}, {0.0}, Color{}, Color{}, ""});
  fig.panel(0, 2).y_integer = true;
  EXPECT_NO_THROW(fig.render());
  for (int c = 0; c < 3; ++c) {
    const Figure::Rect a = fig.plot_area(0, c);
    const Figure::Ticks t = fig.ticks(0, c);
    const Range xr = fig.panel(0, c).shown_x_range(), yr = fig.panel(0, c).shown_y_range();
    ASSERT_FALSE(t.y.values.empty()) << c;
    for (std::size_t i = 1; i < t.y.values.size(); ++i)
      EXPECT_GE((t.y.values[i] - t.y.values[i - 1]) / yr.span() * (a.y1 - a.y0), 13.0)
          << "panel " << c << ": y labels " << t.y.values[i - 1] << ", " << t.y.values[i];
    for (std::size_t i = 1; i < t.x.values.size(); ++i)
      EXPECT_GE((t.x.values[i] - t.x.values[i - 1]) / xr.span() * (a.x1 - a.x0), 20.0)
          << "panel " << c << ": x labels " << t.x.values[i - 1] << ", " << t.x.values[i];
  }
  for (double v : fig.ticks(0, 2).y.values) EXPECT_EQ(v, std::round(v));
}

// The same, read from the pixels: the y tick labels (left of the tick marks) fall into
// as many separate bands of ink as there are ticks, each on its tick, with clear rows
// between them. Labels drawn on top of each other merge their bands.
TEST(Figure, DrawnTickLabelsStandApart) {
  REQUIRE_DEFAULT_FONT();
  for (int height : {70, 100, 150, 190, 400}) {
    Figure fig(420, height, 1, 3);
    fig.panel(0, 1).add(Line{{0.0, 1.0, 2.0}, {0.4, 0.4, 0.4}, Color{}, 1.0, false, ""});
    fig.panel(0, 2).add(Bars{{0.0}, {1.0}, {0.0}, Color{}, Color{}, ""});
    fig.panel(0, 2).y_integer = true;
    for (int c = 0; c < 3; ++c) fig.panel(0, c).y_ticks = 8;  // more than a short panel holds
    const Image img = fig.render();
    for (int c = 0; c < 3; ++c) {
      const Figure::Rect a = fig.plot_area(0, c);
      const Figure::Ticks t = fig.ticks(0, c);
      const Range yr = fig.panel(0, c).shown_y_range();
      const int x_from = static_cast<int>(420.0 / 3 * c), x_to = static_cast<int>(a.x0) - 8;
      auto inked = [&](int y) {
        for (int x = x_from; x < x_to; ++x) {
          const auto p = img.pixel(x, y);
          if (p[0] < 128 && p[1] < 128 && p[2] < 128) return true;
        }
        return false;
      };
      std::vector<std::pair<int, int>> bands;  // first and last inked row
      for (int y = std::max(0, static_cast<int>(a.y0) - 10); y <= static_cast<int>(a.y1) + 7; ++y) {
        if (!inked(y)) continue;
        if (!bands.empty() && bands.back().second == y - 1)
          bands.back().second = y;
        else
          bands.push_back({y, y});
      }
      ASSERT_EQ(bands.size(), t.y.values.size()) << height << " px, panel " << c;
      for (std::size_t i = 0; i < bands.size(); ++i) {  // the lowest tick's band is the last
        const double tick_y =
            a.y1 - (t.y.values[bands.size() - 1 - i] - yr.min) / yr.span() * (a.y1 - a.y0);
        EXPECT_LE(bands[i].first, tick_y + 1) << height << " px, panel " << c << ", band " << i;
        EXPECT_GE(bands[i].second, tick_y - 1) << height << " px, panel " << c << ", band " << i;
      }
    }
  }
}

// The series the live plots use draw in figures too, where the axes say.
TEST(Figure, MarkersSpansAndHeatMapsLandWhereTheAxesSay) {
  REQUIRE_DEFAULT_FONT();
  Figure fig(600, 400);
  Panel& p = fig.panel(0, 0);
  p.x_range = Range{0.0, 10.0};
  p.y_range = Range{0.0, 1.0};
  p.legend = LegendPlace::None;
  p.grid = false;
  p.add(Heatmap{{0, 4}, {0, 1}, 2, 1, {0.0f, 1.0f}, ""});  // left dark, right pale
  p.add(YSpan{0.8, 0.9, Color::hex(0x0000ff), ""});
  p.add(XMarker{7.0, Color::hex(0xff0000), "#3"});
  p.add(PointMarker{8.5, 0.5, Color::hex(0x00ff00), ""});
  const Image img = fig.render();
  const Figure::Rect r = fig.plot_area(0, 0);
  const auto at = [&](double x, double y) {
    return img.pixel(static_cast<int>(r.x0 + x / 10.0 * (r.x1 - r.x0)),
                     static_cast<int>(r.y1 - y * (r.y1 - r.y0)));
  };
  const Color dark = activation_colour(0), pale = activation_colour(1);
  EXPECT_EQ(at(1.0, 0.3)[1], dark.g);
  EXPECT_EQ(at(3.0, 0.3)[1], pale.g);
  EXPECT_GT(at(5.0, 0.85)[2], 245);  // the y span, across the whole width
  EXPECT_LT(at(5.0, 0.85)[0], 10);
  EXPECT_GT(at(7.0, 0.5)[0], 200);  // the marker's line
  EXPECT_LT(at(7.0, 0.5)[1], 60);
  EXPECT_GT(at(8.5 + 0.06 * 10 / (r.x1 - r.x0) * 100, 0.5)[1], 0);  // drawn at all
}

TEST(Figure, BadSizesAndPanelsThrow) {
  EXPECT_THROW(Figure(10, 10), Error);
  EXPECT_THROW(Figure(400, 300, 0, 1), Error);
  Figure fig(400, 300, 1, 2);
  EXPECT_NO_THROW(fig.panel(0, 1));
  EXPECT_THROW(fig.panel(1, 0), Error);
  EXPECT_THROW(fig.panel(0, -1), Error);
}

}  // namespace
}  // namespace periskin::plot
