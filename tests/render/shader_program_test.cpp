#include "render/shader_program.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/file_io.h"
#include "gl_fixture.h"
#include "render/gl.h"
#include "support/test_support.h"

namespace periskin {
namespace {

constexpr const char* kVertex =
    "#version 330 core\nlayout(location = 0) in vec3 p;\nuniform mat4 m;\n"
    "void main() { gl_Position = m * vec4(p, 1.0); }\n";
constexpr const char* kFragment =
    "#version 330 core\nout vec4 c;\nuniform vec4 colour;\n"
    "void main() { c = colour; }\n";

TEST(ShaderProgramGLTest, BuildsAndFindsUniforms) {
  testing::headless_context();
  testing::TempDir dir;
  write_file_atomic(dir / "a.vert", kVertex);
  write_file_atomic(dir / "a.frag", kFragment);
  ShaderProgram p(dir / "a.vert", dir / "a.frag");
  EXPECT_NE(p.id(), 0u);
  EXPECT_GE(p.uniform("m"), 0);
  EXPECT_GE(p.uniform("colour"), 0);
  EXPECT_EQ(p.uniform("absent"), -1);
  EXPECT_EQ(p.uniform("colour"), p.uniform("colour"));
  p.use();
  GLint current = 0;
  glGetIntegerv(GL_CURRENT_PROGRAM, &current);
  EXPECT_EQ(GLuint(current), p.id());
  glUseProgram(0);
}

TEST(ShaderProgramGLTest, CompileErrorNamesTheFileAndLine) {
  testing::headless_context();
  testing::TempDir dir;
  write_file_atomic(dir / "a.vert", kVertex);
  write_file_atomic(
      dir / "bad.frag",
      "#version 330 core\nout vec4 c;\n\nvoid main() {\n  c = undeclared_thing;\n}\n");
  try {
    ShaderProgram p(dir / "a.vert", dir / "bad.frag");
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_EQ(std::filesystem::path(e.where().file).filename(), "bad.frag") << e.what();
    EXPECT_EQ(e.where().line, 5) << e.what();
    EXPECT_NE(e.message().find("undeclared_thing"), std::string::npos) << e.what();
  }
}

TEST(ShaderProgramGLTest, ErrorInAnIncludedFileNamesThatFile) {
  testing::headless_context();
  testing::TempDir dir;
  write_file_atomic(dir / "a.vert", kVertex);
  write_file_atomic(dir / "lib.glsl", "// helpers\nvec4 tint() {\n  return vec4(oops);\n}\n");
  write_file_atomic(
      dir / "b.frag",
      "#version 330 core\n#include \"lib.glsl\"\nout vec4 c;\nvoid main() {\n  c = tint();\n}\n");
  try {
    ShaderProgram p(dir / "a.vert", dir / "b.frag");
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_EQ(std::filesystem::path(e.where().file).filename(), "lib.glsl") << e.what();
    EXPECT_EQ(e.where().line, 3) << e.what();
  }
  // And an error after the include is still counted in the main file's lines.
  write_file_atomic(dir / "lib.glsl", "vec4 tint() { return vec4(1.0); }\n");
  write_file_atomic(
      dir / "c.frag",
      "#version 330 core\n#include \"lib.glsl\"\nout vec4 c;\nvoid main() {\n  c = nope;\n}\n");
  try {
    ShaderProgram p(dir / "a.vert", dir / "c.frag");
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_EQ(std::filesystem::path(e.where().file).filename(), "c.frag") << e.what();
    EXPECT_EQ(e.where().line, 5) << e.what();
  }
}

TEST(ShaderProgramGLTest, LinkErrorNamesTheVertexFile) {
  testing::headless_context();
  testing::TempDir dir;
  // Both stages compile, but the fragment stage has no main(): only the link fails.
  write_file_atomic(dir / "a.vert", kVertex);
  write_file_atomic(dir / "d.frag",
                    "#version 330 core\nout vec4 c;\nvoid not_main() { c = vec4(1.0); }\n");
  try {
    ShaderProgram p(dir / "a.vert", dir / "d.frag");
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_EQ(std::filesystem::path(e.where().file).filename(), "a.vert") << e.what();
    EXPECT_NE(e.message().find("link"), std::string::npos) << e.what();
  }
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST(ShaderProgramGLTest, MissingFileIsAnError) {
  testing::headless_context();
  testing::TempDir dir;
  EXPECT_THROW(ShaderProgram(dir / "none.vert", dir / "none.frag"), Error);
}

}  // namespace
}  // namespace periskin
