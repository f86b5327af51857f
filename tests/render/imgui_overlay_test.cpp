// Dear ImGui's OpenGL3 backend drawing on top of the renderer in the headless
// EGL context, as `periskin render --ui` and the screenshot tests with UI do.
//
// What this establishes (see the report in the render notes): ImGui 1.86's
// backend loads GL through its own loader, which dlopen()s "libGL.so.1" (glvnd)
// and resolves functions with glXGetProcAddressARB. glvnd hands out dispatch
// stubs that forward to whichever context is current, EGL included, so no X
// display and no EGL_PLATFORM variable are needed, only libGL.so.1 installed.
#include <gtest/gtest.h>

#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include "gl_fixture.h"
#include "render/framebuffer.h"
#include "render/gl.h"
#include "test_scenes.h"

namespace periskin {
namespace {

Image render_with_ui(int w, int h, bool with_window) {
  testing::headless_context();
  Framebuffer fb(w, h);
  fb.bind();
  testing::shared_renderer().render(testing::skin_patch_scene(), *camera_preset("left_arm"), w, h);

  IMGUI_CHECKVERSION();
  ImGuiContext* ui = ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // nothing read or written: deterministic
  io.DisplaySize = ImVec2(float(w), float(h));
  io.DeltaTime = 1.0f / 60.0f;
  ImGui::StyleColorsDark();
  EXPECT_TRUE(ImGui_ImplOpenGL3_Init("#version 330 core"));
  for (int frame = 0; frame < 2; ++frame) {  // the first frame lays out, the second draws settled
    ImGui_ImplOpenGL3_NewFrame();
    ImGui::NewFrame();
    if (with_window) {
      ImGui::SetNextWindowPos(ImVec2(10, 10));
      ImGui::SetNextWindowSize(ImVec2(150, 80));
      ImGui::Begin("Skin");
      ImGui::Text("taxels: %d", 1234);
      ImGui::Button("Select");
      ImGui::End();
    }
    ImGui::Render();
  }
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  ImGui_ImplOpenGL3_Shutdown();
  ImGui::DestroyContext(ui);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  return fb.read();
}

TEST(ImGuiOverlayGLTest, DrawsOnTopOfTheSceneInTheHeadlessContext) {
  const int w = 320, h = 240;
  const Image scene_only = render_with_ui(w, h, false);
  const Image with_ui = render_with_ui(w, h, true);
  // Outside the ImGui window the scene is untouched.
  for (int y = 100; y < h; y += 7)
    for (int x = 170; x < w; x += 7)
      ASSERT_EQ(testing::rgb_at(with_ui, x, y), testing::rgb_at(scene_only, x, y)) << x << "," << y;
  // The title bar (dark style: a blue-grey bar) and the window body differ from the scene.
  int changed = 0;
  for (int y = 12; y < 88; ++y)
    for (int x = 12; x < 158; ++x)
      changed += testing::rgb_at(with_ui, x, y) != testing::rgb_at(scene_only, x, y);
  EXPECT_GT(changed, 146 * 76 * 9 / 10);
  // Text is drawn: the body holds bright pixels (the font atlas works).
  int bright = 0;
  for (int y = 35; y < 55; ++y)
    for (int x = 14; x < 120; ++x) {
      const auto c = testing::rgb_at(with_ui, x, y);
      bright += c[0] > 200 && c[1] > 200 && c[2] > 200;
    }
  EXPECT_GT(bright, 20);
  // And it is deterministic.
  EXPECT_EQ(render_with_ui(w, h, true).rgba, with_ui.rgba);
}

}  // namespace
}  // namespace periskin
