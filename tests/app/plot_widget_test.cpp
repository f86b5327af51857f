// The plot widget: its pure geometry (mapping, polyline reduction, nearest
// sample, colour map) and, in an ImGui context without any GL backend (ImGui's
// core runs alone, like its example_null), its layout, legend and hover readout.
#include "app/ui/plot_widget.h"

#include <gtest/gtest.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace periskin::app {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

PlotTransform transform_100x50() {
  PlotTransform t;
  t.min = ImVec2(10, 20);
  t.max = ImVec2(110, 70);
  t.x = {0, 10};
  t.y = {-1, 1};
  return t;
}

TEST(PlotTransformTest, MapsCornersAndRoundTrips) {
  const PlotTransform t = transform_100x50();
  EXPECT_FLOAT_EQ(t.to_pixel(0, -1).x, 10);
  EXPECT_FLOAT_EQ(t.to_pixel(0, -1).y, 70);  // y grows downwards on screen
  EXPECT_FLOAT_EQ(t.to_pixel(10, 1).x, 110);
  EXPECT_FLOAT_EQ(t.to_pixel(10, 1).y, 20);
  for (double x : {0.5, 3.25, 9.0}) EXPECT_NEAR(t.x_of(t.to_pixel(x, 0).x), x, 1e-5);
  for (double y : {-0.75, 0.0, 0.6}) EXPECT_NEAR(t.y_of(t.to_pixel(0, y).y), y, 1e-5);
  EXPECT_TRUE(t.contains(ImVec2(50, 40)));
  EXPECT_FALSE(t.contains(ImVec2(5, 40)));
}

TEST(PlotTransformTest, HugeValuesStayNearTheArea) {
  const PlotTransform t = transform_100x50();
  const ImVec2 p = t.to_pixel(1e300, -1e300);
  EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.y));
  EXPECT_LT(p.x, 110 + 5000);
  EXPECT_LT(p.y, 70 + 5000);
}

TEST(PolylineSegmentsTest, NonFiniteValuesSplitTheLine) {
  const PlotTransform t = transform_100x50();
  const std::vector<double> x = {1, 2, 3, 4, 5, 6, 7};
  const std::vector<double> y = {0, 0.5, kNaN, 0.2, 0.3, 0.4, kNaN};
  const auto segs = polyline_segments(t, x, y);
  ASSERT_EQ(segs.size(), 2u);
  EXPECT_EQ(segs[0].size(), 2u);
  EXPECT_EQ(segs[1].size(), 3u);
  EXPECT_FLOAT_EQ(segs[1].front().x, t.to_pixel(4, 0).x);
}

TEST(PolylineSegmentsTest, ThousandsOfSamplesReduceToAFewPerColumnKeepingSpikes) {
  const PlotTransform t = transform_100x50();  // 100 px wide
  std::vector<double> x, y;
  for (int i = 0; i < 20000; ++i) {
    x.push_back(10.0 * i / 19999.0);
    y.push_back(0.1 * std::sin(i * 0.01));
  }
  y[12345] = 0.95;  // a one-sample spike
  const auto segs = polyline_segments(t, x, y);
  ASSERT_EQ(segs.size(), 1u);
  EXPECT_LE(segs[0].size(), 4u * 102u);
  float top = 1e9f;
  for (const ImVec2& p : segs[0]) top = std::min(top, p.y);
  EXPECT_NEAR(top, t.to_pixel(0, 0.95).y, 1e-3);
}

TEST(PolylineSegmentsTest, KeepsOnlyTheVisibleRangeAndItsNeighbours) {
  const PlotTransform t = transform_100x50();  // x in [0, 10]
  const std::vector<double> x = {-30, -20, -1, 5, 11, 20, 30};
  const std::vector<double> y(x.size(), 0.0);
  const auto segs = polyline_segments(t, x, y);
  ASSERT_EQ(segs.size(), 1u);
  ASSERT_EQ(segs[0].size(), 3u);  // -1 (to reach the left edge), 5, 11
  EXPECT_LT(segs[0].front().x, t.min.x);
  EXPECT_GT(segs[0].back().x, t.max.x);
}

TEST(NearestIndexTest, PicksTheClosestSample) {
  const std::vector<double> x = {0.0, 1.0, 2.0, 4.0};
  EXPECT_EQ(nearest_index(x, -5), 0);
  EXPECT_EQ(nearest_index(x, 0.4), 0);
  EXPECT_EQ(nearest_index(x, 0.6), 1);
  EXPECT_EQ(nearest_index(x, 3.1), 3);
  EXPECT_EQ(nearest_index(x, 99), 3);
  EXPECT_EQ(nearest_index({}, 1.0), -1);
}

TEST(ActivationColourTest, GetsGreenerAndBrighterWithActivation) {
  auto green = [](double v) { return (activation_colour(v) >> IM_COL32_G_SHIFT) & 0xFF; };
  EXPECT_LT(green(0.0), green(0.5));
  EXPECT_LT(green(0.5), green(1.0));
  EXPECT_EQ(activation_colour(-3), activation_colour(0));
  EXPECT_EQ(activation_colour(7), activation_colour(1));
  EXPECT_EQ(activation_colour(kNaN), activation_colour(0));
}

// An ImGui context with a built font atlas and no renderer: frames can be run and
// their draw lists and item state inspected.
void axes(plot::Panel& p, plot::Range x, const char* x_label, plot::Range y, const char* y_label) {
  p.x_range = x;
  p.x_label = x_label;
  p.y_range = y;
  p.y_label = y_label;
}

class PlotWidgetTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ctx_ = ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.DisplaySize = ImVec2(800, 600);
    io.DeltaTime = 1.0f / 60.0f;
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
  }
  void TearDown() override { ImGui::DestroyContext(ctx_); }

  // One frame with a window at (0, 0) holding the plot `fill` describes, `height` high.
  template <class Fill>
  PlotResult frame(ImVec2 mouse, Fill fill, PlotReadout readout = {}, float height = 200) {
    ImGui::GetIO().MousePos = mouse;
    ImGui::NewFrame();
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(ImVec2(500, 300));
    ImGui::Begin("plot window", nullptr, ImGuiWindowFlags_NoDecoration);
    plot::Panel p;
    fill(p);
    const PlotResult r = draw_plot("##p", ImVec2(400, height), p, readout);
    ImGui::End();
    ImGui::Render();
    return r;
  }

  ImGuiContext* ctx_ = nullptr;
  std::vector<double> xs_ = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  std::vector<double> ys_ = {0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0};
};

TEST_F(PlotWidgetTest, TicksCoverTheAxesAndTheAreaFitsTheFrame) {
  const PlotResult r = frame(ImVec2(-1000, -1000), [&](plot::Panel& p) {
    axes(p, {0, 10}, "time (s)", {0, 1}, "activation");
    p.add(plot::Line{xs_, ys_, plot::Color{0, 255, 0, 255}, 1.8, false, "taxel"});
  });
  ASSERT_GE(r.x_ticks.values.size(), 3u);
  ASSERT_GE(r.y_ticks.values.size(), 3u);
  EXPECT_DOUBLE_EQ(r.x_ticks.values.front(), 0.0);
  EXPECT_DOUBLE_EQ(r.x_ticks.values.back(), 10.0);
  for (double v : r.y_ticks.values) EXPECT_TRUE(v >= 0 && v <= 1);
  const ImVec2 origin = ImGui::GetStyle().WindowPadding;
  EXPECT_GT(r.transform.min.x, origin.x);  // room for the y tick labels
  EXPECT_GT(r.transform.min.y, origin.y);  // room for the y axis label
  EXPECT_LT(r.transform.max.x, origin.x + 400);
  EXPECT_LT(r.transform.max.y,
            origin.y + 200 - 2 * ImGui::GetTextLineHeight());  // x ticks and label
  EXPECT_FALSE(r.hovered);
  EXPECT_TRUE(r.readout.empty());
}

TEST_F(PlotWidgetTest, LegendListsNamedItemsOnly) {
  const std::vector<double> h = {0.5, 0.2};
  const std::vector<double> c = {2, 4};
  auto fill = [&](plot::Panel& p) {
    axes(p, {0, 10}, "D (cm)", {0, 1}, "f(D)");
    p.add(plot::Line{xs_, ys_, plot::Color{0, 255, 0, 255}, 1.8, false, "smoothed"});
    p.add(plot::Line{xs_, ys_, plot::Color{0, 0, 255, 255}, 1.8, false, ""});
    p.add(plot::centred_bars(c, h, 1.5, plot::Color{100, 100, 200, 255}, "f(D)"));
    p.add(plot::HLine{0.4, plot::Color{255, 160, 0, 255}, 1.5, true, "threshold"});
    p.add(plot::XSpan{1, 2, plot::Color{255, 0, 0, 60}, ""});
    p.add(plot::XMarker{3, plot::Color{255, 255, 255, 255}, "obj 1"});
  };
  EXPECT_EQ(frame(ImVec2(-1000, -1000), fill).legend_entries, 3);
  // Lines named elsewhere stay out of the legend; no legend at all when asked.
  EXPECT_EQ(frame(ImVec2(-1000, -1000),
                  [&](plot::Panel& p) {
                    fill(p);
                    p.legend_lists_lines = false;
                  })
                .legend_entries,
            2);
  EXPECT_EQ(frame(ImVec2(-1000, -1000),
                  [&](plot::Panel& p) {
                    fill(p);
                    p.legend = plot::LegendPlace::None;
                  })
                .legend_entries,
            0);
}

TEST_F(PlotWidgetTest, HoverReadsTheNearestSampleAndTheBarUnderThePointer) {
  const std::vector<double> h = {0.25, 0.75};
  const std::vector<double> c = {2, 6};
  auto fill = [&](plot::Panel& p) {
    axes(p, {0, 10}, "D (cm)", {0, 1}, "f(D)");
    p.add(plot::Line{xs_, ys_, plot::Color{0, 255, 0, 255}, 1.8, false, "smoothed"});
    p.add(plot::centred_bars(c, h, 2.0, plot::Color{100, 100, 200, 255}, "f(D)"));
  };
  const PlotReadout decimals{1, 2};
  const PlotResult first = frame(ImVec2(-1000, -1000), fill, decimals);  // the window exists now
  const ImVec2 at = first.transform.to_pixel(6.2, 0.5);
  PlotResult r = frame(at, fill, decimals);
  r = frame(at, fill, decimals);
  ASSERT_TRUE(r.hovered);
  EXPECT_NEAR(r.hover_x, 6.2, 0.05);
  ASSERT_EQ(r.readout.size(), 3u);
  EXPECT_EQ(r.readout[0], "D (cm)  6.2");
  EXPECT_EQ(r.readout[1], "smoothed  0.60");  // nearest sample x = 6
  EXPECT_EQ(r.readout[2], "f(D)  0.75");      // the bar over [5, 7]
}

TEST_F(PlotWidgetTest, HeatmapReadoutGivesTheCellUnderThePointer) {
  // 2 columns x 2 rows over [0, 10] x [0, 1]; row 0 is the bottom one.
  const std::vector<float> v = {0.1f, 0.2f, 0.3f, 0.4f};
  auto fill = [&](plot::Panel& p) {
    axes(p, {0, 10}, "D (cm)", {0, 1}, "TTC (s)");
    p.add(plot::Heatmap{{0, 10}, {0, 1}, 2, 2, v, "activation"});
  };
  const PlotResult first = frame(ImVec2(-1000, -1000), fill);
  const ImVec2 at = first.transform.to_pixel(7.5, 0.8);  // right column, top row
  frame(at, fill);
  const PlotResult r = frame(at, fill);
  ASSERT_TRUE(r.hovered);
  ASSERT_FALSE(r.readout.empty());
  EXPECT_EQ(r.readout.back(), "activation  0.40");
}

TEST_F(PlotWidgetTest, DegenerateRangesStillGiveADrawablePlot) {
  const PlotResult r = frame(ImVec2(-1000, -1000), [&](plot::Panel& p) {
    axes(p, {5, 5}, "t (s)", {kNaN, 1}, "D (cm)");
  });
  EXPECT_GT(r.transform.x.span(), 0);
  EXPECT_GT(r.transform.y.span(), 0);
  EXPECT_TRUE(std::isfinite(r.transform.y.min));
}

// The bands of rows that the y tick labels' glyphs cover in the last frame (left of
// the tick marks, above the x labels), separated by at least one clear row. Labels
// drawn on top of each other merge their bands.
int drawn_y_label_bands(const PlotTransform& t) {
  constexpr ImU32 kTickTextColour = IM_COL32(185, 190, 200, 255);  // plot_widget.cpp's
  std::vector<std::pair<float, float>> rows;                       // each glyph's top and bottom
  const ImDrawData* data = ImGui::GetDrawData();
  for (int l = 0; l < data->CmdListsCount; ++l) {
    std::vector<ImDrawVert> text;
    for (const ImDrawVert& d : data->CmdLists[l]->VtxBuffer)
      if (d.col == kTickTextColour) text.push_back(d);
    EXPECT_EQ(text.size() % 4, 0u);  // one quad per glyph
    for (std::size_t q = 0; q + 4 <= text.size(); q += 4) {
      float x1 = -1e9f, y0 = 1e9f, y1 = -1e9f;
      for (std::size_t k = q; k < q + 4; ++k) {
        x1 = std::max(x1, text[k].pos.x);
        y0 = std::min(y0, text[k].pos.y);
        y1 = std::max(y1, text[k].pos.y);
      }
      if (x1 < t.min.x - 4 && y0 < t.max.y + 4) rows.push_back({y0, y1});
    }
  }
  std::sort(rows.begin(), rows.end());
  int bands = 0;
  float bottom = -1e9f;
  for (const auto& [top, low] : rows) {
    if (top >= bottom + 1.0f) ++bands;
    bottom = std::max(bottom, low);
  }
  return bands;
}

// No tick labels on top of each other, whatever the data: an empty count plot in a
// short panel (the inspector's "samples" before any sample), a constant series, a
// range too small for its height; read from the ticks and from the glyphs drawn.
TEST_F(PlotWidgetTest, TickLabelsNeverOverlap) {
  const float fh = ImGui::GetTextLineHeight();
  struct Case {
    const char* what;
    plot::Range y;
    float height;
    bool integer;
  };
  const Case cases[] = {{"empty counts", plot::snapped_range({0, 1}, 3), 80, true},
                        {"empty, fractional", plot::snapped_range({0, 1}, 3), 80, false},
                        {"constant series", {0.4, 0.4}, 90, false},
                        {"tiny panel", {0, 1}, 45, false},
                        {"tall panel", {0, 1}, 300, false}};
  for (const Case& c : cases) {
    const PlotResult r = frame(
        ImVec2(-1000, -1000),
        [&](plot::Panel& p) {
          axes(p, {-10, 20}, "D (cm)", c.y, "samples");
          p.y_ticks = 5;  // more than the short panels hold
          p.y_integer = c.integer;
          const std::vector<double> zeros(11, c.y.min);
          p.add(plot::Line{xs_, zeros, plot::Color{255, 255, 255, 255}, 1.8, false, "s"});
        },
        {}, c.height);
    ASSERT_FALSE(r.y_ticks.values.empty()) << c.what;
    EXPECT_EQ(drawn_y_label_bands(r.transform), static_cast<int>(r.y_ticks.values.size()))
        << c.what;
    for (std::size_t i = 1; i < r.y_ticks.values.size(); ++i) {
      const float gap = r.transform.to_pixel(0, r.y_ticks.values[i - 1]).y -
                        r.transform.to_pixel(0, r.y_ticks.values[i]).y;
      EXPECT_GE(gap, 0.85f * fh) << c.what << ": labels " << r.y_ticks.values[i - 1] << " and "
                                 << r.y_ticks.values[i] << " are " << gap << " px apart";
    }
    if (c.integer) {
      for (double v : r.y_ticks.values) EXPECT_EQ(v, std::round(v)) << c.what;
    }
    if (c.height >= 300) {
      EXPECT_GE(r.y_ticks.values.size(), 4u) << "a tall panel keeps its ticks";
    }
  }
}

}  // namespace
}  // namespace periskin::app
