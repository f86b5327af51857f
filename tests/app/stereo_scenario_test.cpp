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
//
// The margin of safety through the eyes with a camera error (StereoAvoidanceGLTest): the
// representation the robot learned through eyes whose cameras sit 3 cm from where it
// believes them (400 approaches, the paper's training: scenes/train-eyes-camera-error.toml,
// assets/representations/eyes-camera-error.pps, scripts/train-demo-representations), its
// peak against the oracle's on the very same approaches (eyes-oracle.pps), and the
// avoidance of scenes/stereo-avoidance-camera-error.toml, perceived by the same eyes.
// PERISKIN_SCENARIO_SEEDS=N runs the sessions on the scene's seed and the N - 1 after it
// (scripts/eyes-scenario-seeds).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "app/ui/eye_cameras.h"
#include "app/ui/headless.h"
#include "core/resources.h"
#include "pps/pps_file.h"
#include "perception/stereo_perception.h"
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
  explicit ScenarioRun(const SceneDescription& scene) : world(scene), eyes(gl().renderer()) {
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

// A part's representation as one: every virtual taxel's counts added.
Representation pooled(const PartRepresentation& part) {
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

Representation pooled(const World& w) {
  return pooled(w.pps().part(*w.part_index(SkinPartId::LeftForearm)));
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

// The implied shifts averaged over what `part` learned (each taxel weighted by its positive
// examples): where the pooled curve's peak moves to.
double weighted_shift(const PartRepresentation& part, const std::map<int, double>& shifts) {
  double weighted = 0, weight = 0;
  for (int k = 0; k < part.size(); ++k) {
    const double w = double(positives(part.representation(k)));
    weighted += w * shifts.at(part.ids()[std::size_t(k)]);
    weight += w;
  }
  return weight > 0 ? weighted / weight : 0;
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
  ASSERT_GT(eyes.world.counters().learned_events, 0u);
  const double expected = weighted_shift(
      eyes.world.pps().part(*eyes.world.part_index(SkinPartId::LeftForearm)), shifts);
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

// ---- The margin of safety through the eyes with a camera error ---------------------------

const Vec3 kCameraOffset(0, -0.03, 0);  // both eyes, camera frame: as in the scenes

SceneDescription avoidance_scene() {
  return load_scene(resource_file("scenes", "stereo-avoidance-camera-error.toml"), robot());
}

// How many seeds a session runs on: PERISKIN_SCENARIO_SEEDS, else 1.
int seed_count() {
  const char* v = std::getenv("PERISKIN_SCENARIO_SEEDS");
  const int n = v ? std::atoi(v) : 1;
  return n >= 1 && n <= 100 ? n : 1;
}

struct AvoidanceSession : ApproachTally {
  int unseen = 0;  // approaches during which the eyes never reported the object
};

// One session through the eyes; prints a line for scripts/eyes-scenario-seeds.
AvoidanceSession avoid(SceneDescription d, std::optional<ControlMode> mode) {
  if (mode) d.control_mode = *mode;
  ScenarioRun run(d);
  World& w = run.world;
  std::vector<bool> seen;  // per approach: the eyes reported an object while it was out
  w.step();
  for (int i = 0; i < 100000 && (w.shower().active || !w.objects().empty()); ++i) {
    w.step_for(0.02);
    const int n = w.shower().started;
    if (n > static_cast<int>(seen.size())) seen.resize(std::size_t(n), false);
    if (n > 0 && !w.objects().empty() && !w.perceived_objects().empty())
      seen[std::size_t(n - 1)] = true;
  }
  EXPECT_FALSE(w.shower().active) << "the session did not finish";
  AvoidanceSession r;
  static_cast<ApproachTally&>(r) = tally(w.approach_outcomes());
  for (bool s : seen) r.unseen += !s;
  const StereoCounters& c =
      dynamic_cast<const StereoPerception&>(w.perception()).pipeline().counters();
  std::printf("[ eyes avoidance seed %llu, controller %s ] %d approaches: %d pressed the skin, "
              "%d hit the body, %d no contact; closest kept %.1f cm; %d never seen; tracks %llu "
              "started, %llu lost\n",
              static_cast<unsigned long long>(d.seed),
              std::string(to_string(w.controller().mode())).c_str(), r.approaches, r.touched,
              r.bumped, r.no_contact, r.no_contact > 0 ? 100 * r.closest : 0.0, r.unseen,
              static_cast<unsigned long long>(c.tracks_started),
              static_cast<unsigned long long>(c.tracks_lost));
  return r;
}

template <typename Check>
void on_each_seed(std::optional<ControlMode> mode, Check check) {
  const SceneDescription base = avoidance_scene();
  for (int k = 0; k < seed_count(); ++k) {
    SceneDescription d = base;
    d.seed = base.seed + static_cast<std::uint64_t>(k);
    SCOPED_TRACE("seed " + std::to_string(d.seed));
    check(avoid(d, mode));
  }
}

// The representation the session starts from was learned through the same eyes with the
// same camera error, in the paper's setting, only the left forearm learning.
TEST(StereoAvoidanceGLTest, TheSessionStartsFromWhatTheEyesLearnedWithTheError) {
  const SceneDescription d = avoidance_scene();
  EXPECT_EQ(d.perception_mode, PerceptionMode::Stereo);
  const World w(d);
  EXPECT_EQ(w.belief().left_camera_error.translation(), kCameraOffset);
  EXPECT_EQ(w.belief().right_camera_error.translation(), kCameraOffset);
  const PpsParams& p = w.pps().params();
  EXPECT_EQ(p.modality, Modality::D1);
  EXPECT_EQ(p.rf.preset, RfPreset::Original);
  EXPECT_EQ(p.fields, TaxelFields::Virtual);
  EXPECT_EQ(p.normalisation, Normalisation::PeakOne);
  EXPECT_DOUBLE_EQ(p.threshold, 0.4);
  EXPECT_FALSE(w.learning());
  EXPECT_GE(positives(pooled(w)), 1000u);
}

// The taxels of `part` whose normal has a component along `seen_offset` of sign `side`,
// their counts added.
Representation pooled_side(const PartRepresentation& part, const World& w, const Vec3& seen_offset,
                           int side) {
  const SkinPart& skin = w.skin().parts()[*w.part_index(SkinPartId::LeftForearm)];
  Representation out(part.representation(0).params());
  std::vector<std::uint32_t> pos(std::size_t(out.bin_count()), 0), neg = pos;
  for (int k = 0; k < part.size(); ++k) {
    const Taxel* t = skin.taxel_at_slot(part.ids()[std::size_t(k)]);
    if (!t || side * w.taxel_normal(skin, *t).dot(seen_offset) <= 0) continue;
    for (int b = 0; b < out.bin_count(); ++b) {
      pos[std::size_t(b)] += part.representation(k).positive_counts()[std::size_t(b)];
      neg[std::size_t(b)] += part.representation(k).negative_counts()[std::size_t(b)];
    }
  }
  out.set_counts(pos, neg);
  return out;
}

BodyRepresentation shipped(const std::string& name) {
  return load_representation(resource_file("assets", "representations/" + name + ".pps"));
}

// Learned through exact eyes in 400 approaches, the forearm's curve peaks where the oracle's
// does on the very same approaches, within one bin.
TEST(StereoAvoidanceGLTest, ExactEyesLearnThePeakTheOracleLearns) {
  const BodyRepresentation eyes = shipped("eyes-exact"), oracle = shipped("eyes-oracle");
  const PartRepresentation* e = eyes.find("l_forearm");
  const PartRepresentation* o = oracle.find("l_forearm");
  ASSERT_TRUE(e && o);
  const double seen = peak(pooled(*e)), truth = peak(pooled(*o));
  std::printf("400 approaches: the forearm's pooled curve peaks at %+.1f cm through exact eyes "
              "(%llu positives), %+.1f cm with the oracle (%llu)\n",
              100 * seen, static_cast<unsigned long long>(positives(pooled(*e))), 100 * truth,
              static_cast<unsigned long long>(positives(pooled(*o))));
  EXPECT_GE(positives(pooled(*e)), 2000u);
  EXPECT_LE(std::abs(seen - truth), kBin);
}

// With the error the curves move by the offset it implies, against the same eyes without it
// on the very same approaches. The eyes see every object |offset| from where it is; D is
// measured from the taxel to the object's near side, so an object touching a taxel is seen
// |offset| from it: outside the skin where the offset points out of it (D = +|offset|),
// inside where it points in. With the head turned down to the forearm the offset lies
// across the forearm, out of the skin the eyes face and into the far side, so the two sides
// are pooled apart. On the side it points out of, the touches are seen beyond the skin and
// the curve peaks there: that peak is judged. On the other the touches are seen 3 cm inside
// the skin, apart from the approach (which is never seen nearer than the offset's part
// across the normal), and that curve's peak falls on its flat top or on the touches by a
// few percent: it is printed, not judged.
TEST(StereoAvoidanceGLTest, TheCameraErrorMovesThePeakByTheImpliedOffset) {
  const BodyRepresentation with = shipped("eyes-camera-error"), without = shipped("eyes-exact"),
                           oracle = shipped("eyes-oracle");
  const PartRepresentation* s = with.find("l_forearm");
  const PartRepresentation* x = without.find("l_forearm");
  const PartRepresentation* o = oracle.find("l_forearm");
  ASSERT_TRUE(s && x && o);
  const World w(avoidance_scene());  // the head and eyes as they were while it learned
  const Vec3 seen_offset = w.true_eye_poses().left.linear() * kCameraOffset;
  for (int side : {+1, -1}) {
    const Representation a = pooled_side(*s, w, seen_offset, side);
    const Representation b = pooled_side(*x, w, seen_offset, side);
    const double expected = side * seen_offset.norm();
    const double with_error = peak(a), exact = peak(b);
    std::printf("the taxels the offset points %s of: peak %+.1f cm with the camera error (%llu "
                "positives), %+.1f cm without (%llu), %+.1f cm with the oracle; implied shift "
                "%+.1f cm, seen %+.1f cm\n",
                side > 0 ? "out" : "into", 100 * with_error,
                static_cast<unsigned long long>(positives(a)), 100 * exact,
                static_cast<unsigned long long>(positives(b)),
                100 * peak(pooled_side(*o, w, seen_offset, side)), 100 * expected,
                100 * (with_error - exact));
    EXPECT_GE(positives(a), 500u);
    if (side > 0) {
      EXPECT_LE(std::abs(with_error - exact - expected), kBin);
    }
  }
}

TEST(StereoAvoidanceGLTest, AvoidanceThroughTheEyesKeepsTheForearmUntouched) {
  on_each_seed(std::nullopt, [](const AvoidanceSession& r) {
    ASSERT_EQ(r.approaches, 20);
    EXPECT_GE(r.no_contact, 19);
  });
}

// Without the controller the very same approaches touch: the check above could fail.
TEST(StereoAvoidanceGLTest, WithTheControllerOffTheSameApproachesTouch) {
  on_each_seed(ControlMode::Off, [](const AvoidanceSession& r) {
    ASSERT_EQ(r.approaches, 20);
    EXPECT_GE(r.approaches - r.no_contact, 19);
  });
}

}  // namespace
}  // namespace periskin::app
