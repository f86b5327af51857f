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

TEST(ExperimentCommand, PaperChecksFigSevenToOneBinAndFigSixsBump) {
  testing::TempDir dir;
  ASSERT_EQ(run("paper --out " + dir.path().string()), 0);
  const std::string report = read_text_file(dir / "report.md");
  EXPECT_NE(report.find("within one bin (1.5 cm) of the offset"), std::string::npos);
  EXPECT_EQ(report.find("| NO |"), std::string::npos) << report;
  EXPECT_NE(report.find("check: one broad bump"), std::string::npos);
  EXPECT_NE(report.find("the 2015 robot code's field"), std::string::npos);
}

TEST(ExperimentCommand, ThresholdDrawsBothCurves) {
  testing::TempDir dir;
  std::string out;
  ASSERT_EQ(run("threshold --events 200 --out " + (dir / "t.png").string(), &out), 0) << out;
  EXPECT_NE(out.find("peak one crosses 0.4"), std::string::npos) << out;
  EXPECT_GT(read_png(dir / "t.png").width, 800);
  EXPECT_EQ(run("threshold --taxel r_hand:101", &out), 2);  // --ini missing
}

// A journal file the test writes: one session, one event on two taxels.
std::string journal_fixture() {
  const auto item = [](int outcome, double x) {
    return "{\"Pos\":[[" + std::to_string(x) + ",0,0.1],[" + std::to_string(x) +
           ",0,0.05],[" + std::to_string(x) + ",0,0.01]],\"Vel\":[[0,0,-0.5],[0,0,-0.5],[0,0,-0.4]],"
           "\"PosRaw\":[[1.0,0,0,0.1],[1.1,0,0,0.05],[1.2,0,0,0.01]],\"Outcome\":" +
           std::to_string(outcome) + "}";
  };
  std::string zeros = "[";
  for (int i = 0; i < 8; ++i) zeros += std::string(i ? "," : "") + "[0,0,0,0]";
  zeros += "]";
  const std::string taxel = "{\"extX\":[-0.1,0.2],\"extY\":[0,1.2],\"nSamplX\":8,\"nSamplY\":4,"
                            "\"posH\":" + zeros + ",\"negH\":" + zeros + ",\"posEv\":0,\"negEv\":1}";
  return "{\"S\":{\"nEvents\":1,\"evnts\":{\"_cell_dims\":[1,2],\"items\":[" + item(1, 0.0) + "," +
         item(-1, 0.02) + "]},\"taxels\":{\"items\":[" + taxel + "," + taxel + "]}}}";
}

TEST(ExperimentCommand, JournalComparesTheCountsAndDrawsFigNine) {
  testing::TempDir dir;
  write_file_atomic(dir / "j.json", journal_fixture());
  std::string out;
  ASSERT_EQ(run("journal --data " + (dir / "j.json").string() + " --out " + (dir / "o").string(),
                &out),
            0)
      << out;
  EXPECT_NE(out.find("counts equal: no"), std::string::npos) << out;  // the fixture stores zeros
  const std::string report = read_text_file(dir / "o" / "report.md");
  // Each taxel's event, from its contact point at z = 0.01: D = 0.09 and 0.04 m (the contact
  // sample itself is not counted), 2 samples against the stored 0.
  EXPECT_NE(report.find("| S | 1 (S #1) | 1 | 0 | 2 | no |"), std::string::npos) << report;
  EXPECT_NE(report.find("## What the journal counted"), std::string::npos);
  // What is left, by class: the fixture's track starts are counted (TTC 0.2 s), so both
  // missing counts are 0 (the stored zeros miss nothing).
  EXPECT_NE(report.find("samples missing: at track starts / between the rows"), std::string::npos);
  EXPECT_NE(report.find("| 0 (0) / 2 | 0 / 0 |"), std::string::npos) << report;
  const std::string csv = read_text_file(dir / "o" / "counts.csv");
  EXPECT_EQ(csv.substr(0, 7), "session");
  EXPECT_GT(read_png(dir / "o" / "fig9.png").width, 1000);
}

TEST(ExperimentCommand, JournalBadInputIsLocated) {
  testing::TempDir dir;
  std::string out;
  EXPECT_EQ(run("journal", &out), 2);  // --data is required
  write_file_atomic(dir / "bad.json", "{\"S\": [1, 2,]}");
  EXPECT_EQ(run("journal --data " + (dir / "bad.json").string(), &out), 2);
  EXPECT_NE(out.find("bad.json:1:"), std::string::npos) << out;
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
