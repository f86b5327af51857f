// The real GLFW window (under Xvfb) shows what `periskin render --ui` shows:
// same renderer, same panels, same layout. The status bar differs by design
// (fps and GL context), so the bottom rows are left out of the comparison. And
// quick key taps, sent by xdotool through XTest as a user's keyboard would, each
// take effect once.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <map>
#include <sstream>
#include <string>

#include "app/ui/app_state.h"
#include "app/ui/headless.h"
#include "core/file_io.h"
#include "core/image.h"
#include "core/resources.h"
#include "render/screenshot_check.h"
#include "support/test_support.h"

namespace periskin {
namespace {

Image crop_top(const Image& img, int height) {
  Image out(img.width, height);
  std::copy_n(img.rgba.begin(), out.rgba.size(), out.rgba.begin());
  return out;
}

TEST(WindowGLTest, WindowMatchesHeadlessRender) {
  testing::TempDir dir;
  const auto shot = dir / "window.png";
  const std::string scene = resource_file("scenes", "default.toml").string();
  const std::string cmd = std::string(XVFB_RUN) + " -a -s '-screen 0 1600x900x24 -noreset' " + PERISKIN_BIN +
                          " " + scene + " --size 1024x640 --quality high --frames 4 --screenshot " +
                          shot.string() + " >/dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const Image window = read_png(shot);
  ASSERT_EQ(window.width, 1024);
  ASSERT_EQ(window.height, 640);

  app::HeadlessRenderer headless(true);
  app::AppState state = app::AppState::load(scene);
  const Image image = headless.render(state, 1024, 640);
  const int status_bar = 40;
  // The window's default framebuffer and the headless FBO anti-alias edges
  // differently (Xvfb's GLX visuals), so silhouettes and taxel rims differ by
  // up to a full channel: about 1.7% of the pixels here. A panel moved, resized
  // or drawn differently changes far more (over 10%), which is what this catches.
  const ImageTolerance tol{255, 0.04, 8};
  const ImageDiff d =
      compare_images(crop_top(window, 640 - status_bar), crop_top(image, 640 - status_bar), tol);
  EXPECT_TRUE(d.passes(tol)) << "worst " << d.worst_channel_diff << ", differing "
                             << d.differing_share * 100 << "%";
  if (!d.passes(tol)) {
    write_png("window-vs-headless-window.png", window);
    write_png("window-vs-headless-headless.png", image);
    write_png("window-vs-headless-diff.png", d.diff);
  }
}

// key=value lines of `periskin --report`.
std::map<std::string, std::string> read_report(const std::filesystem::path& file) {
  std::map<std::string, std::string> out;
  std::istringstream in(read_text_file(file));
  std::string line;
  while (std::getline(in, line))
    if (const auto eq = line.find('='); eq != std::string::npos)
      out[line.substr(0, eq)] = line.substr(eq + 1);
  return out;
}

// F1, Tab and Space tapped (each pressed and released within a few milliseconds,
// far less than a frame of the software-GL window), then Ctrl+Q: each tap was seen
// as one press and took effect once (help shown, panels hidden, paused).
TEST(WindowGLTest, QuickTapsTakeEffectOnce) {
#ifndef XDOTOOL
  GTEST_SKIP() << "xdotool is not installed (scripts/install-deps)";
#else
  testing::TempDir dir;
  const auto report = dir / "report.txt";
  const std::string scene = resource_file("scenes", "learn-left-forearm.toml").string();
  const std::string x = XDOTOOL;
  // The app waits for nothing: xdotool finds its window, focuses it and types. A run
  // that goes wrong ends by itself (timeout) instead of hanging the suite.
  const std::string script =
      "timeout 120 " + std::string(PERISKIN_BIN) + " " + scene +
      " --size 800x500 --frames 100000 --report " + report.string() + " &\n" +
      "app=$!\n"
      "id=$(" +
      x + " search --sync --onlyvisible --name '^Periskin') || exit 3\n" + x +
      " windowfocus --sync $id || exit 4\n" + x + " keydown --delay 0 F1 keyup --delay 0 F1\n" + x +
      " keydown --delay 0 Tab keyup --delay 0 Tab\n" + x +
      " keydown --delay 0 space keyup --delay 0 space\n" + x +
      " key ctrl+q\n"
      "wait $app\n";
  write_file_atomic(dir / "taps.sh", script);
  const std::string cmd = std::string(XVFB_RUN) + " -a -s '-screen 0 1024x768x24 -noreset' sh " +
                          (dir / "taps.sh").string() + " >" + (dir / "log.txt").string() + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd << "\n" << read_text_file(dir / "log.txt");
  auto r = read_report(report);
  EXPECT_EQ(r["help"], "1");
  EXPECT_EQ(r["panels"], "0");
  EXPECT_EQ(r["paused"], "1");
  EXPECT_EQ(r["key_" + std::to_string(GLFW_KEY_F1)], "1");
  EXPECT_EQ(r["key_" + std::to_string(GLFW_KEY_TAB)], "1");
  EXPECT_EQ(r["key_" + std::to_string(GLFW_KEY_SPACE)], "1");
  EXPECT_EQ(r["quality"].rfind("auto: fast", 0), 0u) << "llvmpipe under Xvfb is fast";
#endif
}

}  // namespace
}  // namespace periskin
