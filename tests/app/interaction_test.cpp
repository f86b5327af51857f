// The shortcuts and mouse gestures of the 3D view, driven through ImGui's IO as the
// GLFW backend would (no window, no GL): each key does what the F1 list says.
#include "app/ui/interaction.h"

#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

#include <string>

#include "app/ui/user_actions.h"
#include "app_test_support.h"

namespace periskin::app {
namespace {

constexpr const char* kScene = R"(
[scene]
name = "interaction"
[skin]
selected = ["l_forearm:291"]
[camera]
preset = "left_arm"
)";

class InteractionTest : public ::testing::Test {
 protected:
  void press(int key, bool ctrl = false, bool shift = false) {
    frames_.press(
        key, [&] { handle_interaction(state_, 1280, 720, 0.0); }, ctrl, shift);
  }
  void frame() {
    frames_.frame([&] { handle_interaction(state_, 1280, 720, 0.0); });
  }
  // The pointer over the pixel where `p` appears.
  void point_at(const Vec3& p) {
    const Mat4 vp = state_.camera.projection(1280.0 / 720.0) * state_.camera.view();
    const Eigen::Vector4d c = vp * Eigen::Vector4d(p.x(), p.y(), p.z(), 1.0);
    ImGui::GetIO().MousePos = ImVec2(static_cast<float>((c.x() / c.w() * 0.5 + 0.5) * 1280),
                                     static_cast<float>((0.5 - c.y() / c.w() * 0.5) * 720));
  }
  Vec3 taxel_291() const {
    const TaxelRef t{SkinPartId::LeftForearm, 291};
    return state_.world->taxel_position(*state_.world->skin().find(t.part),
                                        *state_.world->find_taxel(t));
  }

  AppState state_ = testing::app_state(kScene);
  testing::ImGuiFrames frames_;
};

TEST_F(InteractionTest, SpacePausesAndRunsAgain) {
  ASSERT_FALSE(state_.stepper.paused());
  press(GLFW_KEY_SPACE);
  EXPECT_TRUE(state_.stepper.paused());
  // The status bar says "paused" itself: the message says how to go on, not "paused" again.
  EXPECT_EQ(state_.ui.status, "Space runs, Right arrow steps 1 ms");
  press(GLFW_KEY_SPACE);
  EXPECT_FALSE(state_.stepper.paused());
  EXPECT_EQ(state_.ui.status, "running at 1x");
}

TEST_F(InteractionTest, RightArrowStepsOneTickAndShiftFifty) {
  state_.stepper.set_paused(true);
  press(GLFW_KEY_RIGHT);
  EXPECT_EQ(state_.stepper.advance(*state_.world, 0.016), 1);
  press(GLFW_KEY_RIGHT, false, true);
  EXPECT_EQ(state_.stepper.advance(*state_.world, 0.016), 50);
  EXPECT_NEAR(state_.world->time(), 0.051, 1e-9);
}

TEST_F(InteractionTest, PlusAndMinusChangeTheSpeedWithinItsRange) {
  press(GLFW_KEY_EQUAL);
  EXPECT_DOUBLE_EQ(state_.stepper.speed(), 2.0);
  press(GLFW_KEY_KP_ADD);
  EXPECT_DOUBLE_EQ(state_.stepper.speed(), 5.0);
  for (int i = 0; i < 10; ++i) press(GLFW_KEY_MINUS);
  EXPECT_DOUBLE_EQ(state_.stepper.speed(), RealtimeStepper::kMinSpeed);
}

TEST_F(InteractionTest, DeleteAndBackspaceRemoveEveryObject) {
  ObjectSpec o;
  o.pose = Iso3(Eigen::Translation3d(0.5, 0, 0.3));
  ASSERT_TRUE(state_.world->add_object(o).added());
  ASSERT_TRUE(state_.world->add_object(o).added());
  press(GLFW_KEY_DELETE);
  EXPECT_TRUE(state_.world->objects().empty());
  ASSERT_TRUE(state_.world->add_object(o).added());
  press(GLFW_KEY_BACKSPACE);
  EXPECT_TRUE(state_.world->objects().empty());
}

TEST_F(InteractionTest, PPinsAndUnpinsTheInspectedTaxel) {
  const TaxelRef t{SkinPartId::LeftForearm, 291};
  press(GLFW_KEY_P);
  ASSERT_EQ(state_.world->probes().size(), 1u);
  EXPECT_EQ(state_.world->probes().taxels()[0], t);
  press(GLFW_KEY_P);
  EXPECT_EQ(state_.world->probes().size(), 0u);
}

TEST_F(InteractionTest, LTogglesLearning) {
  press(GLFW_KEY_L);
  EXPECT_FALSE(state_.world->learning());
  press(GLFW_KEY_L);
  EXPECT_TRUE(state_.world->learning());
}

TEST_F(InteractionTest, AApproachesTheInspectedTaxelAndSStartsAndStopsAShower) {
  press(GLFW_KEY_A);
  EXPECT_EQ(state_.world->objects().size(), 1u);
  EXPECT_EQ(state_.world->counters().approaches, 1u);
  press(GLFW_KEY_S);
  EXPECT_TRUE(state_.world->shower().active);
  EXPECT_EQ(state_.world->shower().part, SkinPartId::LeftForearm);
  press(GLFW_KEY_S);
  EXPECT_FALSE(state_.world->shower().active);
}

TEST_F(InteractionTest, FunctionKeysTogglePanels) {
  ASSERT_FALSE(state_.ui.inspector_panel);
  press(GLFW_KEY_F4);
  EXPECT_TRUE(state_.ui.inspector_panel);
  press(GLFW_KEY_F5);
  EXPECT_TRUE(state_.ui.plots_panel);
  press(GLFW_KEY_F4);
  EXPECT_FALSE(state_.ui.inspector_panel);
  press(GLFW_KEY_F1);
  EXPECT_TRUE(state_.ui.help);
  ASSERT_FALSE(state_.ui.controller_panel);
  press(GLFW_KEY_F10);
  EXPECT_TRUE(state_.ui.controller_panel);
  press(GLFW_KEY_F10);
  EXPECT_FALSE(state_.ui.controller_panel);
  ASSERT_FALSE(state_.ui.connect_panel);
  press(GLFW_KEY_K, /*ctrl=*/true);
  EXPECT_TRUE(state_.ui.connect_panel);
  press(GLFW_KEY_K);  // K alone is no shortcut
  EXPECT_TRUE(state_.ui.connect_panel);
  press(GLFW_KEY_K, /*ctrl=*/true);
  EXPECT_FALSE(state_.ui.connect_panel);
}

TEST_F(InteractionTest, MCyclesTheControllerModeOffAvoidReach) {
  ASSERT_EQ(state_.world->controller().mode(), ControlMode::Off);
  press(GLFW_KEY_M);
  EXPECT_EQ(state_.world->controller().mode(), ControlMode::Avoid);
  press(GLFW_KEY_M);
  EXPECT_EQ(state_.world->controller().mode(), ControlMode::Reach);
  press(GLFW_KEY_M);
  EXPECT_EQ(state_.world->controller().mode(), ControlMode::Off);
  press(GLFW_KEY_M, /*ctrl=*/true);  // Ctrl+M is no shortcut
  EXPECT_EQ(state_.world->controller().mode(), ControlMode::Off);
}

TEST_F(InteractionTest, TThrowsFromTheCameraAtTheTaxelUnderThePointer) {
  const Vec3 target = taxel_291();
  point_at(target);
  frame();  // the pointer is over the view (no window wants it)
  press(GLFW_KEY_T);
  ASSERT_EQ(state_.world->objects().size(), 1u);
  EXPECT_EQ(state_.world->counters().throws, 1u);
  const ObjectState o = state_.world->objects().front();
  // Launched from between the eye and the taxel, flying toward the taxel.
  const Vec3 eye = state_.camera.eye();
  EXPECT_LT((o.pose.translation() - eye).norm(), (target - eye).norm());
  EXPECT_GT(o.linear_velocity.dot(target - o.pose.translation()), 0.0);
}

TEST_F(InteractionTest, NoThrowWhileThePointerIsOutsideTheWindow) {
  ImGui::GetIO().MousePos = ImVec2(-FLT_MAX, -FLT_MAX);
  press(GLFW_KEY_T);
  EXPECT_TRUE(state_.world->objects().empty());
}

TEST_F(InteractionTest, CtrlLeftDragMovesAnObjectOnThePlaneFacingTheCamera) {
  ObjectSpec o;
  o.size = 0.03;
  o.gravity = false;
  const Vec3 start = taxel_291() + Vec3(0, 0, 0.12);
  o.pose = Iso3(Eigen::Translation3d(start));
  const int id = state_.world->add_object(o).id;
  ASSERT_GE(id, 0);
  ImGuiIO& io = ImGui::GetIO();
  point_at(start);
  frame();
  io.KeyCtrl = true;
  io.MouseDown[0] = true;
  frame();  // grabbed
  ASSERT_TRUE(state_.ui.drag.has_value());
  EXPECT_EQ(state_.world->dragged_object(), id);
  const Camera camera_before = state_.camera;
  io.MousePos.x += 60;  // drag to the right on screen
  frame();
  state_.world->step_for(0.5);
  frame();
  EXPECT_EQ(state_.camera.azimuth, camera_before.azimuth);  // the camera did not turn
  const Vec3 moved = state_.world->object(id)->pose.translation();
  EXPECT_GT((moved - start).norm(), 0.02);
  // It stays on the plane through its start point that faces the camera.
  const Vec3 n = (state_.camera.eye() - start).normalized();
  EXPECT_NEAR((moved - start).dot(n), 0.0, 0.01);
  io.MouseDown[0] = false;
  frame();
  EXPECT_FALSE(state_.ui.drag.has_value());
  EXPECT_FALSE(state_.world->dragged_object().has_value());
  io.KeyCtrl = false;
}

TEST_F(InteractionTest, TheHelpListsEveryShortcutKey) {
  std::string all;
  for (const Shortcut& s : shortcuts()) all += std::string(s.keys) + "\n";
  const char* const keys[] = {"Space",
                              "Right arrow",
                              "+  -",
                              "T, Ctrl+Right click",
                              "Ctrl+Left drag",
                              "Delete",
                              "P",
                              "A",
                              "S",
                              "L",
                              "M",
                              "F1",
                              "F2 ... F10",
                              "Ctrl+K",
                              "Tab",
                              "Ctrl+P",
                              "Ctrl+A",
                              "H",
                              "F",
                              "Esc",
                              "Ctrl+Q"};
  for (const char* key : keys) EXPECT_NE(all.find(key), std::string::npos) << key;
}

}  // namespace
}  // namespace periskin::app
