// The first step of every lesson as the student first sees it (the Lesson panel, the
// step's panels and camera), and projector mode at 1920x1080, against goldens in
// screenshots/. Projector mode's smallest UI text is measured from ImGui's draw data:
// every glyph quad drawn, scaled back to the font size it was drawn at.
#include <gtest/gtest.h>
#include <imgui.h>

#include <cmath>
#include <map>
#include <memory>
#include <ostream>

#include "app/ui/app_state.h"
#include "app/ui/headless.h"
#include "app/ui/lesson_runner.h"
#include "app/ui/user_actions.h"
#include "core/resources.h"
#include "render/screenshot_check.h"
#include "sim/view_builder.h"

namespace periskin::app {
namespace {

HeadlessRenderer& renderer() {
  static std::unique_ptr<HeadlessRenderer> r = std::make_unique<HeadlessRenderer>(true);
  return *r;
}

AppState lesson_state(const std::string& file) {
  AppState s = AppState::from_scene(SceneDescription{});
  open_lesson(s, resource_file("scenes", "lessons") / file, 0);
  return s;
}

// As the other GUI goldens: no channel off by more than 64, at most 0.5% of the pixels
// off by more than 8.
constexpr ImageTolerance kTolerance{64, 0.005, 8};

class LessonFirstStepGLTest : public ::testing::TestWithParam<const char*> {};

TEST_P(LessonFirstStepGLTest, MatchesGolden) {
  AppState s = lesson_state(GetParam());
  const Image image = renderer().render(s, 1280, 720);
  std::string name = GetParam();
  name = "lesson_" + name.substr(0, name.size() - 5) + ".png";
  EXPECT_TRUE(testing::matches_golden(image, name, kTolerance));
}

INSTANTIATE_TEST_SUITE_P(Path, LessonFirstStepGLTest,
                         ::testing::Values("01-skin.toml", "02-receptive-fields.toml",
                                           "03-learning-from-contact.toml",
                                           "04-bins-and-smoothing.toml", "05-model-errors.toml",
                                           "06-margin-of-safety.toml", "07-magnet-reaching.toml"),
                         [](const auto& param_info) {
                           std::string n = param_info.param;
                           return "lesson_" + n.substr(0, 2);
                         });

// The smallest font size (px) of the text in the last frame's draw data.
float smallest_text_px() {
  const ImGuiIO& io = ImGui::GetIO();
  struct GlyphSize {
    float uv_height, font_size, glyph_height;
  };
  std::map<std::pair<int, int>, GlyphSize> glyphs;  // (U0, V0) in 1/65536 -> its font
  auto key = [](float u, float v) {
    return std::make_pair(static_cast<int>(std::lround(u * 65536)),
                          static_cast<int>(std::lround(v * 65536)));
  };
  for (const ImFont* f : io.Fonts->Fonts)
    for (const ImFontGlyph& g : f->Glyphs)
      if (g.Visible && g.Y1 - g.Y0 > 2)
        glyphs[key(g.U0, g.V0)] = {g.V1 - g.V0, f->FontSize, g.Y1 - g.Y0};
  float smallest = 1e9f;
  int quads = 0;
  const ImDrawData* dd = ImGui::GetDrawData();
  for (int l = 0; l < dd->CmdListsCount; ++l) {
    const ImDrawList* list = dd->CmdLists[l];
    const auto& v = list->VtxBuffer;
    for (int i = 0; i + 2 < v.Size; ++i) {
      const auto it = glyphs.find(key(v[i].uv.x, v[i].uv.y));
      if (it == glyphs.end()) continue;
      const GlyphSize& g = it->second;
      if (std::abs(v[i + 2].uv.y - v[i].uv.y - g.uv_height) > 1e-5f) continue;  // not its quad
      const float drawn = v[i + 2].pos.y - v[i].pos.y;
      smallest = std::min(smallest, g.font_size * drawn / g.glyph_height);
      ++quads;
    }
  }
  EXPECT_GT(quads, 200) << "the measurement found no text";
  return smallest;
}

TEST(ProjectorGLTest, SmallestUiTextIsAtLeastTwentyPixelsAt1920x1080) {
  AppState s = lesson_state("03-learning-from-contact.toml");
  s.ui.inspector_panel = s.ui.objects_panel = s.ui.simulation_panel = true;
  renderer().render(s, 1920, 1080);
  EXPECT_LT(smallest_text_px(), 16.0f);  // the normal UI: 15 px, so the measure can fail
  s.ui.projector = true;
  renderer().render(s, 1920, 1080);
  EXPECT_GE(smallest_text_px(), 20.0f);
}

// Projector mode on the lessons a class sees most: the skin, and learning under way
// (the touched taxels outlined in white, the active ones bright green).
TEST(ProjectorGLTest, MatchesGoldensAt1920x1080) {
  AppState a = lesson_state("01-skin.toml");
  a.ui.projector = true;
  EXPECT_TRUE(testing::matches_golden(renderer().render(a, 1920, 1080), "projector_skin.png",
                                      kTolerance));
  AppState b = lesson_state("03-learning-from-contact.toml");
  b.ui.projector = true;
  b.ui.plots_panel = true;
  b.world->probes().add(*b.inspected());
  approach(b, 0);
  // Until the ball presses the skin: activations and a touch in the same picture.
  for (int i = 0; i < 2000 && b.world->counters().contacts == 0; ++i) b.world->step_for(0.005);
  ASSERT_GT(b.world->counters().contacts, 0u);
  b.world->step_for(0.05);
  const SceneView view = build_scene_view(*b.world, [&] {
    ViewOptions o = b.view;
    o.high_contrast = true;
    return o;
  }());
  int outlined = 0;
  for (const ViewTaxel& t : view.taxels) outlined += t.ring_color.isApprox(touch_ring_colour());
  EXPECT_GT(outlined, 0) << "touched taxels carry the white outline";
  EXPECT_TRUE(testing::matches_golden(renderer().render(b, 1920, 1080),
                                      "projector_learning.png", kTolerance));
}

}  // namespace
}  // namespace periskin::app
