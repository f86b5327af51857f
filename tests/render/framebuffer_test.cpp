#include "render/framebuffer.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "gl_fixture.h"
#include "render/gl.h"

namespace periskin {
namespace {

TEST(FramebufferGLTest, ReadsBackAKnownClearColour) {
  testing::headless_context();
  for (int samples : {0, 4}) {
    Framebuffer fb(37, 23, samples);  // odd sizes: no row padding assumptions
    fb.bind();
    glClearColor(0.2f, 0.4f, 0.6f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    const Image img = fb.read();
    ASSERT_EQ(img.width, 37);
    ASSERT_EQ(img.height, 23);
    for (int y : {0, 11, 22})
      for (int x : {0, 18, 36}) {
        const std::uint8_t* p = img.pixel(x, y);
        EXPECT_NEAR(p[0], 51, 1);
        EXPECT_NEAR(p[1], 102, 1);
        EXPECT_NEAR(p[2], 153, 1);
        EXPECT_EQ(p[3], 255);
      }
  }
}

TEST(FramebufferGLTest, TopRowComesFirst) {
  testing::headless_context();
  Framebuffer fb(8, 8, 4);
  fb.bind();
  glClearColor(0, 0, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, 4, 8, 4);  // GL's upper half (y counts up from the bottom)
  glClearColor(1, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
  const Image img = fb.read();
  EXPECT_EQ(img.pixel(3, 0)[0], 255);  // image row 0 = top = red
  EXPECT_EQ(img.pixel(3, 7)[2], 255);  // bottom = blue
  EXPECT_EQ(img.pixel(3, 7)[0], 0);
}

TEST(FramebufferGLTest, MultisamplingIsUsedAndClamped) {
  testing::headless_context();
  GLint max_samples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  Framebuffer four(4, 4, 4);
  EXPECT_EQ(four.samples(), std::min(4, int(max_samples)));
  Framebuffer many(4, 4, 64);
  EXPECT_LE(many.samples(), max_samples);
  Framebuffer single(4, 4, 1);
  EXPECT_EQ(single.samples(), 0);
}

TEST(FramebufferGLTest, ReadKeepsTheCallersBinding) {
  testing::headless_context();
  Framebuffer a(4, 4), b(4, 4);
  a.bind();
  b.read();
  GLint draw = -1;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw);
  glClearColor(0, 1, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);  // goes to a, not b
  EXPECT_EQ(a.read().pixel(0, 0)[1], 255);
  EXPECT_NE(draw, 0);
}

TEST(FramebufferGLTest, AbsurdSizesAreErrors) {
  testing::headless_context();
  EXPECT_THROW(Framebuffer(0, 10), Error);
  EXPECT_THROW(Framebuffer(10, -1), Error);
  EXPECT_THROW(Framebuffer(1 << 20, 10), Error);
  EXPECT_THROW(Framebuffer(10, 10, -2), Error);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

}  // namespace
}  // namespace periskin
