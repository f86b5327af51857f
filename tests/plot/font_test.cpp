#include "plot/font.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/error.h"

namespace periskin::plot {
namespace {

#define REQUIRE_DEFAULT_FONT()                    \
  if (!std::filesystem::exists(kDefaultFontPath)) \
  GTEST_SKIP() << kDefaultFontPath << " is absent (install fonts-dejavu-core): skipped"

// Bounding box of the pixels that are no longer white.
struct Ink {
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1, count = 0;
};
Ink ink(const Image& img) {
  Ink k;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      if (img.pixel(x, y)[0] < 250) {
        k.x0 = std::min(k.x0, x);
        k.y0 = std::min(k.y0, y);
        k.x1 = std::max(k.x1, x);
        k.y1 = std::max(k.y1, y);
        ++k.count;
      }
  return k;
}

TEST(Font, MissingFileIsAClearError) {
  try {
    Font::load("/nonexistent/NoSuchFont.ttf");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.where().file, "/nonexistent/NoSuchFont.ttf");
    EXPECT_NE(std::string(e.what()).find("not found"), std::string::npos);
  }
}

TEST(Font, NotAFontIsAClearError) {
  // This test file itself is not a TrueType font.
  EXPECT_THROW(Font::load(__FILE__), Error);
}

TEST(Font, WidthsAndMetrics) {
  REQUIRE_DEFAULT_FONT();
  const Font& f = Font::default_font();
  const double a = f.text_width("a", 20), ab = f.text_width("ab", 20);
  EXPECT_GT(a, 0.0);
  EXPECT_GT(ab, a);
  EXPECT_NEAR(f.text_width("ab", 40), 2 * ab, 0.5);
  const Font::Metrics m = f.metrics(20);
  EXPECT_GT(m.ascent, 10.0);
  EXPECT_GT(m.descent, 0.0);
  EXPECT_LT(m.ascent + m.descent, 30.0);
  EXPECT_GT(f.text_width("\xcf\x83 \xc2\xb1", 20), 0.0);  // "σ ±" in UTF-8
  EXPECT_GT(f.text_width("\xff\xfe", 20), 0.0);           // malformed bytes: replacement glyphs
}

TEST(Font, DrawsInsideItsBox) {
  REQUIRE_DEFAULT_FONT();
  const Font& f = Font::default_font();
  Image img(200, 60, 0xffffffff);
  const double w = f.text_width("Hxg", 24);
  f.draw(img, "Hxg", 20.0, 40.0, 24, Color::hex(0x000000));
  const Ink k = ink(img);
  ASSERT_GT(k.count, 50);
  EXPECT_GE(k.x0, 19);
  EXPECT_LE(k.x1, 20 + static_cast<int>(w) + 1);
  const Font::Metrics m = f.metrics(24);
  EXPECT_GE(k.y0, 40 - static_cast<int>(m.ascent) - 1);
  EXPECT_LE(k.y1, 40 + static_cast<int>(m.descent) + 1);
  EXPECT_GT(k.y1, 40);  // the 'g' descends below the baseline
}

TEST(Font, VerticalTextRunsUpwards) {
  REQUIRE_DEFAULT_FONT();
  const Font& f = Font::default_font();
  Image img(60, 200, 0xffffffff);
  f.draw(img, "label", 40.0, 180.0, 20, Color::hex(0x000000), true);
  const Ink k = ink(img);
  ASSERT_GT(k.count, 30);
  EXPECT_GT(k.y1 - k.y0, 2 * (k.x1 - k.x0));  // tall and narrow
  EXPECT_LE(k.y1, 181);
  EXPECT_LE(k.x1, 41);  // letters lie left of the vertical baseline
}

TEST(Font, DrawingClipsToTheImage) {
  REQUIRE_DEFAULT_FONT();
  Image img(10, 10, 0xffffffff);
  EXPECT_NO_THROW(Font::default_font().draw(img, "clipped text", -5.0, 5.0, 30, Color::hex(0)));
}

TEST(BlendPixel, CoverageAndAlpha) {
  Image img(1, 1, 0xffffffff);
  blend_pixel(img, 0, 0, Color::hex(0x000000), 0.5);
  EXPECT_NEAR(img.pixel(0, 0)[0], 128, 1);
  blend_pixel(img, 0, 0, Color::hex(0x000000, 0), 1.0);  // transparent: nothing
  EXPECT_NEAR(img.pixel(0, 0)[0], 128, 1);
  blend_pixel(img, 0, 0, Color::hex(0xff0000), 1.0);
  EXPECT_EQ(img.pixel(0, 0)[0], 255);
  EXPECT_EQ(img.pixel(0, 0)[1], 0);
}

}  // namespace
}  // namespace periskin::plot
