// The robot's eyes in a World, as the hosts run them: the stereo perception of a
// [perception] mode = "stereo" scene asks for eye pairs, the tick renders them through
// RenderedEyes (EyeRenderer on the headless EGL context, real llvmpipe images) and the
// OpenCV pipeline tracks the simulated ball with the believed eye poses.
#include "app/ui/eye_cameras.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "app/ui/headless.h"
#include "ball_in_sight.h"
#include "perception/stereo_perception.h"
#include "sim/scene.h"
#include "sim/world.h"

namespace periskin::app {
namespace {

HeadlessRenderer& gl() {
  static HeadlessRenderer renderer(false);
  return renderer;
}

// A stereo World (the eyes held still: no gaze) with an orange ball half a metre ahead
// of the eyes, 12 degrees below their axis, floating sideways at 5 cm/s.
struct BallRun {
  explicit BallRun(const std::string& extra = {})
      : world(parse_scene("[perception]\nmode = \"stereo\"\n[gaze]\nenabled = false\n" + extra,
                          "eyes.toml", RobotModel::icub_v2())),
        eyes(gl().renderer()) {
    world.set_eye_image_source(&eyes);
    EXPECT_TRUE(world.add_object(testing::ball_in_sight(world)).added());
  }
  Vec3 ball() const { return world.objects().at(0).pose.translation(); }

  World world;
  RenderedEyes eyes;
};

TEST(EyesGLTest, TheTickRendersTheEyesAndThePipelineTracksTheBall) {
  BallRun run;
  run.world.step_for(1.5);
  EXPECT_NEAR(static_cast<double>(run.world.counters().eye_pairs), 1.5 * 30, 1);
  EXPECT_EQ(run.eyes.pairs(), run.world.counters().eye_pairs);
  EXPECT_EQ(run.eyes.left().width, 320);
  EXPECT_EQ(run.eyes.left().height, 240);
  const auto* stereo = dynamic_cast<const StereoPerception*>(&run.world.perception());
  ASSERT_NE(stereo, nullptr);
  EXPECT_EQ(stereo->missed_pairs(), 0u);
  ASSERT_EQ(run.world.perceived_objects().size(), 1u);
  const TrackedObject& seen = run.world.perceived_objects()[0];
  EXPECT_LT((seen.position - run.ball()).norm(), 0.02);
  EXPECT_LT((seen.velocity - run.world.objects()[0].linear_velocity).norm(), 0.05);

  // Without an image source the eyes see nothing, and say so.
  BallRun blind;
  blind.world.set_eye_image_source(nullptr);
  blind.world.step_for(0.5);
  EXPECT_EQ(blind.world.counters().eye_pairs, 0u);
  EXPECT_TRUE(blind.world.perceived_objects().empty());
  EXPECT_GE(dynamic_cast<const StereoPerception&>(blind.world.perception()).missed_pairs(), 13u);
}

TEST(EyesGLTest, TheSameSeedGivesTheSameTrack) {
  BallRun a, b;
  a.world.step_for(1.0);
  b.world.step_for(1.0);
  ASSERT_EQ(a.world.perceived_objects().size(), 1u);
  ASSERT_EQ(b.world.perceived_objects().size(), 1u);
  EXPECT_EQ(a.world.perceived_objects()[0].position, b.world.perceived_objects()[0].position);
  EXPECT_EQ(a.world.perceived_objects()[0].velocity, b.world.perceived_objects()[0].velocity);
}

// Both cameras believed 3 cm higher than they are (camera y points down): the robot sees
// the ball 3 cm higher than it is.
TEST(EyesGLTest, ACameraErrorMovesWhatTheRobotSeesByTheImpliedOffset) {
  BallRun run("[belief.cameras]\nleft = [0.0, -0.03, 0.0]\nright = [0.0, -0.03, 0.0]\n");
  run.world.step_for(1.5);
  ASSERT_EQ(run.world.perceived_objects().size(), 1u);
  const Vec3 implied = run.world.true_eye_poses().left.linear() * Vec3(0, -0.03, 0);
  const Vec3 error = run.world.perceived_objects()[0].position - run.ball();
  EXPECT_LT((error - implied).norm(), 0.01) << error.transpose();
  EXPECT_GT(error.norm(), 0.02);
}

}  // namespace
}  // namespace periskin::app
