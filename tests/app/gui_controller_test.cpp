// The GUI of the avoidance / reaching controller without GL: the Controller
// panel's actions (one threshold for the peripersonal space and the controller, live
// parameters, bad values refused), the panel drawn in every mode, and what the 3D view
// gets from the controller: the arrow at P along -N (avoid) or +N (reach) and the
// voting taxels outlined in their own colour. The scene is the project's own
// scenes/gui-avoidance.toml (the avoidance demo of the left forearm).
#include <gtest/gtest.h>
#include <imgui_internal.h>  // FindWindowByName

#include <algorithm>

#include "app/ui/panels.h"
#include "app/ui/user_actions.h"
#include "app_test_support.h"
#include "core/resources.h"
#include "sim/view_builder.h"

namespace periskin::app {
namespace {

AppState avoidance_scene() {
  return AppState::load(resource_file("scenes", "gui-avoidance.toml"));
}

// The first approach's cube is in the receptive fields 1.5 s in: the forearm moves away.
AppState moving_avoidance() {
  AppState s = avoidance_scene();
  s.world->step_for(1.5);
  return s;
}

int voter_rings(const SceneView& v) {
  return static_cast<int>(std::count_if(v.taxels.begin(), v.taxels.end(), [](const ViewTaxel& t) {
    return t.highlighted && t.ring_color.isApprox(voter_ring_colour());
  }));
}

// ---- actions
// -------------------------------------------------------------------------------------
TEST(GuiControllerTest, OneThresholdForThePeripersonalSpaceAndTheController) {
  AppState s = testing::app_state("[scene]\nname = \"t\"\n");
  set_threshold(s, 0.25, 0.0);
  EXPECT_DOUBLE_EQ(s.world->pps().params().threshold, 0.25);
  EXPECT_DOUBLE_EQ(s.ui.parameters.edited.threshold, 0.25);
  // A change of bins awaiting confirmation stays pending, with the new threshold.
  s.ui.parameters.edited.d_bins = 8;
  s.ui.parameters.layout_pending = true;
  set_threshold(s, 0.6, 0.0);
  EXPECT_TRUE(s.ui.parameters.layout_pending);
  EXPECT_EQ(s.ui.parameters.edited.d_bins, 8);
  EXPECT_DOUBLE_EQ(s.ui.parameters.edited.threshold, 0.6);
  EXPECT_EQ(s.world->pps().params().d_bins, 20);
}

TEST(GuiControllerTest, ParametersApplyLiveAndTheThresholdStaysThePeripersonalSpaces) {
  AppState s = testing::app_state("[scene]\nname = \"t\"\n");
  AvoidReachParams p = s.world->controller().params();
  p.speed = 0.05;
  p.use_torso = !p.use_torso;
  p.weighting = VoteWeighting::Paper;
  ASSERT_EQ(p.orientation, ControlOrientation::Hold);  // the default, the Cartesian controller's
  p.orientation = ControlOrientation::Free;
  p.hold_time = 0.7;
  p.return_delay = 0.2;
  p.return_time = 2.5;
  p.max_distance = 0.12;
  apply_control_params(s, p, 0.0);
  const AvoidReachParams& got = s.world->controller().params();
  EXPECT_DOUBLE_EQ(got.speed, 0.05);
  EXPECT_EQ(got.use_torso, p.use_torso);
  EXPECT_EQ(got.weighting, VoteWeighting::Paper);
  EXPECT_EQ(got.orientation, ControlOrientation::Free);
  EXPECT_DOUBLE_EQ(got.hold_time, 0.7);
  EXPECT_DOUBLE_EQ(got.return_delay, 0.2);
  EXPECT_DOUBLE_EQ(got.return_time, 2.5);
  EXPECT_DOUBLE_EQ(got.max_distance, 0.12);

  GazeParams g = s.world->gaze().params();
  g.enabled = false;
  g.reach_radius = 0.9;
  apply_gaze_params(s, g, 0.0);
  EXPECT_FALSE(s.world->gaze().params().enabled);
  EXPECT_DOUBLE_EQ(s.world->gaze().params().reach_radius, 0.9);
}

TEST(GuiControllerTest, ABadValueIsReportedAndTheWorldKeepsItsParameters) {
  AppState s = testing::app_state("[scene]\nname = \"t\"\n");
  const double speed = s.world->controller().params().speed;
  AvoidReachParams p = s.world->controller().params();
  p.speed = -1;
  apply_control_params(s, p, 0.0);
  EXPECT_DOUBLE_EQ(s.world->controller().params().speed, speed);
  EXPECT_NE(s.ui.status.find("control.speed"), std::string::npos) << s.ui.status;

  GazeParams g = s.world->gaze().params();
  g.reach_radius = 0;
  apply_gaze_params(s, g, 1.0);
  EXPECT_DOUBLE_EQ(s.world->gaze().params().reach_radius, GazeParams{}.reach_radius);
  EXPECT_NE(s.ui.status.find("reach_radius"), std::string::npos) << s.ui.status;
}

TEST(GuiControllerTest, ModesAreSetAndReported) {
  AppState s = testing::app_state("[scene]\nname = \"t\"\n");
  set_control_mode(s, ControlMode::Reach, 0.0);
  EXPECT_EQ(s.world->controller().mode(), ControlMode::Reach);
  EXPECT_NE(s.ui.status.find("reach"), std::string::npos);
  cycle_control_mode(s, 0.0);
  EXPECT_EQ(s.world->controller().mode(), ControlMode::Off);
  cycle_control_mode(s, 0.0);
  EXPECT_EQ(s.world->controller().mode(), ControlMode::Avoid);
}

// ---- the panel ----------------------------------------------------------------------------------
TEST(GuiControllerTest, ThePanelDrawsInEveryModeAndTheOutcomeCountersCanStartAfresh) {
  testing::ImGuiFrames frames;
  AppState s = avoidance_scene();
  s.ui.controller_panel = true;
  s.world->step_for(4.0);  // the first approach has ended, kept clear
  ASSERT_EQ(s.world->approach_outcomes().size(), 1u);
  for (ControlMode m : {ControlMode::Avoid, ControlMode::Reach, ControlMode::Off}) {
    s.world->set_control_mode(m);
    for (int i = 0; i < 2; ++i) frames.frame([&] { draw_panels(s, 0.0); });
    EXPECT_NE(ImGui::FindWindowByName("Controller"), nullptr);
  }
  // The counters start from the first outcome, and never past the last one.
  EXPECT_EQ(s.ui.controller.outcomes_from, 0u);
  s.ui.controller.outcomes_from = 99;
  frames.frame([&] { draw_panels(s, 0.0); });
  EXPECT_EQ(s.ui.controller.outcomes_from, s.world->approach_outcomes().size());
  s.ui.controller_panel = false;
  frames.frame([&] { draw_panels(s, 0.0); });
  EXPECT_FALSE(ImGui::FindWindowByName("Controller")->Active);
}

TEST(GuiControllerTest, TheViewPanelListsTheControllerWithTheOtherPanels) {
  testing::ImGuiFrames frames;
  AppState s = testing::app_state("[scene]\nname = \"t\"\n[view]\npanels = [\"view\"]\n");
  ASSERT_FALSE(s.ui.controller_panel);
  for (int i = 0; i < 2; ++i) frames.frame([&] { draw_panels(s, 0.0); });
  EXPECT_EQ(ImGui::FindWindowByName("Controller"), nullptr);
  s.ui.controller_panel = true;
  for (int i = 0; i < 2; ++i) frames.frame([&] { draw_panels(s, 0.0); });
  ASSERT_NE(ImGui::FindWindowByName("Controller"), nullptr);
  EXPECT_TRUE(ImGui::FindWindowByName("Controller")->Active);
}

// ---- the 3D view
// ----------------------------------------------------------------------------------
TEST(GuiControllerTest, AvoidingTheArrowEndsAtPAlongMinusNAndTheVotersAreOutlined) {
  AppState s = moving_avoidance();
  const AvoidReachStatus& st = s.world->controller().status();
  ASSERT_EQ(st.phase, ControlPhase::Moving);
  ASSERT_GE(st.voters, 3);
  const SceneView v = build_scene_view(*s.world, s.view);
  ASSERT_EQ(v.arrows.size(), 1u);
  const ViewArrow& a = v.arrows[0];
  const Vec3 n = st.normal.normalized();
  const Vec3 along = (a.to - a.from).cast<double>();
  EXPECT_NEAR(along.norm(), s.view.control_arrow_length, 1e-5);
  EXPECT_GT(along.normalized().dot(-n), 0.9999);             // the commanded direction, -N
  EXPECT_LT((a.to.cast<double>() - st.point).norm(), 1e-5);  // its head at P, outside the limb
  EXPECT_TRUE(a.color.head<3>().isApprox(control_arrow_colour(ControlMode::Avoid).head<3>()));
  EXPECT_FLOAT_EQ(a.color.w(), 1.0f);  // moving: a velocity is commanded

  // Exactly the voters are outlined, each one a taxel of the active part.
  EXPECT_EQ(voter_rings(v), st.voters);
  const SkinPart& part = s.world->skin().parts()[static_cast<std::size_t>(st.active_part)];
  for (int id : st.voting_ids) {
    const Taxel* t = s.world->find_taxel({part.id, id});
    ASSERT_NE(t, nullptr) << id;
    const Vec3f p = s.world->taxel_position(part, *t).cast<float>();
    const auto it = std::find_if(v.taxels.begin(), v.taxels.end(), [&](const ViewTaxel& vt) {
      return (vt.position - p).norm() < 1e-6f;
    });
    ASSERT_NE(it, v.taxels.end()) << id;
    EXPECT_TRUE(it->highlighted);
    EXPECT_TRUE(it->ring_color.isApprox(voter_ring_colour()));
  }

  // A selected voter keeps the selection's ring.
  s.view.selected = {TaxelRef{part.id, st.voting_ids.front()}};
  const SceneView selected = build_scene_view(*s.world, s.view);
  EXPECT_EQ(voter_rings(selected), st.voters - 1);
  int yellow = 0;
  for (const ViewTaxel& t : selected.taxels)
    yellow += t.highlighted && t.ring_color.isApprox(selection_ring_colour());
  EXPECT_EQ(yellow, 1);

  // The view's switch hides both.
  s.view.show_control = false;
  const SceneView hidden = build_scene_view(*s.world, s.view);
  EXPECT_TRUE(hidden.arrows.empty());
  EXPECT_EQ(voter_rings(hidden), 0);
}

TEST(GuiControllerTest, ReachingTheArrowLeavesPAlongPlusN) {
  AppState s = moving_avoidance();
  s.world->set_control_mode(ControlMode::Reach);
  s.world->step();
  const AvoidReachStatus& st = s.world->controller().status();
  ASSERT_EQ(st.mode, ControlMode::Reach);
  ASSERT_GT(st.voters, 0);
  const SceneView v = build_scene_view(*s.world, s.view);
  ASSERT_EQ(v.arrows.size(), 1u);
  const ViewArrow& a = v.arrows[0];
  EXPECT_LT((a.from.cast<double>() - st.point).norm(), 1e-5);
  EXPECT_GT((a.to - a.from).cast<double>().normalized().dot(st.normal.normalized()), 0.9999);
  EXPECT_TRUE(a.color.head<3>().isApprox(control_arrow_colour(ControlMode::Reach).head<3>()));
  EXPECT_EQ(voter_rings(v), st.voters);
}

TEST(GuiControllerTest, NothingIsDrawnWhileTheControllerIsOffOrIdle) {
  AppState s = moving_avoidance();
  s.world->set_control_mode(ControlMode::Off);
  const SceneView off = build_scene_view(*s.world, s.view);
  EXPECT_TRUE(off.arrows.empty());
  EXPECT_EQ(voter_rings(off), 0);
  // Avoiding before anything came near: idle, no vote, nothing to draw.
  AppState idle = avoidance_scene();
  idle.world->step_for(0.2);
  ASSERT_EQ(idle.world->controller().status().phase, ControlPhase::Idle);
  const SceneView v = build_scene_view(*idle.world, idle.view);
  EXPECT_TRUE(v.arrows.empty());
  EXPECT_EQ(voter_rings(v), 0);
}

}  // namespace
}  // namespace periskin::app
