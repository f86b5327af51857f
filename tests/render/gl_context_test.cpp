#include "render/gl_context.h"

#include <gtest/gtest.h>

#include <cstdlib>

#include "core/error.h"
#include "gl_fixture.h"
#include "render/framebuffer.h"
#include "render/gl.h"

namespace periskin {
namespace {

TEST(HeadlessContextGLTest, GivesAnOpenGL33CoreContext) {
  GlContext& c = testing::headless_context();
  (void)c;
  GLint major = 0, minor = 0, profile = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
  EXPECT_GE(major * 10 + minor, 33);
  EXPECT_TRUE(profile & GL_CONTEXT_CORE_PROFILE_BIT);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST(HeadlessContextGLTest, DescriptionNamesThePlatformAndRenderer) {
  const std::string d = testing::headless_context().description();
  EXPECT_EQ(d.rfind("EGL ", 0), 0u) << d;
  EXPECT_TRUE(d.find("surfaceless") != std::string::npos || d.find("device") != std::string::npos)
      << d;
  EXPECT_NE(d.find(gl::renderer_string()), std::string::npos) << d;
  EXPECT_NE(d.find("OpenGL "), std::string::npos) << d;
  std::printf("headless context: %s\n", d.c_str());
}

TEST(HeadlessContextGLTest, TwoContextsKeepTheirOwnObjects) {
  auto a = create_headless_context();
  auto b = create_headless_context();
  a->make_current();
  Framebuffer fa(4, 4, 0);
  fa.bind();
  glClearColor(1, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  b->make_current();
  {
    Framebuffer fb(4, 4, 0);
    fb.bind();
    glClearColor(0, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    EXPECT_EQ(fb.read().pixel(1, 1)[2], 255);
  }
  a->make_current();
  const Image img = fa.read();
  EXPECT_EQ(img.pixel(2, 2)[0], 255);
  EXPECT_EQ(img.pixel(2, 2)[2], 0);
}

TEST(HeadlessContextGLTest, DevicePlatformCanBeAskedForFirst) {
  setenv("PERISKIN_EGL_PLATFORM", "device", 1);
  std::unique_ptr<GlContext> c;
  try {
    c = create_headless_context();
  } catch (const Error& e) {
    unsetenv("PERISKIN_EGL_PLATFORM");
    FAIL() << e.what();
  }
  unsetenv("PERISKIN_EGL_PLATFORM");
  const std::string d = c->description();
  std::printf("with PERISKIN_EGL_PLATFORM=device: %s\n", d.c_str());
  // Mesa offers its software renderer as an EGL device too; where no device
  // works the surfaceless platform is the fallback. Either way: a context.
  EXPECT_TRUE(d.find("device") != std::string::npos || d.find("surfaceless") != std::string::npos)
      << d;
  GLint major = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  EXPECT_GE(major, 3);
}

}  // namespace
}  // namespace periskin
