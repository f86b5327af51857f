// The real GLFW window (under Xvfb) shows what `periskin render --ui` shows:
// same renderer, same panels, same layout. The status bar differs by design
// (fps and GL context), so the bottom rows are left out of the comparison.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "app/ui/app_state.h"
#include "app/ui/headless.h"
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
  const std::string cmd = std::string(XVFB_RUN) + " -a -s '-screen 0 1600x900x24' " + PERISKIN_BIN + " " +
                          scene + " --size 1024x640 --frames 4 --screenshot " + shot.string() + " >/dev/null 2>&1";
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

}  // namespace
}  // namespace periskin
