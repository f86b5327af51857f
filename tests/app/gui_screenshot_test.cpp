// Screenshot tests of the GUI after a scripted run: a scene is
// loaded, the World is stepped a fixed number of simulated seconds headless
// (deterministic for the scene and seed), and the window's panels are rendered
// through app::HeadlessRenderer and compared with goldens in screenshots/gui_*.png.
//
//   gui_learning     the inspector (f(D) bars, smoothed curve, threshold, counts,
//                    object markers) and the live plots (D and activation of two
//                    pinned taxels, touches shaded) during a shower on the left forearm
//   gui_learning_2d  the same with the D x TTC representation: the inspector's heat map
//   gui_controls     Simulation, Objects and Parameters panels with a shower under way
//   gui_learning_fast  gui_learning at the fast quality level
//   gui_avoidance    the Controller panel while the left forearm avoids a cube:
//                    the arrow from P along -N and the voting taxels outlined in 3D
//   gui_connect_replay  the Connect panel on a replayed skin-events log: play / seek /
//                    speed, the contact threshold, the replayed port; the torso lit
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <ostream>

#include "app/ui/app_state.h"
#include "app/ui/headless.h"
#include "app/ui/user_actions.h"
#include "core/resources.h"
#include "render/screenshot_check.h"
#include "net/dumper_log.h"
#include "sim/view_builder.h"
#include "support/test_support.h"

namespace periskin {
namespace {

struct GuiCase {
  const char* name;   // golden: screenshots/<name>.png
  const char* scene;  // in scenes/
  double seconds;     // simulated before the picture
  ImageTolerance tolerance;
  app::QualityChoice quality = app::QualityChoice::High;
};

// llvmpipe renders are deterministic on one machine; as in screenshot_test.cpp the
// tolerance absorbs other CPUs and Mesa builds: no channel off by more than 64, at
// most 0.5% of the pixels (UI text is sharp) off by more than 8.
const GuiCase kCases[] = {
    {"gui_learning", "gui-learning.toml", 35.0, {64, 0.005, 8}},
    {"gui_learning_2d", "gui-learning-2d.toml", 35.0, {64, 0.005, 8}},
    {"gui_controls", "gui-controls.toml", 6.0, {64, 0.005, 8}},
    // The fast level on the learning scene (plots, inspector, the shower's object in flight).
    {"gui_learning_fast", "gui-learning.toml", 35.0, {64, 0.005, 8}, app::QualityChoice::Fast},
};

// One EGL context and ImGui context for the whole program.
app::HeadlessRenderer& renderer() {
  static std::unique_ptr<app::HeadlessRenderer> r = std::make_unique<app::HeadlessRenderer>(true);
  return *r;
}

// gtest prints the case by its golden's name, not as raw bytes.
void PrintTo(const GuiCase& c, std::ostream* os) { *os << c.name; }

class GuiScreenshotGLTest : public ::testing::TestWithParam<GuiCase> {};

TEST_P(GuiScreenshotGLTest, MatchesGoldenAfterAScriptedRun) {
  const GuiCase& c = GetParam();
  app::AppState state = app::AppState::load(resource_file("scenes", c.scene));
  ASSERT_EQ(state.autosave, nullptr);  // headless runs never touch autosaves
  state.world->step_for(c.seconds);
  state.ui.quality.reset(c.quality, false);
  const Image image = renderer().render(state, 1280, 720);
  EXPECT_TRUE(testing::matches_golden(image, std::string(c.name) + ".png", c.tolerance));
}

INSTANTIATE_TEST_SUITE_P(Gui, GuiScreenshotGLTest, ::testing::ValuesIn(kCases),
                         [](const auto& param_info) { return std::string(param_info.param.name); });

// The scripted run is what makes the picture: the shower learned something, the
// pinned taxels recorded, and two runs give the same pixels.
TEST(GuiScreenshotDeterminismGLTest, SameRunSamePixels) {
  auto run = [] {
    app::AppState s = app::AppState::load(resource_file("scenes", "gui-learning.toml"));
    s.world->step_for(8.0);
    return s;
  };
  app::AppState a = run(), b = run();
  EXPECT_GT(a.world->counters().approaches, 0u);
  ASSERT_EQ(a.world->probes().size(), 2u);
  EXPECT_GT(a.world->probes().samples(0).size(), 100u);
  const Image ia = renderer().render(a, 640, 400);
  const Image ib = renderer().render(b, 640, 400);
  EXPECT_EQ(ia.rgba, ib.rgba);
}

// The Controller panel on the avoidance demo, 15.9 s in (D is measured to the cube's
// faces, so it is seen nearer later than its bounding sphere was): two approaches have
// ended (kept clear), the cube of the third has entered the receptive fields, ten taxels
// vote and the forearm moves away at 10 cm/s. The picture must show what the status says: the panel
// open, the arrow (from P along -N) and the voters outlined.
TEST(GuiControllerScreenshotGLTest, AvoidanceWhileTheArmMoves) {
  app::AppState state = app::AppState::load(resource_file("scenes", "gui-avoidance.toml"));
  state.ui.controller_panel = true;  // F10
  state.world->step_for(15.9);
  const AvoidReachStatus& st = state.world->controller().status();
  ASSERT_EQ(st.mode, ControlMode::Avoid);
  ASSERT_EQ(st.phase, ControlPhase::Moving);
  ASSERT_GE(st.voters, 3);
  EXPECT_GT(st.cartesian_velocity.norm(), 0.05);
  const SceneView view = build_scene_view(*state.world, state.view);
  ASSERT_EQ(view.arrows.size(), 1u);
  int voter_rings = 0;
  for (const ViewTaxel& t : view.taxels)
    voter_rings += t.highlighted && t.ring_color.isApprox(voter_ring_colour());
  EXPECT_EQ(voter_rings, st.voters);
  const Image image = renderer().render(state, 1280, 720);
  // As the other GUI goldens: no channel off by more than 64, at most 0.5% of the pixels
  // off by more than 8.
  EXPECT_TRUE(testing::matches_golden(image, "gui_avoidance.png", {64, 0.005, 8}));
}

// The Connect panel on a skinManager log the test writes (40 torso taxels touched from 0.2 s
// to 0.8 s), 0.5 s into the replay: the panel shows the log's position, the contact
// threshold and the replayed port; the status bar says it is a replay; the torso is lit.
TEST(GuiConnectScreenshotGLTest, TheConnectPanelOnAReplayedLog) {
  app::AppState state = app::AppState::load(resource_file("scenes", "default.toml"));
  testing::TempDir dir;
  const std::size_t torso = *state.world->part_index(SkinPartId::Torso);
  const SkinPart& part = state.world->skin().parts()[torso];
  // The 40 taxels most to the front (the root frame's -x), where the camera sees them.
  std::vector<std::pair<double, int>> front;
  for (const Taxel& t : part.taxels) front.push_back({state.world->taxel_position(part, t).x(), t.slot});
  std::sort(front.begin(), front.end());
  std::string taxels;
  for (std::size_t k = 0; k < 40; ++k) taxels += " " + std::to_string(front[k].second);
  {
    net::DumperLogWriter w(dir / "torso-touch", "/skinManager/skin_events:o", 10.0);
    w.write(1, 10.0, {});
    w.write(2, 10.2, net::parse_text("((1 7 2 7) (0 0 0) (0 0 0) (0 0 0) (0 0 0) (1 0 0) (" + taxels + ") 200.0)"));
    w.write(3, 10.8, {});
  }
  state.ui.connect_panel = true;
  app::replay_log(state, dir / "torso-touch", 1.0);
  state.world->step_for(0.5);
  int lit = 0;
  for (double p : state.world->skin_state()[torso].pressure) lit += p > 0;
  ASSERT_EQ(lit, 40);
  ASSERT_EQ(state.robot->feed().summary(), "replay torso-touch  0.5 / 0.8 s");
  const Image image = renderer().render(state, 1280, 720);
  EXPECT_TRUE(testing::matches_golden(image, "gui_connect_replay.png", {64, 0.005, 8}));
}

}  // namespace
}  // namespace periskin
