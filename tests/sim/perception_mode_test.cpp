// The perception switched live between the oracle and the eyes (World::set_perception_mode,
// the GUI's Eyes panel): what was learned stays, each mode keeps its parameters, and the
// same switch at the same tick gives the same run. The eyes here have no host to render
// for them (no GL in sim): they see nothing, which is what tells the modes apart; the GL
// tests (tests/app/eyes_gui_test.cpp) switch with real eye images.
#include <gtest/gtest.h>

#include <memory>

#include "perception/oracle_perception.h"
#include "perception/stereo_perception.h"
#include "pps/pps_file.h"
#include "scripted_sources.h"
#include "sim/world.h"

namespace periskin {
namespace {

const RobotModel& robot() {
  static const RobotModel r = RobotModel::icub_v2();
  return r;
}

SceneDescription shower_scene(const std::string& extra = "") {
  SceneDescription d = parse_scene(extra, "switch.toml", robot());
  d.seed = 7;
  ShowerSpec s;
  s.request.count = 40;
  s.request.approach.part = SkinPartId::LeftForearm;
  d.showers.push_back(s);
  return d;
}

// Steps until `n` contacts have been learned from (bounded: 60 s).
void learn_until(World& w, std::uint64_t n) {
  for (int i = 0; i < 600 && w.counters().learned_events < n; ++i) w.step_for(0.1);
  ASSERT_GE(w.counters().learned_events, n) << "the shower taught nothing";
}

TEST(PerceptionMode, SwitchingKeepsWhatWasLearned) {
  World w(shower_scene());
  ASSERT_EQ(w.perception_mode(), PerceptionMode::Oracle);
  learn_until(w, 2);
  const std::string learned = format_representation(w.pps().representation());
  const std::uint64_t events = w.counters().learned_events;

  w.set_perception_mode(PerceptionMode::Stereo);
  EXPECT_EQ(w.perception_mode(), PerceptionMode::Stereo);
  EXPECT_EQ(w.perception().name(), "stereo");
  EXPECT_TRUE(w.perceived_objects().empty());
  EXPECT_EQ(format_representation(w.pps().representation()), learned);
  // Eyes with nothing to look through see nothing and learn nothing, however long.
  w.step_for(3.0);
  EXPECT_TRUE(w.perceived_objects().empty());
  EXPECT_EQ(w.counters().learned_events, events);
  EXPECT_EQ(format_representation(w.pps().representation()), learned);

  w.set_perception_mode(PerceptionMode::Oracle);
  EXPECT_EQ(w.perception().name(), "oracle");
  EXPECT_EQ(format_representation(w.pps().representation()), learned);
  learn_until(w, events + 2);  // and the oracle teaches on top of it
  EXPECT_GT(w.pps().representation().total_samples(), 0u);
  EXPECT_NE(format_representation(w.pps().representation()), learned);
}

TEST(PerceptionMode, TheSameModeAgainChangesNothing) {
  World w(shower_scene());
  w.step_for(1.0);
  const Perception* before = &w.perception();
  ASSERT_FALSE(w.perceived_objects().empty());
  w.set_perception_mode(PerceptionMode::Oracle);
  EXPECT_EQ(&w.perception(), before);
  EXPECT_FALSE(w.perceived_objects().empty());
}

// The eyes plugged in at 5 s do not count the 150 pairs before them as missed: their
// camera clock starts at their first tick.
TEST(PerceptionMode, EyesPluggedInLateMissOnlyThePairsAfterThem) {
  World w(shower_scene());
  w.step_for(5.0);
  w.set_perception_mode(PerceptionMode::Stereo);
  w.step_for(0.5);
  const auto& eyes = dynamic_cast<const StereoPerception&>(w.perception());
  EXPECT_GE(eyes.missed_pairs(), 14u);  // no host renders for them
  EXPECT_LE(eyes.missed_pairs(), 16u);
}

TEST(PerceptionMode, EachModeKeepsItsParameters) {
  World w(shower_scene("[perception]\nrate = 60\noffset = [0.0, 0.0, 0.05]\n"));
  auto oracle = [&] { return dynamic_cast<const OraclePerception&>(w.perception()).params(); };
  EXPECT_EQ(oracle().offset, Vec3(0, 0, 0.05));
  w.set_perception_mode(PerceptionMode::Stereo);
  EXPECT_DOUBLE_EQ(dynamic_cast<const StereoPerception&>(w.perception()).params().rate, 60);
  w.set_perception_mode(PerceptionMode::Oracle);
  EXPECT_EQ(oracle().offset, Vec3(0, 0, 0.05));
  EXPECT_DOUBLE_EQ(oracle().rate, 60);
  // The oracle's parameters last set are the ones it comes back with.
  OracleParams p = oracle();
  p.position_noise = 0.01;
  w.set_perception_params(p);
  w.set_perception_mode(PerceptionMode::Stereo);
  w.set_perception_mode(PerceptionMode::Oracle);
  EXPECT_DOUBLE_EQ(oracle().position_noise, 0.01);
}

// A scene that starts with the eyes switches to the oracle and back.
TEST(PerceptionMode, AStereoSceneSwitchesToTheOracle) {
  World w(shower_scene("[perception]\nmode = \"stereo\"\n"));
  ASSERT_EQ(w.perception_mode(), PerceptionMode::Stereo);
  w.step_for(1.0);
  EXPECT_TRUE(w.perceived_objects().empty());
  w.set_perception_mode(PerceptionMode::Oracle);
  w.step_for(0.1);
  EXPECT_FALSE(w.perceived_objects().empty()) << "the oracle sees the shower's object";
}

// Any other perception (a robot's own visual events) has no mode to switch.
TEST(PerceptionMode, ARobotsPerceptionHasNoModeToSwitch) {
  World w(shower_scene());
  w.set_perception(std::make_unique<testing::ScriptedPerception>());
  EXPECT_FALSE(w.perception_mode().has_value());
  EXPECT_THROW(w.set_perception_mode(PerceptionMode::Stereo), Error);
  EXPECT_EQ(w.perception().name(), "scripted");
}

// Two runs of one scene and seed with the same switches at the same ticks end alike; the
// switch is no no-op: while the eyes are blind, the run learns less than one that keeps
// the oracle.
TEST(PerceptionMode, TheSameSwitchAtTheSameTickGivesTheSameRun) {
  auto run = [](bool switching) {
    World w(shower_scene());
    for (int tick = 0; tick < 20000; ++tick) {
      if (switching && tick == 3000) w.set_perception_mode(PerceptionMode::Stereo);
      if (switching && tick == 12000) w.set_perception_mode(PerceptionMode::Oracle);
      w.step();
    }
    return std::make_pair(format_representation(w.pps().representation()),
                          w.counters().learned_events);
  };
  const auto a = run(true), b = run(true), kept = run(false);
  EXPECT_EQ(a.first, b.first);
  EXPECT_EQ(a.second, b.second);
  EXPECT_LT(a.second, kept.second);
}

}  // namespace
}  // namespace periskin
