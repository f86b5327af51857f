// Screenshot tests of whole scenes, declared as data (scene, camera, size, UI,
// tolerance) and rendered headless exactly like `periskin render`.
#include <gtest/gtest.h>

#include <memory>
#include <ostream>

#include "app/ui/app_state.h"
#include "app/ui/headless.h"
#include "core/resources.h"
#include "render/screenshot_check.h"

namespace periskin {
namespace {

struct ScreenshotCase {
  const char* name;    // golden: screenshots/<name>.png
  const char* scene;   // in scenes/
  const char* camera;  // "" = the scene's
  int width, height;
  bool ui;
  ImageTolerance tolerance;
  app::QualityChoice quality = app::QualityChoice::High;
};

// Renders on Mesa llvmpipe are deterministic on one machine; the tolerances
// absorb rasteriser differences between CPUs/Mesa builds (anti-aliased edges,
// font hinting): no channel may differ by more than 64, and at most 1% (0.5%
// with UI text, which is sharper) of the pixels may differ by more than 8.
const ScreenshotCase kCases[] = {
    {"default_ui", "default.toml", "", 1280, 720, true, {64, 0.005, 8}},
    {"default_front", "default.toml", "front", 800, 600, false, {64, 0.01, 8}},
    {"skin_closeup_ui", "skin-closeup.toml", "", 1280, 720, true, {64, 0.005, 8}},
    {"skin_closeup_torso", "skin-closeup.toml", "torso", 640, 480, false, {64, 0.01, 8}},
    // The fast level, as `periskin render --quality fast` and a window on llvmpipe draw it:
    // opaque panels, no 3D under them.
    {"default_ui_fast",
     "default.toml",
     "",
     1280,
     720,
     true,
     {64, 0.005, 8},
     app::QualityChoice::Fast},
    {"skin_closeup_ui_fast",
     "skin-closeup.toml",
     "",
     1280,
     720,
     true,
     {64, 0.005, 8},
     app::QualityChoice::Fast},
};

// gtest prints the case by its golden's name, not as raw bytes.
void PrintTo(const ScreenshotCase& c, std::ostream* os) { *os << c.name; }

class ScreenshotGLTest : public ::testing::TestWithParam<ScreenshotCase> {};

TEST_P(ScreenshotGLTest, MatchesGolden) {
  const ScreenshotCase& c = GetParam();
  app::AppState state = app::AppState::load(resource_file("scenes", c.scene));
  if (*c.camera) state.set_camera_preset(c.camera);
  // A fresh renderer (and ImGui context) per case, as `periskin render` has: no panel
  // state carries over from one scene to the next.
  app::HeadlessRenderer renderer(c.ui);
  state.ui.quality.reset(c.quality, false);
  const Image image = renderer.render(state, c.width, c.height);
  EXPECT_TRUE(testing::matches_golden(image, std::string(c.name) + ".png", c.tolerance));
}

INSTANTIATE_TEST_SUITE_P(Scenes, ScreenshotGLTest, ::testing::ValuesIn(kCases),
                         [](const auto& param_info) { return std::string(param_info.param.name); });

// The same scene and seed give the same pixels.
TEST(ScreenshotDeterminismGLTest, SameSceneSamePixels) {
  app::HeadlessRenderer r(true);
  app::AppState a = app::AppState::load(resource_file("scenes", "skin-closeup.toml"));
  app::AppState b = app::AppState::load(resource_file("scenes", "skin-closeup.toml"));
  const Image ia = r.render(a, 640, 400);
  const Image ib = r.render(b, 640, 400);
  EXPECT_EQ(ia.rgba, ib.rgba);
}

}  // namespace
}  // namespace periskin
