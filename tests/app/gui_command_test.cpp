// The window app's command line around the autosave (no display needed: these
// are refused before a window opens). HOME and XDG_DATA_HOME point into a TempDir,
// so the user's own autosaves are never read or written.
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

struct RunResult {
  int exit_code = -1;
  std::string output;
};

RunResult run_in(const std::filesystem::path& home, const std::string& args) {
  const std::string cmd = "env -u DISPLAY -u WAYLAND_DISPLAY HOME=" + home.string() +
                          " XDG_DATA_HOME=" + (home / "data").string() + " " + PERISKIN_BIN + " " +
                          args + " 2>&1";
  RunResult r;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  std::size_t n = 0;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) r.output.append(buf.data(), n);
  const int status = ::pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

const std::string kScene = resource_file("scenes", "gui-learning.toml").string();

TEST(GuiCommandTest, HelpNamesTheAutosaveFlags) {
  testing::TempDir home;
  const RunResult r = run_in(home.path(), "gui --help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.output.find("--restore"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--no-autosave"), std::string::npos) << r.output;
}

TEST(GuiCommandTest, RestoreWithoutAnAutosaveIsAnErrorNamingTheFile) {
  testing::TempDir home;
  const RunResult r = run_in(home.path(), kScene + " --restore");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find((home.path() / "data" / "periskin" / "gui-learning.pps").string()),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("no autosave"), std::string::npos) << r.output;
}

TEST(GuiCommandTest, AMalformedAutosaveIsRefusedWithItsLine) {
  testing::TempDir home;
  write_file_atomic(home.path() / "data" / "periskin" / "gui-learning.pps",
                    "periskin_pps 1\npart l_forearm\nbogus 3\n");
  const RunResult r = run_in(home.path(), kScene + " --restore");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("gui-learning.pps:3"), std::string::npos) << r.output;
}

TEST(GuiCommandTest, RestoreNeedsTheAutosave) {
  testing::TempDir home;
  EXPECT_EQ(run_in(home.path(), kScene + " --restore --no-autosave").exit_code, 2);
  EXPECT_EQ(run_in(home.path(), kScene + " --restore --frames 3").exit_code, 2);
}

// `periskin LESSON.toml` opens the lesson, as `periskin lesson FILE` does: without a display it
// gets as far as the window (it used to refuse the file's [lesson] table as an unknown key).
TEST(GuiCommandTest, ALessonFileOpensAsItsLesson) {
  testing::TempDir home;
  const RunResult r =
      run_in(home.path(), resource_file("scenes", "lessons").string() + "/05-model-errors.toml --frames 1");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_EQ(r.output.find("unknown key"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("display"), std::string::npos) << r.output;
}

TEST(GuiCommandTest, ScriptedRunsNeverWriteAutosaves) {
  testing::TempDir home;
  // Without a display the window cannot open; nothing may have been written on the way.
  run_in(home.path(), kScene + " --frames 2");
  run_in(home.path(), kScene + " --no-autosave");
  EXPECT_FALSE(std::filesystem::exists(home.path() / "data" / "periskin"));
}

}  // namespace
}  // namespace periskin
