// The periskin binary's command line: exit codes and messages a user reads.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

#include "core/file_io.h"
#include "core/resources.h"
#include "support/test_support.h"

namespace periskin {
namespace {

using RunResult = testing::CommandResult;

RunResult run(const std::string& args) {
  return testing::run_command(std::string("env -u DISPLAY -u WAYLAND_DISPLAY ") + PERISKIN_BIN +
                              " " + args);
}

TEST(Cli, HelpListsTheCommands) {
  const RunResult r = run("--help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.output.find("render"), std::string::npos) << r.output;
  EXPECT_EQ(run("render --help").exit_code, 0);
}

TEST(Cli, MalformedSceneGivesFileLineColumnAndExitCode2) {
  testing::TempDir dir;
  const auto scene = dir / "broken.toml";
  write_file_atomic(scene, "[robot]\nposture = \"home\"\n[robot.joints]\nl_elbow = \"bent\"\n");
  const RunResult r =
      run("render --scene " + scene.string() + " --out " + (dir / "x.png").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(scene.string() + ":4:11: robot.joints.l_elbow: expected a number"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "x.png"));

  write_file_atomic(scene, "[camera\npreset = \"front\"\n");
  const RunResult syntax =
      run("render --scene " + scene.string() + " --out " + (dir / "x.png").string());
  EXPECT_EQ(syntax.exit_code, 2);
  EXPECT_NE(syntax.output.find(scene.string() + ":1:"), std::string::npos) << syntax.output;

  write_file_atomic(scene, "[camera]\npreset = \"nowhere\"\n");
  const RunResult preset =
      run("render --scene " + scene.string() + " --out " + (dir / "x.png").string());
  EXPECT_EQ(preset.exit_code, 2);
  EXPECT_NE(
      preset.output.find(scene.string() + ":2:10: camera.preset: unknown camera preset 'nowhere'"),
      std::string::npos)
      << preset.output;
}

// A teacher writing a lesson checks it without opening a window.
TEST(Cli, LessonCheckLoadsALessonHeadless) {
  const auto lesson = resource_file("scenes", "lessons") / "05-model-errors.toml";
  const RunResult ok = run("lesson --check " + lesson.string());
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
  EXPECT_NE(ok.output.find("lesson \"Model errors\", 4 steps"), std::string::npos) << ok.output;
  testing::TempDir dir;
  std::string text = read_text_file(lesson);
  text.replace(text.find("learned >= 8"), 12, "learnt >= 8");
  write_file_atomic(dir / "05-broken.toml", text);
  const RunResult bad = run("lesson --check " + (dir / "05-broken.toml").string());
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find((dir / "05-broken.toml").string() + ":"), std::string::npos)
      << bad.output;
  EXPECT_NE(bad.output.find("learnt"), std::string::npos) << bad.output;
}

TEST(Cli, BadArgumentsExitWith2) {
  EXPECT_EQ(run("render --out").exit_code, 2);
  EXPECT_EQ(run("render --out x.png --size 12by7").exit_code, 2);
  EXPECT_EQ(run("render --out x.png --bogus").exit_code, 2);
  EXPECT_EQ(run("render --scene /nonexistent/scene.toml --out x.png").exit_code, 2);
  EXPECT_EQ(run("render --out x.png --camera sideways").exit_code, 2);
  EXPECT_EQ(run("render").exit_code, 2);
  EXPECT_EQ(run("no-such-command").exit_code, 2);
}

TEST(Cli, GuiWithoutADisplayFailsCleanly) {
  const RunResult r = run(resource_file("scenes", "default.toml").string() + " --frames 1");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_LT(r.exit_code, 128) << "crashed: " << r.output;  // an error, not a signal
  EXPECT_NE(r.output.find("display"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace periskin
