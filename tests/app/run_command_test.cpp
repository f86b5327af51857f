// periskin run: what it writes, that the same seed writes the same, and bad input.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <sstream>
#include <string>

#include "core/file_io.h"
#include "core/image.h"
#include "pps/ini_format.h"
#include "pps/pps_file.h"
#include "support/test_support.h"

namespace periskin {
namespace {

int run(const std::string& args, std::string* output = nullptr) {
  const testing::CommandResult r =
      testing::run_command(std::string("env -u DISPLAY ") + PERISKIN_BIN + " run " + args);
  if (output) *output = r.output;
  return r.exit_code;
}

// A short learning scene the test writes itself.
std::filesystem::path write_scene(const testing::TempDir& dir) {
  const auto path = dir / "learn.toml";
  write_file_atomic(path, R"(
[scene]
name = "run test"
seed = 5
[[showers]]
part = "r_hand"
slot = 101
count = 4
speed = [0.12, 0.15]
spread = 0.0
[run]
duration = 12
log = ["r_hand:101", "torso:3"]
log_period = 0.02
screenshots = [6.0]
[view]
size = [320, 200]
)");
  return path;
}

std::size_t count_lines(const std::string& s) {
  std::size_t n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

TEST(RunCommand, WritesRepresentationLogsScreenshotsAndSummary) {
  testing::TempDir dir;
  const auto scene = write_scene(dir);
  std::string out;
  ASSERT_EQ(run("--scene " + scene.string() + " --out " + (dir / "a").string(), &out), 0) << out;

  // The representation learned on the right palm, in both formats.
  const BodyRepresentation body = load_representation(dir / "a/representation.pps");
  const PartRepresentation* palm = body.find("r_hand");
  ASSERT_NE(palm, nullptr);
  EXPECT_GT(palm->by_id(101).total_samples(), 0u);
  EXPECT_EQ(body.find("torso")->total_samples(), 0u);
  const BodyRepresentation ini = import_ini_file(dir / "a/representation.ini");
  EXPECT_EQ(ini.find("r_hand")->by_id(101).positive_counts(), palm->by_id(101).positive_counts());

  // One CSV row every 20 ms for 12 s, three columns per logged taxel.
  const std::string csv = read_text_file(dir / "a/taxels.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "time,r_hand:101_distance,r_hand:101_activation,r_hand:101_pressure,torso:3_distance,"
            "torso:3_activation,torso:3_pressure");
  EXPECT_NEAR(static_cast<double>(count_lines(csv)), 1 + 12 / 0.02, 2);
  // The palm taxel was pressed at some point (a pressure above 0 in its column).
  std::istringstream rows(csv);
  std::string row;
  std::getline(rows, row);
  bool pressed = false;
  while (std::getline(rows, row)) {
    std::vector<std::string> f;
    std::stringstream ss(row);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    if (f.size() >= 4 && !f[3].empty() && std::stod(f[3]) > 0) pressed = true;
  }
  EXPECT_TRUE(pressed);

  EXPECT_NE(read_text_file(dir / "a/events.csv").find("touched r_hand"), std::string::npos);
  const Image shot = read_png(dir / "a/shot-6.0.png");
  EXPECT_EQ(shot.width, 320);
  EXPECT_EQ(shot.height, 200);
  EXPECT_NE(read_text_file(dir / "a/summary.md").find("| r_hand |"), std::string::npos);
}

TEST(RunCommand, SameSeedSameResultOtherSeedOtherResult) {
  testing::TempDir dir;
  const auto scene = write_scene(dir);
  const std::string base = "--scene " + scene.string() + " --duration 6 --out ";
  ASSERT_EQ(run(base + (dir / "a").string()), 0);
  ASSERT_EQ(run(base + (dir / "b").string()), 0);
  ASSERT_EQ(run(base + (dir / "c").string() + " --seed 99"), 0);
  EXPECT_EQ(read_text_file(dir / "a/representation.pps"),
            read_text_file(dir / "b/representation.pps"));
  EXPECT_EQ(read_text_file(dir / "a/taxels.csv"), read_text_file(dir / "b/taxels.csv"));
  EXPECT_NE(read_text_file(dir / "a/taxels.csv"), read_text_file(dir / "c/taxels.csv"));
}

TEST(RunCommand, BadInputExitsWith2AndNamesTheProblem) {
  testing::TempDir dir;
  std::string out;
  EXPECT_EQ(run("", &out), 2);
  EXPECT_NE(out.find("--scene"), std::string::npos) << out;
  const auto scene = write_scene(dir);
  EXPECT_EQ(run("--scene " + scene.string() + " --log l_forearm:abc", &out), 2);
  EXPECT_NE(out.find("l_forearm:abc"), std::string::npos) << out;
  EXPECT_EQ(run("--scene " + scene.string() + " --duration -3", &out), 2);
  write_file_atomic(dir / "bad.toml", "[[showers]]\npart = \"l_forearm\"\ncount = 0\n");
  EXPECT_EQ(run("--scene " + (dir / "bad.toml").string(), &out), 2);
  EXPECT_NE(out.find("bad.toml:3:9: showers[0].count"), std::string::npos) << out;
}

}  // namespace
}  // namespace periskin
