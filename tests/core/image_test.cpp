#include "core/image.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/file_io.h"
#include "support/test_support.h"

namespace periskin {

TEST(Image, PngRoundTripKeepsEveryPixel) {
  testing::TempDir dir;
  Image img(7, 5, 0x102030ff);
  img.pixel(6, 4)[0] = 250;
  img.pixel(0, 0)[3] = 128;
  write_png(dir / "x.png", img);
  const Image back = read_png(dir / "x.png");
  ASSERT_EQ(back.width, 7);
  ASSERT_EQ(back.height, 5);
  EXPECT_EQ(back.rgba, img.rgba);
  EXPECT_EQ(back.pixel(1, 1)[1], 0x20);
}

TEST(Image, GarbageIsAClearError) {
  testing::TempDir dir;
  write_file_atomic(dir / "bad.png", "definitely not a png");
  try {
    read_png(dir / "bad.png");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.png"), std::string::npos);
  }
  EXPECT_THROW(write_png(dir / "empty.png", Image()), Error);
}

}  // namespace periskin
