// The recorder writes a video that OpenCV reads back with the frame count and the size
// expected: 5 s at 30 fps is 150 frames, whatever rate the app drew at.
#include "app/ui/video_recorder.h"

#include <gtest/gtest.h>

#include <opencv2/videoio.hpp>

#include "core/error.h"
#include "core/file_io.h"
#include "support/test_support.h"

namespace periskin::app {
namespace {

Image picture(int w, int h, int i) {
  Image img(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = &img.rgba[(static_cast<std::size_t>(y) * w + x) * 4];
      p[0] = static_cast<std::uint8_t>(x + i);
      p[1] = static_cast<std::uint8_t>(y);
      p[2] = static_cast<std::uint8_t>(i * 3);
      p[3] = 255;
    }
  return img;
}

int frames_read_back(const std::filesystem::path& file, int& w, int& h) {
  cv::VideoCapture cap(file.string());
  EXPECT_TRUE(cap.isOpened());
  w = static_cast<int>(cap.get(cv::CAP_PROP_FRAME_WIDTH));
  h = static_cast<int>(cap.get(cv::CAP_PROP_FRAME_HEIGHT));
  int n = 0;
  cv::Mat m;
  while (cap.read(m)) ++n;
  return n;
}

TEST(VideoRecorderTest, FiveSecondsAreOneHundredFiftyFramesAtThirtyFps) {
  testing::TempDir dir;
  const auto file = dir / "session.avi";
  {
    VideoRecorder rec(file, 320, 240);
    // The app draws at 60 frames a second for 5 s (301 pictures, 0 to 5 s).
    for (int i = 0; i <= 300; ++i) rec.add(picture(320, 240, i), i / 60.0);
    EXPECT_EQ(rec.finish(), 150);
  }
  int w = 0, h = 0;
  EXPECT_EQ(frames_read_back(file, w, h), 150);
  EXPECT_EQ(w, 320);
  EXPECT_EQ(h, 240);
}

TEST(VideoRecorderTest, ASlowAppRepeatsPicturesAndOtherSizesAreScaled) {
  testing::TempDir dir;
  const auto file = dir / "slow.avi";
  VideoRecorder rec(file, 160, 120);
  // 8 pictures a second of another size, for 5 s.
  for (int i = 0; i <= 40; ++i) rec.add(picture(200, 100, i), i / 8.0);
  EXPECT_EQ(rec.finish(), 150);
  EXPECT_DOUBLE_EQ(rec.seconds(), 5.0);
  int w = 0, h = 0;
  EXPECT_EQ(frames_read_back(file, w, h), 150);
  EXPECT_EQ(w, 160);
}

TEST(VideoRecorderTest, AnUnwritablePlaceIsAnError) {
  testing::TempDir dir;
  write_file_atomic(dir / "a-file", "x");
  EXPECT_THROW(VideoRecorder(dir / "a-file" / "x.avi", 320, 240), Error);
  EXPECT_THROW(VideoRecorder("x.avi", 4, 4), Error);
}

}  // namespace
}  // namespace periskin::app
