// periskin run: what it writes, that the same seed writes the same, and bad input.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>

#include "core/file_io.h"
#include "core/resources.h"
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

// The paper's Figs. 10/11 of a controlled run: control.png, and summary.md's row per
// approach with the activation on entry into the field of the module that reacted first
// and D where it crossed the threshold; on the left forearm in the paper's setting the
// threshold is crossed well inside the field, at a small activation on entry.
TEST(RunCommand, AControlledRunStatesPerApproachHowTheActivationRose) {
  testing::TempDir dir;
  std::string out;
  ASSERT_EQ(run("--scene " + resource_file("scenes", "avoidance-left-forearm.toml").string() +
                    " --duration 20 --out " + (dir / "c").string(),
                &out),
            0)
      << out;
  const Image fig = read_png(dir / "c/control.png");
  EXPECT_GT(fig.width, 1000);
  const std::string md = read_text_file(dir / "c/summary.md");
  const std::size_t section = md.find("## Activation per approach");
  ASSERT_NE(section, std::string::npos) << md;
  std::istringstream lines(md.substr(section));
  std::string line;
  int rows = 0, rose = 0;
  while (std::getline(lines, line)) {
    if (line.rfind("| ", 0) != 0 || line.find("l_forearm:") == std::string::npos) continue;
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, '|');) f.push_back(x);
    // "", #, module, entry D, entry a, a 3 cm further in, crossing D, at, peak, rose
    ASSERT_GE(f.size(), 10u) << line;
    ++rows;
    const double entry_d = std::stod(f[3]), entry_a = std::stod(f[4]);
    if (f[5].find('-') == std::string::npos) {
      EXPECT_GE(std::stod(f[5]), 0.0) << line;
      EXPECT_LE(std::stod(f[5]), 1.0) << line;
    }
    f.erase(f.begin() + 5);  // the rest as before
    EXPECT_GE(entry_a, 0.0) << line;
    EXPECT_LE(entry_a, 1.0) << line;
    const bool crossed = f[5].find("not crossed") == std::string::npos;
    // The "rose" column is the criterion: below the threshold on entry, crossed 3 cm further in.
    EXPECT_EQ(f[8].find("yes") != std::string::npos,
              crossed && entry_a < 0.4 && entry_d - std::stod(f[5]) >= 3 - 0.05)
        << line;
    if (crossed && entry_d - std::stod(f[5]) > 5 && entry_a < 0.2) ++rose;
  }
  EXPECT_GE(rows, 3);
  EXPECT_GE(rose, 2) << md;
  EXPECT_NE(md.find("The threshold was crossed in"), std::string::npos);
  EXPECT_NE(md.find("The activation rose as the object came closer"), std::string::npos) << md;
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

TEST(RunCommand, TwoRunsIntoOneDirectoryDoNotCollide) {
  testing::TempDir dir;
  const auto scene = write_scene(dir);
  const std::string one = std::string("env -u DISPLAY ") + PERISKIN_BIN + " run --scene " +
                          scene.string() + " --duration 2 --out " + (dir / "same").string();
  // Both at once, as two terminals would.
  const testing::CommandResult r =
      testing::run_command("(" + one + " > " + (dir / "1.log").string() + " 2>&1 & " + one + " > " +
                           (dir / "2.log").string() + " 2>&1; wait $!; a=$?; wait; " + "exit $a)");
  EXPECT_EQ(r.exit_code, 0) << read_text_file(dir / "1.log") << read_text_file(dir / "2.log");
  EXPECT_EQ(read_text_file(dir / "2.log").find("cannot rename"), std::string::npos);
  EXPECT_NE(read_text_file(dir / "same/summary.md").find("Run completed"), std::string::npos);
  // The set is one run's: both runs write the same for the same seed.
  ASSERT_EQ(run("--scene " + scene.string() + " --duration 2 --out " + (dir / "alone").string()),
            0);
  EXPECT_EQ(read_text_file(dir / "same/taxels.csv"), read_text_file(dir / "alone/taxels.csv"));
  // No temporary file is left behind.
  for (const auto& e : std::filesystem::directory_iterator(dir / "same"))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
}

TEST(RunCommand, AKilledRunLeavesNoCompletionMarker) {
  testing::TempDir dir;
  const auto scene = write_scene(dir);
  const std::string out = (dir / "o").string();
  ASSERT_EQ(run("--scene " + scene.string() + " --duration 1 --out " + out), 0);
  const std::string summary = read_text_file(dir / "o/summary.md");
  const std::string marker = "Run completed: every output this run writes is in place.\n";
  ASSERT_GE(summary.size(), marker.size());
  EXPECT_EQ(summary.substr(summary.size() - marker.size()), marker);
  const std::string earlier = read_text_file(dir / "o/taxels.csv");
  // A second, long run into the same directory, killed once it has started writing (its
  // banner comes after it set up its outputs).
  const std::string log = (dir / "long.log").string();
  write_file_atomic(dir / "long.toml", "[run]\nstop = \"duration\"\nlog = [\"r_hand:101\"]\n");
  const testing::CommandResult r = testing::run_command(
      std::string("env -u DISPLAY ") + PERISKIN_BIN + " run --scene " +
      (dir / "long.toml").string() + " --duration 100000 --out " + out + " 2> " + log +
      " & pid=$!; until grep -q ' -> ' " + log + "; do :; done; kill -9 $pid; wait $pid; exit 0");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "o/summary.md"));  // not a complete set
  EXPECT_EQ(read_text_file(dir / "o/taxels.csv"), earlier);     // the earlier files are whole
}

TEST(RunCommand, RepeatedScreenshotTimesMakeOnePicture) {
  testing::TempDir dir;
  std::string times;
  for (int i = 0; i < 1000; ++i) times += (i ? ", " : "") + std::string("0.5");
  write_file_atomic(dir / "shots.toml", "[run]\nduration = 1\nscreenshots = [" + times +
                                            ", 0.52]\n[view]\nsize = [64, 48]\n");
  std::string out;
  ASSERT_EQ(
      run("--scene " + (dir / "shots.toml").string() + " --out " + (dir / "o").string(), &out), 0)
      << out;
  int shots = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir / "o"))
    shots += e.path().extension() == ".png";
  EXPECT_EQ(shots, 1);
  EXPECT_TRUE(std::filesystem::exists(dir / "o/shot-0.5.png"));
}

TEST(RunCommand, TheScenesFilesAreReported) {
  testing::TempDir dir;
  write_file_atomic(dir / "hand.ini",
                    "[l_hand]\nmodality 1D\nsize 191\nnTaxels 0\next (-0.1 0.2)\nbinsNum (2 1)\n"
                    "Mapping ()\n");
  write_file_atomic(dir / "s.toml", "[pps]\nload = \"hand.ini\"\n");
  std::string out;
  ASSERT_EQ(
      run("--scene " + (dir / "s.toml").string() + " --duration 0 --out " + (dir / "o").string(),
          &out),
      0)
      << out;
  EXPECT_NE(out.find("note: " + (dir / "s.toml").string() + ":2:8: pps.load: read 1 part: l_hand"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("warning: " + (dir / "hand.ini").string() + ":7:1: l_hand.Mapping"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("l_hand.slots: has 191 of the 192 slots"), std::string::npos) << out;
}

}  // namespace
}  // namespace periskin
