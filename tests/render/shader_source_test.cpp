#include "render/shader_source.h"

#include <gtest/gtest.h>

#include "core/file_io.h"
#include "support/test_support.h"

namespace periskin {
namespace {

TEST(ShaderSource, IncludesAreExpandedWithLineMarkers) {
  testing::TempDir dir;
  write_file_atomic(dir / "lib.glsl", "float half_of(float x) { return x * 0.5; }\n");
  write_file_atomic(
      dir / "main.frag",
      "#version 330 core\n// comment\n#include \"lib.glsl\"\nout vec4 c;\nvoid main() {}\n");
  const ShaderSource s = load_shader_source(dir / "main.frag");
  ASSERT_EQ(s.files.size(), 2u);
  EXPECT_EQ(s.files[1].filename(), "lib.glsl");
  EXPECT_EQ(s.text.rfind("#version 330 core\n", 0), 0u);  // still first
  EXPECT_NE(s.text.find("#line 2\n// comment"), std::string::npos);
  EXPECT_NE(s.text.find("#line 100001\nfloat half_of"), std::string::npos);  // file 1, line 1
  EXPECT_NE(s.text.find("#line 4\nout vec4 c;"), std::string::npos);
  EXPECT_EQ(s.text.find("#include"), std::string::npos);
}

// Variants of one file (the fast quality level): the defines come right after
// #version, and the line markers still name every line where it is.
TEST(ShaderSource, DefinesFollowTheVersionLineAndKeepTheLineNumbers) {
  testing::TempDir dir;
  write_file_atomic(dir / "main.frag",
                    "#version 330 core\n#ifdef FAST\nout vec4 c;\n#endif\nvoid main() {}\n");
  const ShaderSource s = load_shader_source(dir / "main.frag", {"FAST", "LEVEL 2"});
  EXPECT_EQ(s.text.rfind("#version 330 core\n#define FAST\n#define LEVEL 2\n#line 2\n", 0), 0u)
      << s.text;
  EXPECT_EQ(load_shader_source(dir / "main.frag").text.find("#define"), std::string::npos);
  for (const char* bad : {"", "2FAST", "FA-ST", "X\nvoid main", "A\rB"})
    EXPECT_THROW(load_shader_source(dir / "main.frag", {bad}), Error) << bad;
}

TEST(ShaderSource, AFileIsIncludedOnce) {
  testing::TempDir dir;
  write_file_atomic(dir / "a.glsl", "const float A = 1.0;\n");
  write_file_atomic(dir / "m.vert",
                    "#version 330 core\n#include \"a.glsl\"\n#include \"a.glsl\"\n");
  const ShaderSource s = load_shader_source(dir / "m.vert");
  EXPECT_EQ(s.files.size(), 2u);
  EXPECT_EQ(s.text.find("const float A"), s.text.rfind("const float A"));
}

TEST(ShaderSource, MissingIncludeNamesTheIncludingFileAndLine) {
  testing::TempDir dir;
  write_file_atomic(dir / "m.vert", "#version 330 core\n\n#include \"nope.glsl\"\n");
  try {
    load_shader_source(dir / "m.vert");
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_EQ(std::filesystem::path(e.where().file).filename(), "m.vert");
    EXPECT_EQ(e.where().line, 3);
    EXPECT_NE(e.message().find("nope.glsl"), std::string::npos);
  }
}

TEST(ShaderSource, CyclesAndMalformedIncludesAreErrors) {
  testing::TempDir dir;
  write_file_atomic(dir / "a.glsl", "#include \"b.glsl\"\n");
  write_file_atomic(dir / "b.glsl", "#include \"a.glsl\"\n");
  write_file_atomic(dir / "m.vert", "#version 330 core\n#include \"a.glsl\"\n");
  EXPECT_THROW(load_shader_source(dir / "m.vert"), Error);
  write_file_atomic(dir / "bad.vert", "#version 330 core\n#include <a.glsl>\n");
  try {
    load_shader_source(dir / "bad.vert");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.where().line, 2);
  }
}

TEST(ShaderSource, MainFileMustStartWithVersion) {
  testing::TempDir dir;
  write_file_atomic(dir / "m.vert", "void main() {}\n");
  try {
    load_shader_source(dir / "m.vert");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.where().line, 1);
  }
  EXPECT_THROW(load_shader_source(dir / "absent.vert"), Error);
}

TEST(ShaderSource, ErrorLogsOfEachVendorAreLocated) {
  ShaderSource s;
  s.files = {"main.frag", "common.glsl"};
  const SourceLocation mesa = locate_shader_error("0:100012(7): error: `x' undeclared\n", s);
  EXPECT_EQ(mesa.file, "common.glsl");
  EXPECT_EQ(mesa.line, 12);
  EXPECT_EQ(mesa.column, 7);
  const SourceLocation nvidia = locate_shader_error("0(33) : error C1008: undefined variable", s);
  EXPECT_EQ(nvidia.file, "main.frag");
  EXPECT_EQ(nvidia.line, 33);
  const SourceLocation amd = locate_shader_error("ERROR: 0:100005: 'y' : undeclared identifier", s);
  EXPECT_EQ(amd.file, "common.glsl");
  EXPECT_EQ(amd.line, 5);
  // Warnings before the error are skipped; unknown formats still name the file.
  const SourceLocation warn =
      locate_shader_error("0:3(1): warning: unused\n0:9(2): error: bad\n", s);
  EXPECT_EQ(warn.line, 9);
  const SourceLocation none = locate_shader_error("something odd", s);
  EXPECT_EQ(none.file, "main.frag");
  EXPECT_EQ(none.line, 0);
  // A source-string number is honoured when the line does not name a file.
  EXPECT_EQ(locate_shader_error("1:4(1): error: x", s).file, "common.glsl");
  // A file out of range falls back to the main file; huge numbers do not throw.
  EXPECT_EQ(locate_shader_error("7:1(1): error: x", s).file, "main.frag");
  EXPECT_EQ(locate_shader_error("0:700001(1): error: x", s).file, "main.frag");
  EXPECT_NO_THROW(locate_shader_error("0:99999999999999999999(1): error: x", s));
}

}  // namespace
}  // namespace periskin
