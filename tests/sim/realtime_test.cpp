#include "sim/realtime.h"

#include <gtest/gtest.h>

#include "sim/world.h"

namespace periskin {
namespace {

World make_world() {
  return World(RobotModel::icub_v2(), SkinModel(), 1);
}

TEST(RealtimeStepper, RunsWallTimeTimesSpeed) {
  World w = make_world();
  RealtimeStepper s;
  s.set_speed(2.0);
  // Budget large enough that the ticks always complete (the count is what is tested).
  const int ticks = s.advance(w, 0.05, 1e9);
  EXPECT_EQ(ticks, 100);
  EXPECT_NEAR(w.time(), 0.1, 1e-9);
  EXPECT_NEAR(s.achieved_speed(), 2.0, 1e-9);
}

// A slow window (a software-GL frame of half a second) does not slow the simulation:
// every frame's wall time is simulated at the target speed.
TEST(RealtimeStepper, KeepsItsSpeedAtAFewFramesASecond) {
  World w = make_world();
  RealtimeStepper s;
  for (int frame = 0; frame < 4; ++frame) EXPECT_EQ(s.advance(w, 0.5, 1e9), 500);
  EXPECT_NEAR(w.time(), 2.0, 1e-9);
  EXPECT_NEAR(s.achieved_speed(), 1.0, 1e-9);
  // A stall of ten seconds (a window dragged) is not caught up: one second of it.
  s.advance(w, 10.0, 1e9);
  EXPECT_NEAR(w.time(), 3.0, World::kTimeStep + 1e-9);
  const double before = w.time();
  s.advance(w, 0.01, 1e9);  // nothing owed from the stall any more
  EXPECT_NEAR(w.time() - before, 0.01, 1e-9);
}

TEST(RealtimeStepper, CarriesFractionsOfATick) {
  World w = make_world();
  RealtimeStepper s;
  s.set_speed(0.1);
  int total = 0;
  for (int i = 0; i < 100; ++i) total += s.advance(w, 0.001, 1e9);  // 0.1 s wall at 0.1x
  EXPECT_EQ(total, 10);
}

TEST(RealtimeStepper, PauseAndSingleStep) {
  World w = make_world();
  RealtimeStepper s;
  s.toggle_pause();
  EXPECT_TRUE(s.paused());
  EXPECT_EQ(s.advance(w, 0.1, 1e9), 0);
  EXPECT_EQ(s.achieved_speed(), 0.0);
  s.request_step();
  EXPECT_EQ(s.advance(w, 0.1, 1e9), 1);
  EXPECT_EQ(w.ticks(), 1u);
}

TEST(RealtimeStepper, SpeedStepsAndClamps) {
  RealtimeStepper s;
  s.faster();
  EXPECT_EQ(s.speed(), 2.0);
  s.slower();
  s.slower();
  EXPECT_EQ(s.speed(), 0.5);
  s.set_speed(100);
  EXPECT_EQ(s.speed(), RealtimeStepper::kMaxSpeed);
  s.set_speed(0);
  EXPECT_EQ(s.speed(), RealtimeStepper::kMinSpeed);
  s.slower();
  EXPECT_EQ(s.speed(), RealtimeStepper::kMinSpeed);
}

}  // namespace
}  // namespace periskin
