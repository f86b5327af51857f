// Screenshot tests of hand-built SceneViews against goldens in
// screenshots/render/ (PERISKIN_UPDATE_GOLDENS=1 rewrites them), and the
// golden check itself.
#include <gtest/gtest.h>

#include <cstdlib>

#include "core/file_io.h"
#include "gl_fixture.h"
#include "render/screenshot_check.h"
#include "support/test_support.h"
#include "test_scenes.h"

namespace periskin {
namespace {

// Mesa llvmpipe gives the same pixels for the same input on one machine; the
// tolerance absorbs other CPUs and Mesa versions (anti-aliased edges move by a
// sample, shading rounds differently) but catches anything a person would see:
// at most 0.5% of the pixels may differ by more than 10 levels, none by more
// than 96.
ImageTolerance screenshot_tolerance() {
  ImageTolerance t;
  t.max_channel_diff = 96;
  t.max_differing_share = 0.005;
  t.noise_floor = 10;
  return t;
}

TEST(ScreenshotGLTest, Primitives) {
  Camera cam;
  cam.target = Vec3(0, 0, 0.02);
  cam.distance = 1.25;
  cam.azimuth = 0.35;
  cam.elevation = 0.42;
  const Image img = testing::render_offscreen(testing::primitives_scene(), cam, 480, 300);
  EXPECT_TRUE(testing::matches_golden(img, "render/primitives.png", screenshot_tolerance()));
}

TEST(ScreenshotGLTest, SkinPatchWithConesArrowAndTrajectory) {
  Camera cam;
  cam.target = Vec3(-0.19, -0.2, 0.07);
  cam.distance = 0.5;
  cam.azimuth = 0.9;
  cam.elevation = 0.45;
  const Image img = testing::render_offscreen(testing::skin_patch_scene(), cam, 480, 360);
  EXPECT_TRUE(testing::matches_golden(img, "render/skin_patch.png", screenshot_tolerance()));
}

TEST(ScreenshotGLTest, MannequinThreeQuarter) {
  // The scene is what it claims (the bench times the same one).
  const SceneView scene = testing::mannequin_scene();
  EXPECT_EQ(scene.shapes.size(), 41u);
  EXPECT_GT(scene.taxels.size(), 2500u);
  EXPECT_GE(scene.cones.size(), 3u);
  const Image img = testing::render_offscreen(testing::mannequin_scene(),
                                              *camera_preset("three_quarter"), 560, 420);
  EXPECT_TRUE(
      testing::matches_golden(img, "render/mannequin_three_quarter.png", screenshot_tolerance()));
}

TEST(ScreenshotGLTest, MannequinLeftArm) {
  const Image img =
      testing::render_offscreen(testing::mannequin_scene(), *camera_preset("left_arm"), 480, 360);
  EXPECT_TRUE(
      testing::matches_golden(img, "render/mannequin_left_arm.png", screenshot_tolerance()));
}

// The fast level (no shadow map, vertex lighting, point-sprite taxels, no
// multisampling) has goldens of its own; the tolerance is the same.
TEST(ScreenshotGLTest, MannequinThreeQuarterFast) {
  RenderOptions fast;
  fast.quality = RenderQuality::Fast;
  const Image img = testing::render_offscreen(testing::mannequin_scene(),
                                              *camera_preset("three_quarter"), 560, 420, fast);
  EXPECT_TRUE(testing::matches_golden(img, "render/mannequin_three_quarter_fast.png",
                                      screenshot_tolerance()));
}

TEST(ScreenshotGLTest, SkinPatchWithConesArrowAndTrajectoryFast) {
  Camera cam;
  cam.target = Vec3(-0.19, -0.2, 0.07);
  cam.distance = 0.5;
  cam.azimuth = 0.9;
  cam.elevation = 0.45;
  RenderOptions fast;
  fast.quality = RenderQuality::Fast;
  const Image img = testing::render_offscreen(testing::skin_patch_scene(), cam, 480, 360, fast);
  EXPECT_TRUE(testing::matches_golden(img, "render/skin_patch_fast.png", screenshot_tolerance()));
}

// ---- The check itself (no GL) ----

// These tests set PERISKIN_UPDATE_GOLDENS themselves: a goldens refresh run must not change them.
class ScreenshotCheck : public ::testing::Test {
 protected:
  void SetUp() override {
    if (const char* v = std::getenv("PERISKIN_UPDATE_GOLDENS")) saved_ = v;
    unsetenv("PERISKIN_UPDATE_GOLDENS");
  }
  void TearDown() override {
    if (!saved_.empty()) setenv("PERISKIN_UPDATE_GOLDENS", saved_.c_str(), 1);
  }

 private:
  std::string saved_;
};

Image checker(int w, int h, int shift) {
  Image img(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      img.pixel(x, y)[0] = std::uint8_t(((x + shift) / 4 + y / 4) % 2 * 200);
  return img;
}

TEST_F(ScreenshotCheck, MatchingImagePassesAndReportsFigures) {
  testing::TempDir dir;
  const Image golden = checker(32, 16, 0);
  write_png(dir / "g.png", golden);
  const auto r = testing::matches_golden_file(golden, dir / "g.png", {});
  EXPECT_TRUE(r);
  EXPECT_NE(std::string(r.message()).find("worst channel diff 0"), std::string::npos)
      << r.message();
}

TEST_F(ScreenshotCheck, MismatchWritesActualAndDiffNextToTheBuild) {
  testing::TempDir dir;
  write_png(dir / "shifted.png", checker(32, 16, 0));
  const Image actual = checker(32, 16, 2);
  const auto r = testing::matches_golden_file(actual, dir / "shifted.png", {});
  EXPECT_FALSE(r);
  const auto out = std::filesystem::current_path() / "screenshot-failures";
  EXPECT_TRUE(std::filesystem::exists(out / "shifted.actual.png")) << r.message();
  EXPECT_TRUE(std::filesystem::exists(out / "shifted.diff.png")) << r.message();
  EXPECT_EQ(read_png(out / "shifted.actual.png").rgba, actual.rgba);
  EXPECT_NE(std::string(r.message()).find("PERISKIN_UPDATE_GOLDENS"), std::string::npos);
}

TEST_F(ScreenshotCheck, MissingGoldenFailsAndSizeMismatchIsNamed) {
  testing::TempDir dir;
  EXPECT_FALSE(testing::matches_golden_file(checker(8, 8, 0), dir / "absent.png", {}));
  write_png(dir / "small.png", checker(8, 8, 0));
  const auto r = testing::matches_golden_file(checker(9, 8, 0), dir / "small.png", {});
  EXPECT_FALSE(r);
  EXPECT_NE(std::string(r.message()).find("9x8"), std::string::npos) << r.message();
}

TEST_F(ScreenshotCheck, UpdateGoldensRewritesDeliberately) {
  testing::TempDir dir;
  write_png(dir / "old.png", checker(8, 8, 0));
  setenv("PERISKIN_UPDATE_GOLDENS", "1", 1);
  const auto r = testing::matches_golden_file(checker(8, 8, 3), dir / "old.png", {});
  unsetenv("PERISKIN_UPDATE_GOLDENS");
  EXPECT_TRUE(r);
  EXPECT_EQ(read_png(dir / "old.png").rgba, checker(8, 8, 3).rgba);
  EXPECT_TRUE(testing::matches_golden_file(checker(8, 8, 3), dir / "old.png", {}));
}

}  // namespace
}  // namespace periskin
