// periskin experiment: outputs and exit codes of the paper's Monte Carlo from the command line.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <string>

#include "core/file_io.h"
#include "core/image.h"
#include "support/test_support.h"

namespace periskin {
namespace {

int run(const std::string& args, std::string* output = nullptr) {
  const testing::CommandResult r =
      testing::run_command(std::string(PERISKIN_BIN) + " experiment " + args);
  if (output) *output = r.output;
  return r.exit_code;
}

TEST(ExperimentCommand, SingleTaxelWritesCsvAndFigure) {
  testing::TempDir dir;
  std::string out;
  ASSERT_EQ(
      run("single-taxel --events 60 --trials 2 --bins 20 --seed 4 --out " + dir.path().string(),
          &out),
      0)
      << out;
  const std::string counts = read_text_file(dir / "counts.csv");
  EXPECT_EQ(counts.substr(0, 5), "trial");
  EXPECT_GT(counts.size(), 200u);
  const Image fig = read_png(dir / "single_taxel.png");
  EXPECT_GT(fig.width, 600);
  // Same seed, same numbers.
  testing::TempDir again;
  ASSERT_EQ(
      run("single-taxel --events 60 --trials 2 --bins 20 --seed 4 --out " + again.path().string()),
      0);
  EXPECT_EQ(read_text_file(again / "curves.csv"), read_text_file(dir / "curves.csv"));
}

TEST(ExperimentCommand, PaperWritesTheReportWithItsChecks) {
  testing::TempDir dir;
  std::string out;
  ASSERT_EQ(run("paper --out " + dir.path().string(), &out), 0) << out;
  const std::string report = read_text_file(dir / "report.md");
  EXPECT_NE(report.find("fig6.png"), std::string::npos);
  EXPECT_NE(report.find("fig7.png"), std::string::npos);
  EXPECT_NE(report.find("fig8.png"), std::string::npos);
  EXPECT_GT(read_png(dir / "fig8.png").width, 1000);
}

TEST(ExperimentCommand, BadFlagsExitWith2) {
  std::string out;
  EXPECT_EQ(run("single-taxel --events 0", &out), 2);
  EXPECT_NE(out.find("--events"), std::string::npos) << out;
  EXPECT_EQ(run("single-taxel --sigma -1 --out /tmp/never", &out), 2);
  EXPECT_NE(out.find("--sigma"), std::string::npos) << out;
  EXPECT_EQ(run("single-taxel --bogus 3"), 2);
  EXPECT_EQ(run("single-taxel --out"), 2);
  EXPECT_EQ(run("paper --seed banana"), 2);
  EXPECT_EQ(run("dance"), 2);
  EXPECT_EQ(run(""), 2);
}

}  // namespace
}  // namespace periskin
