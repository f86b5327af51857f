// Learning through the robot's own eyes, headless and deterministic (StereoScenarioGLTest):
// the World of a stereo scene renders its eye pairs through RenderedEyes (EGL, llvmpipe),
// the OpenCV pipeline tracks the experimenter's ball, and the skin learns from what the
// eyes saw. The same approaches (same scene and seed: the eyes draw nothing from the
// World's generator) are run with the oracle, so the representations can be compared.
//
// The approaches come at virtual taxels of the left forearm the eyes see (kSeenSlots,
// as in scenes/stereo-learn-left-forearm.toml): an object that comes from under the
// arm is hidden by it, and the robot cannot learn from what it never sees. The [pps]
// setting is stated in the scene text: the paper's (the 2015 receptive fields, fields
// on the virtual taxels, curves normalised to their peak).
//
// A taxel learns from only a few of 16 approaches, and its curve's peak wanders over the
// flat top such few events give; the part's curve (every virtual taxel's counts added)
// has a peak that holds, and is what is compared. The per-taxel peaks are printed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "app/ui/eye_cameras.h"
#include "app/ui/headless.h"
#include "pps/single_taxel_model.h"
#include "sim/scene.h"
#include "sim/world.h"

namespace periskin::app {
namespace {

HeadlessRenderer& gl() {
  static HeadlessRenderer renderer(false);
  return renderer;
}

const RobotModel& robot() {
  static const RobotModel r = RobotModel::icub_v2();
  return r;
}

// The head turned down to the left forearm, held still (no gaze), as in the shipped
// stereo scenes.
const char* const kHead = R"(
[robot]
posture = "home"
[robot.joints]
neck_pitch = -30
neck_yaw = 25
eyes_tilt = -20
[gaze]
enabled = false
)";

const char* const kPaperPps = R"(
[pps]
modality = "1D"
threshold = 0.4
rf = "original"
fields = "virtual"
normalisation = "peak_one"
)";

const char* const kSeenSlots = "[3, 15, 27, 39, 195, 207, 231, 267, 291, 303, 339, 351]";

const char* const kCameraError = R"(
[belief.cameras]
left = [0.0, -0.03, 0.0]
right = [0.0, -0.03, 0.0]
)";

std::string learning_scene(const std::string& mode, int approaches, const std::string& extra,
                           const std::string& slots = kSeenSlots) {
  return std::string("[scene]\nseed = 11\n") + kHead + kPaperPps + "[perception]\nmode = \"" +
         mode + "\"\n" + extra +
         "[[showers]]\npart = \"l_forearm\"\ncount = " + std::to_string(approaches) +
         "\nslots = " + slots +
         "\nspeed = [0.05, 0.15]\nspread = 0.02\nshape = \"sphere\"\nsize = 0.02\n"
         "color = [0.2, 0.55, 0.95]\n";
}

// A World on a scene, with the eyes rendered when it looks through them.
struct ScenarioRun {
  explicit ScenarioRun(const std::string& scene_text)
      : world(parse_scene(scene_text, "stereo-scenario.toml", robot())), eyes(gl().renderer()) {
    world.set_eye_image_source(&eyes);
  }
  // Until the shower is over (bounded).
  void shower() {
    world.step();
    for (int i = 0; i < 4000 && (world.shower().active || !world.objects().empty()); ++i)
      world.step_for(0.25);
    ASSERT_FALSE(world.shower().active) << "the shower did not finish";
  }
  World world;
  RenderedEyes eyes;
};

constexpr double kBin = 0.015;  // m: d_range [-0.1, 0.2] in 20 bins

// D where a virtual taxel's learned curve peaks (fine grid over the range).
double peak(const Representation& r) {
  std::vector<double> grid, curve;
  for (int i = 0; i <= 300; ++i) {
    const double d = -0.1 + 0.3 * i / 300.0;
    grid.push_back(d);
    curve.push_back(r.smoothed(d));
  }
  return peak_position(grid, curve);
}

std::uint64_t positives(const Representation& r) {
  std::uint64_t n = 0;
  for (auto c : r.positive_counts()) n += c;
  return n;
}

// Per virtual taxel of the left forearm that learned at least `min_positive` positive
// examples: where its curve peaks.
std::map<int, double> peaks(const World& w, std::uint64_t min_positive) {
  const PartRepresentation& part = w.pps().part(*w.part_index(SkinPartId::LeftForearm));
  std::map<int, double> out;
  for (int k = 0; k < part.size(); ++k)
    if (positives(part.representation(k)) >= min_positive)
      out[part.ids()[std::size_t(k)]] = peak(part.representation(k));
  return out;
}

// The left forearm's representation as one: every virtual taxel's counts added.
Representation pooled(const World& w) {
  const PartRepresentation& part = w.pps().part(*w.part_index(SkinPartId::LeftForearm));
  Representation out(part.representation(0).params());
  std::vector<std::uint32_t> pos(std::size_t(out.bin_count()), 0), neg = pos;
  for (int k = 0; k < part.size(); ++k)
    for (int b = 0; b < out.bin_count(); ++b) {
      pos[std::size_t(b)] += part.representation(k).positive_counts()[std::size_t(b)];
      neg[std::size_t(b)] += part.representation(k).negative_counts()[std::size_t(b)];
    }
  out.set_counts(pos, neg);
  return out;
}

// The learned curves of the taxels that learned enough in both runs, side by side.
struct Comparison {
  int compared = 0;
  int within_one_bin = 0;
};
Comparison compare(const std::map<int, double>& a, const std::map<int, double>& b,
                   const std::map<int, double>& expected_shift, const char* what) {
  Comparison c;
  for (const auto& [id, pa] : a) {
    const auto it = b.find(id);
    if (it == b.end()) continue;
    const auto shift = expected_shift.find(id);
    const double expected = shift == expected_shift.end() ? 0.0 : shift->second;
    const double miss = std::abs(pa - it->second - expected);
    std::printf("  %s taxel %3d: peak %+6.1f cm, reference %+6.1f cm, expected shift %+5.1f cm\n",
                what, id, 100 * pa, 100 * it->second, 100 * expected);
    ++c.compared;
    c.within_one_bin += miss <= kBin + 1e-9;
  }
  return c;
}

constexpr int kLearningApproaches = 16;
constexpr std::uint64_t kMinPositives = 5;

TEST(StereoScenarioGLTest, LearningThroughTheEyesPeaksWhereTheOracleDoes) {
  ScenarioRun eyes(learning_scene("stereo", kLearningApproaches, ""));
  eyes.shower();
  ScenarioRun oracle(learning_scene("oracle", kLearningApproaches, ""));
  oracle.shower();
  // The very same approaches.
  ASSERT_EQ(eyes.world.approach_outcomes().size(), oracle.world.approach_outcomes().size());
  for (std::size_t i = 0; i < eyes.world.approach_outcomes().size(); ++i) {
    EXPECT_EQ(eyes.world.approach_outcomes()[i].slot, oracle.world.approach_outcomes()[i].slot);
    EXPECT_EQ(eyes.world.approach_outcomes()[i].touched, oracle.world.approach_outcomes()[i].touched);
  }
  const WorldCounters& e = eyes.world.counters();
  const WorldCounters& o = oracle.world.counters();
  std::printf("contacts %llu: learned through the eyes %llu (unseen %llu), by the oracle %llu\n",
              static_cast<unsigned long long>(e.contacts),
              static_cast<unsigned long long>(e.learned_events),
              static_cast<unsigned long long>(e.unseen_touches),
              static_cast<unsigned long long>(o.learned_events));
  EXPECT_GE(o.learned_events, 10u);
  // Most contacts the oracle learns from, the eyes learn from too (the others came from
  // where the eyes did not see them).
  EXPECT_GE(4 * e.learned_events, 3 * o.learned_events);
  const double seen = peak(pooled(eyes.world)), truth = peak(pooled(oracle.world));
  std::printf("the left forearm's pooled curve peaks at %+.1f cm through the eyes, %+.1f cm with "
              "the oracle\n", 100 * seen, 100 * truth);
  EXPECT_LE(std::abs(seen - truth), kBin);
  // Taxel by taxel (a few events each: reported, not judged).
  const Comparison c =
      compare(peaks(eyes.world, kMinPositives), peaks(oracle.world, kMinPositives), {}, "eyes");
  std::printf("%d of %d taxels within one bin\n", c.within_one_bin, c.compared);
}

// The offset a camera error gives what the eyes see, along each virtual taxel's normal:
// where its peak moves to.
std::map<int, double> implied_shifts(const World& w, const Vec3& camera_offset) {
  const std::size_t p = *w.part_index(SkinPartId::LeftForearm);
  const SkinPart& part = w.skin().parts()[p];
  const Vec3 seen_offset = w.true_eye_poses().left.linear() * camera_offset;
  std::map<int, double> out;
  for (int vid : w.pps().virtual_ids(p))
    if (const Taxel* t = part.taxel_at_slot(vid)) out[vid] = w.taxel_normal(part, *t).dot(seen_offset);
  return out;
}

// Three neighbouring taxels facing the eyes, whose normals see about the same offset.
const char* const kFrontSlots = "[267, 291, 303]";

TEST(StereoScenarioGLTest, ACameraErrorMovesThePeakByTheImpliedOffset) {
  ScenarioRun eyes(learning_scene("stereo", kLearningApproaches, kCameraError, kFrontSlots));
  eyes.shower();
  ScenarioRun exact(learning_scene("stereo", kLearningApproaches, "", kFrontSlots));
  exact.shower();
  ScenarioRun oracle(learning_scene("oracle", kLearningApproaches, "", kFrontSlots));
  oracle.shower();
  const std::map<int, double> shifts = implied_shifts(eyes.world, Vec3(0, -0.03, 0));
  // The pooled curve's peak moves by the implied shifts averaged over what was learned.
  const PartRepresentation& part =
      eyes.world.pps().part(*eyes.world.part_index(SkinPartId::LeftForearm));
  double weighted = 0, weight = 0;
  for (int k = 0; k < part.size(); ++k) {
    const double w = double(positives(part.representation(k)));
    weighted += w * shifts.at(part.ids()[std::size_t(k)]);
    weight += w;
  }
  ASSERT_GT(weight, 0);
  const double expected = weighted / weight;
  const double seen = peak(pooled(eyes.world)), without = peak(pooled(exact.world));
  std::printf("camera error: pooled peak %+.1f cm, %+.1f cm without the error (the oracle's "
              "%+.1f cm), implied shift %+.1f cm; learned %llu, %llu without (oracle %llu)\n",
              100 * seen, 100 * without, 100 * peak(pooled(oracle.world)), 100 * expected,
              static_cast<unsigned long long>(eyes.world.counters().learned_events),
              static_cast<unsigned long long>(exact.world.counters().learned_events),
              static_cast<unsigned long long>(oracle.world.counters().learned_events));
  EXPECT_GT(expected, kBin) << "the offset must move the peak by more than a bin to be seen";
  EXPECT_LE(std::abs(seen - without - expected), kBin);
  const Comparison c =
      compare(peaks(eyes.world, kMinPositives), peaks(exact.world, kMinPositives), shifts, "error");
  std::printf("%d of %d taxels moved by their implied shift within one bin\n", c.within_one_bin,
              c.compared);
}

}  // namespace
}  // namespace periskin::app
