// The margin of safety and reaching, headless and deterministic: the
// shipped demo scenes, each starting from a representation the project learned
// itself (assets/representations, scripts/train-demo-representations), run their
// test session of 20 approaches at 5-15 cm/s.
#include <gtest/gtest.h>

#include <cstdio>

#include "core/resources.h"
#include "sim/world.h"

namespace periskin {
namespace {

struct SessionResult {
  int approaches = 0;
  int touched = 0;       // pressed the skin
  int bumped = 0;        // hit the body where there is no skin
  int no_contact = 0;    // neither
  double closest = 1e9;  // smallest distance kept by the approaches that did not touch, m
};

SessionResult run_session(const std::string& scene_name,
                          std::optional<ControlMode> mode = std::nullopt) {
  SceneDescription d = load_scene(resource_file("scenes", scene_name), RobotModel::icub_v2());
  if (mode) d.control_mode = *mode;
  World w(d);
  w.step();
  for (int i = 0; i < 2000 && (w.shower().active || !w.objects().empty()); ++i) w.step_for(0.25);
  SessionResult r;
  for (const ApproachOutcome& a : w.approach_outcomes()) {
    ++r.approaches;
    r.touched += a.touched;
    r.bumped += a.bumped;
    if (!a.touched && !a.bumped) {
      ++r.no_contact;
      r.closest = std::min(r.closest, a.min_distance);
    }
  }
  std::printf(
      "[ %s, controller %s ] %d approaches: %d pressed the skin, %d hit the body; closest kept "
      "%.1f cm\n",
      scene_name.c_str(), std::string(to_string(w.controller().mode())).c_str(), r.approaches,
      r.touched, r.bumped, 100 * r.closest);
  return r;
}

TEST(ControlScenario, AvoidanceKeepsTheLeftForearmUntouched) {
  const SessionResult r = run_session("avoidance-left-forearm.toml");
  ASSERT_EQ(r.approaches, 20);
  EXPECT_GE(r.no_contact, 19);
  ::testing::Test::RecordProperty("closest_cm", std::to_string(100 * r.closest));
}

TEST(ControlScenario, AvoidanceKeepsTheRightPalmUntouched) {
  const SessionResult r = run_session("avoidance-right-palm.toml");
  ASSERT_EQ(r.approaches, 20);
  EXPECT_GE(r.no_contact, 19);
  ::testing::Test::RecordProperty("closest_cm", std::to_string(100 * r.closest));
}

// Reaching succeeds when the part makes contact with the object: on its taxels or,
// for the toy (a dumbbell), on the cover between them.
int contacts(const SessionResult& r) {
  return r.approaches - r.no_contact;
}

TEST(ControlScenario, ReachingTouchesWithTheLeftForearm) {
  const SessionResult r = run_session("reaching-left-forearm.toml");
  ASSERT_EQ(r.approaches, 20);
  EXPECT_GE(contacts(r), 18);
}

TEST(ControlScenario, ReachingTouchesWithTheRightPalm) {
  const SessionResult r = run_session("reaching-right-palm.toml");
  ASSERT_EQ(r.approaches, 20);
  EXPECT_GE(contacts(r), 18);
}

// Without the controller the very same approaches touch: the avoidance scenarios
// above could fail.
TEST(ControlScenario, WithTheControllerOffTheSameApproachesTouch) {
  for (const char* scene : {"avoidance-left-forearm.toml", "avoidance-right-palm.toml"}) {
    const SessionResult r = run_session(scene, ControlMode::Off);
    ASSERT_EQ(r.approaches, 20) << scene;
    EXPECT_GE(contacts(r), 18) << scene;
  }
}

}  // namespace
}  // namespace periskin
