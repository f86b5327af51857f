#include "render/gl.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "gl_fixture.h"

namespace periskin {
namespace {

TEST(GlErrorsGLTest, NoErrorPassesQuietly) {
  testing::headless_context();
  while (glGetError() != GL_NO_ERROR) {
  }
  EXPECT_NO_THROW(gl::check_errors("a clean state"));
}

TEST(GlErrorsGLTest, AnErrorIsReportedWithItsNameAndPlaceAndThenCleared) {
  testing::headless_context();
  glEnable(0x1234);  // not a capability: GL_INVALID_ENUM
  try {
    gl::check_errors("the test");
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_NE(e.message().find("GL_INVALID_ENUM"), std::string::npos) << e.what();
    EXPECT_NE(e.message().find("the test"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(gl::check_errors("after the report"));
}

TEST(GlErrorsGLTest, RendererAndVersionStringsAreKnown) {
  testing::headless_context();
  EXPECT_FALSE(gl::renderer_string().empty());
  EXPECT_FALSE(gl::version_string().empty());
}

}  // namespace
}  // namespace periskin
