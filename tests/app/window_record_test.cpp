// Recording in the real window (under Xvfb), driven by xdotool as a user's keyboard:
//  - F12 starts a video and F12 stops it; the video reads back in OpenCV at the window's size;
//  - `periskin --record DIR` with keys typed, then `periskin run --replay`: the same
//    representation bytes and summary.md but for the wall-clock figures;
//  - closing the window writes the user's window layout.
// Nothing waits a fixed time (xvfb_script.h).
#include <gtest/gtest.h>

#include <opencv2/videoio.hpp>

#include <regex>
#include <string>

#include "core/file_io.h"
#include "core/resources.h"
#include "support/test_support.h"
#include "xvfb_script.h"

namespace periskin {
namespace {

using xvfb_script::key;
using xvfb_script::poll;
using xvfb_script::start_app;

TEST(WindowRecordingTest, F12StartsAndStopsAVideoThatOpenCvReadsBack) {
  testing::TempDir dir;
  const std::string scene = resource_file("scenes", "learn-left-forearm.toml").string();
  // F12 once: the .avi appears and grows past a few frames; F12 again: the app prints its
  // path when the video is closed. Ctrl+Q closes the window.
  const std::string script =
      start_app(dir, scene + " --size 800x500") + key("F12") +
      poll("[ \"$(find . -maxdepth 1 -name 'periskin-*.avi' -size +60k)\" ]", 60, 5) + key("F12") +
      poll("grep -q '\\.avi$' app.txt", 30, 6) + key("ctrl+q") + "wait $app\n";
  ASSERT_EQ(xvfb_script::run(dir, script), 0) << read_text_file(dir / "log.txt") << "\n"
                                              << read_text_file(dir / "app.txt");
  std::smatch m;
  const std::string out = read_text_file(dir / "app.txt");
  ASSERT_TRUE(std::regex_search(out, m, std::regex("(periskin-[0-9-]+\\.avi)"))) << out;
  cv::VideoCapture cap((dir / m[1].str()).string());
  ASSERT_TRUE(cap.isOpened()) << m[1];
  EXPECT_EQ(cap.get(cv::CAP_PROP_FRAME_WIDTH), 800);
  EXPECT_EQ(cap.get(cv::CAP_PROP_FRAME_HEIGHT), 500);
  const int frames = static_cast<int>(cap.get(cv::CAP_PROP_FRAME_COUNT));
  int decoded = 0;
  for (cv::Mat f; cap.read(f);) {
    EXPECT_EQ(f.cols, 800);
    ++decoded;
  }
  EXPECT_GE(decoded, 2) << "more than 60 kB of Motion JPEG";
  EXPECT_EQ(decoded, frames);
  // The window closed: the layout it leaves is kept for the user.
  const std::string layout = read_text_file(dir / "config" / "periskin" / "window-layout.txt");
  EXPECT_NE(layout.find("display 800 500"), std::string::npos) << layout;
  EXPECT_NE(layout.find("panel inspector"), std::string::npos) << layout;
}

// Projector mode (F11) turned on in one window comes back in the next.
TEST(WindowRecordingTest, TheLayoutAUserLeavesComesBack) {
  testing::TempDir dir;
  const std::string scene = resource_file("scenes", "learn-left-forearm.toml").string();
  const std::string layout = (dir / "config" / "periskin" / "window-layout.txt").string();
  const std::string script = start_app(dir, scene + " --size 800x500") + key("F11") +
                             key("ctrl+q") + "wait $app || exit 7\n" + "grep -q 'projector on' " +
                             layout + " || exit 8\n" + start_app(dir, scene + " --size 800x500") +
                             key("F11") + key("ctrl+q") + "wait $app || exit 9\n";
  ASSERT_EQ(xvfb_script::run(dir, script), 0) << read_text_file(dir / "log.txt") << "\n"
                                              << read_text_file(dir / "app.txt");
  // The second window started in projector mode, so its F11 turned it off.
  EXPECT_NE(read_text_file(layout).find("projector off"), std::string::npos);
}

std::string without_wall_clock(std::string s) {
  return std::regex_replace(s, std::regex(" in [0-9.e+-]+ s wall: [0-9.e+-]+x real time"), "");
}

// Keys typed into a recorded window (A: an approach, S: a shower, L: learning off and on),
// then the replay headless: the same representation, byte for byte.
TEST(WindowRecordingTest, RecordedWindowSessionReplaysToTheSameBytes) {
  testing::TempDir dir;
  const std::string scene = resource_file("scenes", "default.toml").string();
  const std::string script =
      start_app(dir, "--record rec " + scene + " --size 800x500 --frames 400") + key("a") +
      key("s") + key("l") + key("l") + "wait $app || exit 7\n" + PERISKIN_BIN +
      " run --replay rec/session.txt --out out >replay.txt 2>&1 || exit 8\n";
  ASSERT_EQ(xvfb_script::run(dir, script), 0) << read_text_file(dir / "log.txt") << "\n"
                                              << read_text_file(dir / "app.txt");
  const std::string session = read_text_file(dir / "rec" / "session.txt");
  EXPECT_NE(session.find(" approach "), std::string::npos) << session;
  EXPECT_NE(session.find(" shower "), std::string::npos) << session;
  EXPECT_NE(session.find(" learning "), std::string::npos) << session;
  const std::string recorded = read_text_file(dir / "rec" / "representation.pps");
  EXPECT_EQ(read_text_file(dir / "out" / "representation.pps"), recorded);
  EXPECT_EQ(without_wall_clock(read_text_file(dir / "out" / "summary.md")),
            without_wall_clock(read_text_file(dir / "rec" / "summary.md")));
}

}  // namespace
}  // namespace periskin
