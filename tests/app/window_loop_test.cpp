// The window loop in a real GLFW window (run under Xvfb): keys go through the very
// callbacks GLFW calls, and a press with its release between two frames (a tap
// shorter than a frame, as on a slow software-GL window) takes effect exactly once;
// while nothing changes, nothing is drawn.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <gtest/gtest.h>
#include <imgui.h>

#include <cstdlib>
#include <string>

#include "app/ui/app_state.h"
#include "app/ui/imgui_setup.h"
#include "app/ui/window_loop.h"
#include "core/resources.h"

namespace periskin::app {
namespace {

bool have_display() {
  const char* d = std::getenv("DISPLAY");
  return d && *d;
}

class WindowLoopGLTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!have_display()) GTEST_SKIP() << "no display (run under xvfb-run)";
    state_ = std::make_unique<AppState>(AppState::load(resource_file("scenes", "default.toml")));
    window_ = std::make_unique<Window>(640, 400, "periskin window loop test", 0);
    window_->make_current();
    imgui_ = create_imgui_context();
  }
  // Scripted: every iteration draws a frame (no rest), as `periskin --frames` runs.
  void start(bool scripted) {
    WindowLoopOptions options;
    options.quality = QualityChoice::Fast;
    options.scripted = scripted;
    loop_ = std::make_unique<WindowLoop>(*state_, *window_, options);
  }
  void TearDown() override {
    loop_.reset();
    if (imgui_) ImGui::DestroyContext(imgui_);
    window_.reset();
  }
  // What GLFW calls when a key goes down or up: the callback the loop installed.
  void key_event(int key, int action) {
    GLFWwindow* w = window_->handle();
    const GLFWkeyfun installed = glfwSetKeyCallback(w, nullptr);
    glfwSetKeyCallback(w, installed);
    ASSERT_NE(installed, nullptr);
    installed(w, key, glfwGetKeyScancode(key), action, 0);
  }
  void tap(int key) {
    key_event(key, GLFW_PRESS);
    key_event(key, GLFW_RELEASE);
  }
  void draw_frames(int n) {
    for (int i = 0; i < n; ++i) ASSERT_TRUE(loop_->iterate());
  }

  std::unique_ptr<AppState> state_;
  std::unique_ptr<Window> window_;
  ImGuiContext* imgui_ = nullptr;
  std::unique_ptr<WindowLoop> loop_;
};

TEST_F(WindowLoopGLTest, ATapBetweenTwoFramesTakesEffectOnce) {
  start(true);
  draw_frames(3);
  ASSERT_FALSE(state_->ui.help);
  ASSERT_TRUE(state_->ui.panels_visible);
  ASSERT_FALSE(state_->stepper.paused());
  // F1, Tab and Space tapped, each pressed and released before the next frame.
  tap(GLFW_KEY_F1);
  tap(GLFW_KEY_TAB);
  tap(GLFW_KEY_SPACE);
  draw_frames(6);  // the queue hands ImGui one change of each key per frame
  EXPECT_TRUE(state_->ui.help);
  EXPECT_FALSE(state_->ui.panels_visible);
  EXPECT_TRUE(state_->stepper.paused());
  EXPECT_EQ(loop_->key_presses().at(GLFW_KEY_F1), 1);
  EXPECT_EQ(loop_->key_presses().at(GLFW_KEY_TAB), 1);
  EXPECT_EQ(loop_->key_presses().at(GLFW_KEY_SPACE), 1);
  // Later frames do not repeat them.
  draw_frames(4);
  EXPECT_TRUE(state_->ui.help);
  EXPECT_FALSE(state_->ui.panels_visible);
  EXPECT_TRUE(state_->stepper.paused());
  // A second tap toggles back, once.
  tap(GLFW_KEY_F1);
  draw_frames(3);
  EXPECT_FALSE(state_->ui.help);
  EXPECT_EQ(loop_->key_presses().at(GLFW_KEY_F1), 2);
}

TEST_F(WindowLoopGLTest, PausedItDrawsOnlyOnInput) {
  start(false);
  state_->stepper.set_paused(true);
  draw_frames(RedrawPolicy::kSettleFrames);
  const int before = loop_->frames_drawn();
  for (int i = 0; i < 3; ++i) EXPECT_FALSE(loop_->iterate());  // each rests up to 0.5 s
  EXPECT_EQ(loop_->frames_drawn(), before);
  tap(GLFW_KEY_F1);
  EXPECT_TRUE(loop_->iterate());
  EXPECT_TRUE(state_->ui.help);
}

// Drag and drop: xdotool cannot drop a file (XDND needs a drag source), so the test
// calls the drop callback the loop installed, as GLFW does when files are dropped on the
// window: a scene opens between two frames, anything else is refused with a message.
TEST_F(WindowLoopGLTest, FilesDroppedOnTheWindowOpen) {
  start(true);
  draw_frames(2);
  GLFWwindow* w = window_->handle();
  const GLFWdropfun installed = glfwSetDropCallback(w, nullptr);
  glfwSetDropCallback(w, installed);
  ASSERT_NE(installed, nullptr);
  const std::string scene = resource_file("scenes", "gui-learning.toml").string();
  const char* paths[] = {scene.c_str()};
  installed(w, 1, paths);
  EXPECT_NE(state_->scene.file, scene) << "opened between frames, not in the callback";
  draw_frames(1);
  EXPECT_EQ(state_->scene.file, scene);
  EXPECT_EQ(state_->scene.name, "Learning on the left forearm");
  const std::string other = resource_file("scenes", "lessons").string();  // a directory
  const char* refused[] = {other.c_str()};
  installed(w, 1, refused);
  draw_frames(1);
  EXPECT_EQ(state_->scene.file, scene) << state_->ui.status;
  EXPECT_FALSE(state_->ui.status.empty());
}

}  // namespace
}  // namespace periskin::app
