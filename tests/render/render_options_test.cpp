// The render options without GL: level names, samples, and the parts of a target
// that covered rectangles leave open (where the fast level upscales).
#include "render/render_options.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

namespace periskin {
namespace {

TEST(RenderOptions, LevelsHaveNamesAndSamples) {
  for (RenderQuality q : {RenderQuality::High, RenderQuality::Fast})
    EXPECT_EQ(parse_render_quality(to_string(q)), q);
  EXPECT_FALSE(parse_render_quality("auto"));  // the window's choice, not a level
  EXPECT_FALSE(parse_render_quality("HIGH"));
  EXPECT_EQ(msaa_samples_for(RenderQuality::High), 4);
  EXPECT_EQ(msaa_samples_for(RenderQuality::Fast), 0);
  EXPECT_EQ(RenderOptions{}.quality, RenderQuality::High);  // the goldens' level by default
}

// Every pixel of the target is in exactly one open rectangle or in a covered one.
void expect_partition(int w, int h, const std::vector<PixelRect>& covered) {
  const std::vector<PixelRect> open = uncovered_rects(w, h, covered);
  std::vector<int> hits(std::size_t(w) * std::size_t(h), 0);
  for (const PixelRect& r : open) {
    ASSERT_TRUE(r.x0 >= 0 && r.y0 >= 0 && r.x1 <= w && r.y1 <= h && r.x0 < r.x1 && r.y0 < r.y1);
    for (int y = r.y0; y < r.y1; ++y)
      for (int x = r.x0; x < r.x1; ++x) ++hits[std::size_t(y) * std::size_t(w) + std::size_t(x)];
  }
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const bool hidden = std::any_of(covered.begin(), covered.end(), [&](const PixelRect& c) {
        return x >= c.x0 && x < c.x1 && y >= c.y0 && y < c.y1;
      });
      ASSERT_EQ(hits[std::size_t(y) * std::size_t(w) + std::size_t(x)], hidden ? 0 : 1)
          << x << "," << y;
    }
}

TEST(RenderOptions, UncoveredRectsPartitionWhatIsLeft) {
  EXPECT_EQ(uncovered_rects(64, 48, {}), (std::vector<PixelRect>{{0, 0, 64, 48}}));
  const PixelRect all{0, 0, 64, 48};
  EXPECT_TRUE(uncovered_rects(64, 48, std::span(&all, 1)).empty());
  expect_partition(64, 48, {{10, 5, 30, 40}});
  expect_partition(64, 48, {{10, 5, 30, 40}, {20, 20, 60, 30}, {-5, -5, 3, 100}});  // overlaps
  expect_partition(64, 48, {{10, 10, 10, 20}, {30, 40, 20, 10}});                   // empty ones
  // The GUI's layout: two columns and the plots between them, as panels go.
  const std::vector<PixelRect> gui = {{16, 16, 344, 660},
                                      {946, 16, 1264, 350},
                                      {946, 366, 1264, 660},
                                      {366, 390, 924, 660},
                                      {0, 686, 1280, 720}};
  const auto open = uncovered_rects(1280, 720, gui);
  EXPECT_LE(open.size(), 20u);
  long area = 0;
  for (const PixelRect& r : open) area += long(r.x1 - r.x0) * (r.y1 - r.y0);
  long covered = 0;
  for (const PixelRect& r : gui) covered += long(r.x1 - r.x0) * (r.y1 - r.y0);  // disjoint
  EXPECT_EQ(area, 1280L * 720 - covered);
}

TEST(RenderOptions, UncoveredRectsOfRandomLayouts) {
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> coord(-10, 70);
  for (int k = 0; k < 40; ++k) {
    std::vector<PixelRect> covered;
    for (int i = 0; i < 1 + k % 6; ++i) {
      const int x = coord(rng), y = coord(rng);
      covered.push_back({x, y, x + coord(rng) / 2, y + coord(rng) / 2});
    }
    expect_partition(60, 50, covered);
  }
}

TEST(RenderOptions, OnlyTheFirstCoveredRectsCount) {
  // A flood of rectangles costs a bounded amount: beyond the cap they are ignored
  // (drawn over, which is harmless), never a quadratic blow-up.
  std::vector<PixelRect> many;
  for (int i = 0; i < 1000; ++i) many.push_back({i % 50, i % 40, i % 50 + 2, i % 40 + 2});
  const auto open = uncovered_rects(100, 80, many);
  std::vector<PixelRect> first(many.begin(), many.begin() + long(kMaxCoveredRects));
  EXPECT_EQ(open, uncovered_rects(100, 80, first));
}

}  // namespace
}  // namespace periskin
