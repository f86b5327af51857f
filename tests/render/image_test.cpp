#include "render/image.h"

#include <gtest/gtest.h>

namespace periskin {
namespace {

Image gradient(int w, int h) {
  Image img(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = img.pixel(x, y);
      p[0] = std::uint8_t(x * 7);
      p[1] = std::uint8_t(y * 11);
      p[2] = std::uint8_t(x + y);
    }
  return img;
}

TEST(CompareImages, IdenticalImagesPassWithZeroDiff) {
  const Image a = gradient(16, 9);
  const ImageDiff d = compare_images(a, a, {});
  EXPECT_TRUE(d.same_size);
  EXPECT_EQ(d.worst_channel_diff, 0);
  EXPECT_EQ(d.differing_share, 0);
  EXPECT_EQ(d.mean_abs_diff, 0);
  EXPECT_TRUE(d.passes({}));
  EXPECT_EQ(d.diff.width, 16);
  EXPECT_EQ(d.diff.height, 9);
}

TEST(CompareImages, WorstShareAndMeanAreMeasured) {
  const Image golden = gradient(10, 10);
  Image actual = golden;
  actual.pixel(3, 4)[1] = std::uint8_t(golden.pixel(3, 4)[1] + 60);  // one pixel far off
  actual.pixel(5, 5)[2] = std::uint8_t(golden.pixel(5, 5)[2] + 5);   // one under the noise floor
  ImageTolerance tol;
  tol.noise_floor = 8;
  const ImageDiff d = compare_images(actual, golden, tol);
  EXPECT_EQ(d.worst_channel_diff, 60);
  EXPECT_DOUBLE_EQ(d.differing_share, 1.0 / 100);
  EXPECT_DOUBLE_EQ(d.mean_abs_diff, 65.0 / 300);
  // The diff map shows the far-off pixel in red, the rest not.
  EXPECT_GT(d.diff.pixel(3, 4)[0], 200);
  EXPECT_LT(d.diff.pixel(5, 5)[0], 100);
}

TEST(CompareImages, PassesAppliesBothLimits) {
  const Image golden = gradient(10, 10);
  Image actual = golden;
  for (int x = 0; x < 10; ++x)
    actual.pixel(x, 0)[0] = std::uint8_t(golden.pixel(x, 0)[0] ^ 0x20);  // 32 off
  ImageTolerance tol;
  tol.noise_floor = 8;
  tol.max_channel_diff = 40;
  tol.max_differing_share = 0.2;
  EXPECT_TRUE(compare_images(actual, golden, tol).passes(tol));
  tol.max_channel_diff = 31;  // worst-pixel limit breaks
  EXPECT_FALSE(compare_images(actual, golden, tol).passes(tol));
  tol.max_channel_diff = 40;
  tol.max_differing_share = 0.05;  // 10% of pixels differ: share limit breaks
  EXPECT_FALSE(compare_images(actual, golden, tol).passes(tol));
}

TEST(CompareImages, AlphaIsIgnored) {
  const Image golden = gradient(4, 4);
  Image actual = golden;
  actual.pixel(1, 1)[3] = 0;
  EXPECT_EQ(compare_images(actual, golden, {}).worst_channel_diff, 0);
}

TEST(CompareImages, DifferentSizesNeverPass) {
  const ImageDiff d = compare_images(gradient(4, 4), gradient(4, 5), {});
  EXPECT_FALSE(d.same_size);
  EXPECT_FALSE(d.passes({255, 1.0, 255}));
  EXPECT_EQ(d.differing_share, 1.0);
}

TEST(CompareImages, MalformedBuffersCountAsDifferentSizes) {
  Image bad = gradient(4, 4);
  bad.rgba.resize(10);
  EXPECT_FALSE(compare_images(bad, gradient(4, 4), {}).same_size);
}

}  // namespace
}  // namespace periskin
