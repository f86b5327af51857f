// The GLFW window half. Registered twice in CTest: under xvfb-run when it
// exists (all tests), and with DISPLAY unset (only *NoDisplay*).
#include "render/window.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "core/error.h"
#include "render/camera.h"
#include "render/gl.h"
#include "render/renderer.h"

namespace periskin {
namespace {

bool have_display() {
  const char* d = std::getenv("DISPLAY");
  const char* w = std::getenv("WAYLAND_DISPLAY");
  return (d && *d) || (w && *w);
}

TEST(WindowGLTest, NoDisplayIsAnError) {
  const std::string saved_display = std::getenv("DISPLAY") ? std::getenv("DISPLAY") : "";
  const std::string saved_wayland =
      std::getenv("WAYLAND_DISPLAY") ? std::getenv("WAYLAND_DISPLAY") : "";
  unsetenv("DISPLAY");
  unsetenv("WAYLAND_DISPLAY");
  try {
    Window w(64, 48, "periskin test");
    ADD_FAILURE() << "a window opened without a display";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("display"), std::string::npos) << e.what();
  }
  if (!saved_display.empty()) setenv("DISPLAY", saved_display.c_str(), 1);
  if (!saved_wayland.empty()) setenv("WAYLAND_DISPLAY", saved_wayland.c_str(), 1);
}

TEST(WindowGLTest, BadSizeIsAnError) {
  EXPECT_THROW(Window(0, 10, "x"), Error);
}

TEST(WindowGLTest, OpensA33CoreContextAndRendersIntoItsFramebuffer) {
  if (!have_display()) GTEST_SKIP() << "no display (run under xvfb-run)";
  Window w(160, 120, "periskin window test");
  w.make_current();
  EXPECT_EQ(w.description().rfind("GLFW window (", 0), 0u) << w.description();
  GLint major = 0, minor = 0, profile = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
  EXPECT_GE(major * 10 + minor, 33);
  EXPECT_TRUE(profile & GL_CONTEXT_CORE_PROFILE_BIT);
  int fw = 0, fh = 0;
  w.framebuffer_size(fw, fh);
  EXPECT_EQ(fw, 160);
  EXPECT_EQ(fh, 120);
  EXPECT_FALSE(w.should_close());
  // The renderer draws into the window's default framebuffer.
  Renderer r;
  SceneView s;
  s.show_floor = false;
  s.background = Vec4f(0.8f, 0.1f, 0.1f, 1);
  r.render(s, Camera{}, fw, fh);
  std::uint8_t px[4] = {0, 0, 0, 0};
  glReadPixels(fw / 2, fh / 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  EXPECT_GT(px[0], 120);
  EXPECT_LT(px[2], 80);
  w.swap_buffers();
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST(WindowGLTest, TwoWindowsInTurn) {
  if (!have_display()) GTEST_SKIP() << "no display (run under xvfb-run)";
  for (int i = 0; i < 2; ++i) {
    Window w(32, 32, "again");
    w.make_current();
    EXPECT_FALSE(w.description().empty());
  }
}

}  // namespace
}  // namespace periskin
