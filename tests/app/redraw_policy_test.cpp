// When the window draws and how long it may rest (no window: the policy alone).
#include <gtest/gtest.h>

#include "app/ui/window_loop.h"

namespace periskin::app {
namespace {

RedrawPolicy::Inputs at(double now, bool paused, bool at_rest = false, bool input = false) {
  RedrawPolicy::Inputs in;
  in.now = now;
  in.paused = paused;
  in.at_rest = at_rest;
  in.input = input;
  return in;
}

// Draws `in` when the policy says so; true when it did.
bool step(RedrawPolicy& p, const RedrawPolicy::Inputs& in) {
  if (!p.should_draw(in)) return false;
  p.drawn(in);
  return true;
}

TEST(RedrawPolicy, MovingWorldDrawsEveryFrameAndNeverWaits) {
  RedrawPolicy p;
  for (int i = 0; i < 100; ++i) {
    EXPECT_TRUE(step(p, at(i * 0.016, false)));
    EXPECT_EQ(p.wait_seconds(at(i * 0.016, false)), 0.0);
  }
}

TEST(RedrawPolicy, PausedDrawsOnlyOnInputAfterSettling) {
  RedrawPolicy p;
  int drawn = 0;
  for (int i = 0; i < 100; ++i) drawn += step(p, at(i * 0.1, true));
  EXPECT_EQ(drawn, RedrawPolicy::kSettleFrames);  // the first frames, then rest
  EXPECT_GT(p.wait_seconds(at(10.0, true)), 0.1);
  // Input: drawn, and a few frames after it (ImGui settles over a couple of frames).
  EXPECT_EQ(p.wait_seconds(at(10.0, true, false, true)), 0.0);
  EXPECT_TRUE(step(p, at(10.0, true, false, true)));
  drawn = 0;
  for (int i = 1; i < 50; ++i) drawn += step(p, at(10.0 + i * 0.1, true));
  EXPECT_EQ(drawn, RedrawPolicy::kSettleFrames - 1);
}

TEST(RedrawPolicy, AStatusMessageIsDrawnAndTakenDown) {
  RedrawPolicy p;
  for (int i = 0; i < 10; ++i) step(p, at(i * 0.1, true));
  RedrawPolicy::Inputs in = at(2.0, true);
  in.status_until = 3.0;  // a new message (e.g. "autosaved")
  EXPECT_TRUE(step(p, in));
  in.now = 2.5;
  EXPECT_FALSE(step(p, in));
  EXPECT_LE(p.wait_seconds(in), 0.52);  // wakes in time to take it down
  in.now = 3.01;
  EXPECT_TRUE(step(p, in));
  in.now = 3.5;
  EXPECT_FALSE(step(p, in));
}

TEST(RedrawPolicy, RunningAtRestRefreshesTheClockTwiceASecond) {
  RedrawPolicy p;
  int drawn = 0;
  for (int i = 0; i < 100; ++i) drawn += step(p, at(i * 0.1, false, true));  // 10 s
  EXPECT_GE(drawn, 19);
  EXPECT_LE(drawn, 24);
  // The loop still wakes often enough to step the World in small pieces.
  EXPECT_LE(p.wait_seconds(at(10.0, false, true)), RedrawPolicy::kRestWake);
}

}  // namespace
}  // namespace periskin::app
