// The GUI side of the robot's eyes, on the headless EGL context with real llvmpipe eye
// images: the Eyes panel's textures are uploaded only when a new pair arrived, the panel
// has pairs rendered on demand while the oracle perceives (at the oracle's rate, only while
// it is open), the live switch between the oracle and the eyes tracks with real images and
// is deterministic, and the goldens of the panel and of the ghosts in the 3D view.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "app/ui/app_state.h"
#include "app/ui/eye_cameras.h"
#include "app/ui/headless.h"
#include "ball_in_sight.h"
#include "app/ui/user_actions.h"
#include "core/resources.h"
#include "perception/stereo_perception.h"
#include "render/screenshot_check.h"
#include "sim/view_ghosts.h"

namespace periskin::app {
namespace {

// One EGL context and ImGui context for the whole program.
HeadlessRenderer& gl() {
  static HeadlessRenderer renderer(true);
  return renderer;
}

const RobotModel& robot() {
  static const RobotModel r = RobotModel::icub_v2();
  return r;
}

// A World (the eyes held still: no gaze) with an orange ball half a metre ahead of the
// eyes, 12 degrees below their axis, floating sideways at 5 cm/s; the window's eyes.
struct BallApp {
  explicit BallApp(const char* mode)
      : state(AppState::from_scene(parse_scene(
            std::string("[perception]\nmode = \"") + mode + "\"\n[gaze]\nenabled = false\n",
            "eyes.toml", robot()))),
        eyes(gl().renderer()) {
    state.world->set_eye_image_source(&eyes);
    state.ui.quality.reset(QualityChoice::Fast, true);
    EXPECT_TRUE(state.world->add_object(testing::ball_in_sight(*state.world)).added());
  }
  ~BallApp() { state.world->set_eye_image_source(nullptr); }
  Vec3 ball() const { return state.world->objects().at(0).pose.translation(); }
  // Small and fast: what is tested is what the panel uploads and renders, not the look.
  void frame() { gl().draw(state, 960, 540); }

  AppState state;
  RenderedEyes eyes;
};

Image texture_pixels(unsigned name, int width, int height) {
  Image img(width, height);
  glBindTexture(GL_TEXTURE_2D, name);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, img.rgba.data());
  glBindTexture(GL_TEXTURE_2D, 0);
  return img;
}

// Frames at 4x the camera rate: a pair every fourth frame, uploaded once, and the textures
// hold exactly the last pair the pipeline saw.
TEST(EyesPanelGLTest, TheTexturesAreUploadedOnlyWhenANewPairArrived) {
  BallApp app("stereo");
  app.state.ui.eyes_panel = true;
  std::set<std::uint64_t> serials;
  const int frames = 24;
  for (int i = 0; i < frames; ++i) {
    app.state.world->step_for(0.008);
    app.frame();
    serials.insert(app.eyes.serial());
  }
  const EyeTextures& tex = app.eyes.textures();
  EXPECT_EQ(tex.gate().uploads(), serials.size());
  EXPECT_GE(tex.gate().uploads(), 5u);
  EXPECT_LE(tex.gate().uploads(), static_cast<std::size_t>(frames / 3));
  EXPECT_EQ(tex.gate().held(), app.eyes.serial());
  EXPECT_FALSE(app.eyes.on_demand());  // the perception asked for these pairs
  ASSERT_EQ(tex.width(), 320);
  EXPECT_EQ(texture_pixels(tex.left(), 320, 240).rgba, app.eyes.left().rgba);
  EXPECT_EQ(texture_pixels(tex.right(), 320, 240).rgba, app.eyes.right().rgba);

  // Closed, the panel uploads nothing, however many pairs come.
  app.state.ui.eyes_panel = false;
  const std::uint64_t uploads = tex.gate().uploads();
  for (int i = 0; i < 8; ++i) {
    app.state.world->step_for(0.02);
    app.frame();
  }
  EXPECT_GT(app.eyes.serial(), *tex.gate().held());
  EXPECT_EQ(app.eyes.textures().gate().uploads(), uploads + 1);  // the call itself uploads the last
}

// While the oracle perceives, nothing asks for eye pairs: the open panel has them rendered
// at the oracle's rate (30 Hz of simulated time), on a change of view while paused, and
// never while it is closed.
TEST(EyesPanelGLTest, WhileTheOraclePerceivesThePanelRendersItsOwnPairs) {
  BallApp app("oracle");
  app.state.ui.eyes_panel = false;
  for (int i = 0; i < 5; ++i) {
    app.state.world->step_for(0.01);
    app.frame();
  }
  EXPECT_EQ(app.eyes.serial(), 0u);
  app.state.ui.eyes_panel = true;
  for (int i = 0; i < 50; ++i) {
    app.state.world->step_for(0.01);
    app.frame();
  }
  EXPECT_GE(app.eyes.serial(), 15u);  // 0.5 s at 30 Hz
  EXPECT_LE(app.eyes.serial(), 17u);
  EXPECT_TRUE(app.eyes.on_demand());
  EXPECT_EQ(app.eyes.pairs(), 0u);
  EXPECT_EQ(app.state.world->counters().eye_pairs, 0u);
  // Paused: the first frame shows the view as it is now (the ball moved since the last
  // camera time), the next ones find the same view and render nothing; a turn of the head
  // is a new view.
  const std::uint64_t running = app.eyes.serial();
  app.frame();
  EXPECT_LE(app.eyes.serial(), running + 1);
  EXPECT_EQ(app.eyes.stamp(), app.state.world->time());
  const std::uint64_t paused = app.eyes.serial();
  for (int i = 0; i < 4; ++i) app.frame();
  EXPECT_EQ(app.eyes.serial(), paused);
  JointVector q = app.state.world->joints();
  q[kNeckYaw] += deg2rad(5);
  app.state.world->set_joints(q, World::Motion::Teleport);
  app.frame();
  EXPECT_EQ(app.eyes.serial(), paused + 1);
  app.frame();
  EXPECT_EQ(app.eyes.serial(), paused + 1);
}

// The oracle, then the eyes from 0.3 s (V): with real images they find the ball and track
// it; two runs with the switch at the same tick give the same track; back to the oracle,
// the objects carry the simulation's ids again.
TEST(EyesPanelGLTest, TheLiveSwitchToTheEyesTracksAndIsDeterministic) {
  auto run = [] {
    BallApp app("oracle");
    app.state.world->step_for(0.3);
    EXPECT_EQ(app.state.world->perceived_objects().size(), 1u);
    toggle_perception_mode(app.state, 0.0);
    EXPECT_EQ(app.state.world->perception_mode(), PerceptionMode::Stereo);
    EXPECT_TRUE(app.state.world->perceived_objects().empty());
    app.state.world->step_for(1.2);
    const auto& eyes = dynamic_cast<const StereoPerception&>(app.state.world->perception());
    EXPECT_EQ(eyes.missed_pairs(), 0u);
    EXPECT_NEAR(static_cast<double>(eyes.pairs()), 1.2 * 30, 1);
    EXPECT_EQ(app.state.world->perceived_objects().size(), 1u);
    std::vector<TrackedObject> seen = app.state.world->perceived_objects();
    if (!seen.empty()) {
      EXPECT_LT((seen[0].position - app.ball()).norm(), 0.02);
    }
    toggle_perception_mode(app.state, 0.0);
    app.state.world->step_for(0.05);
    EXPECT_EQ(app.state.world->perception_mode(), PerceptionMode::Oracle);
    EXPECT_EQ(app.state.world->perceived_objects().at(0).id, app.state.world->objects().at(0).id);
    return seen;
  };
  const std::vector<TrackedObject> a = run(), b = run();
  ASSERT_EQ(a.size(), 1u);
  ASSERT_EQ(b.size(), 1u);
  EXPECT_EQ(a[0].position, b[0].position);
  EXPECT_EQ(a[0].velocity, b[0].velocity);
}

// The goldens: a scene's run with the window's eyes, then the frame a user would see at
// 1280 x 720, compared as the other GUI goldens are (no channel off by more than 64, at most
// 0.5% of the pixels off by more than 8).
struct EyesShot {
  AppState state;
  RenderedEyes eyes;
  explicit EyesShot(const char* scene)
      : state(AppState::load(resource_file("scenes", scene))), eyes(gl().renderer()) {
    state.world->set_eye_image_source(&eyes);
  }
  ~EyesShot() { state.world->set_eye_image_source(nullptr); }
};

// The Eyes panel 2.5 s into the stereo shower: the first ball tracked in both eyes, with
// the flow, the particles, the blob and the estimate reprojected; the scene's panels
// (skin, inspector, live plots) beside it; the status bar's eye rate and counts.
TEST(EyesScreenshotGLTest, TheEyesPanelWhileTheEyesTrackTheBall) {
  EyesShot shot("stereo-learn-left-forearm.toml");
  shot.state.ui.eyes_panel = true;  // Ctrl+E
  shot.state.world->step_for(2.5);
  ASSERT_EQ(shot.state.world->perceived_objects().size(), 1u);
  const auto& eyes = dynamic_cast<const StereoPerception&>(shot.state.world->perception());
  ASSERT_TRUE(eyes.pipeline().overlay(Eye::Left).seen);
  ASSERT_TRUE(eyes.pipeline().overlay(Eye::Right).seen);
  const Image image = gl().render(shot.state, 1280, 720);
  EXPECT_EQ(shot.eyes.textures().gate().held(), shot.eyes.serial());
  EXPECT_TRUE(testing::matches_golden(image, "gui_eyes.png", {64, 0.005, 8}));
}

// The Eyes panel while the oracle perceives: the eyes' images rendered for the panel, the
// oracle's estimate reprojected, and the note that the pipeline does not run.
TEST(EyesScreenshotGLTest, TheEyesPanelWhileTheOraclePerceives) {
  EyesShot shot("stereo-learn-left-forearm.toml");
  shot.state.ui.eyes_panel = true;
  set_perception_mode(shot.state, PerceptionMode::Oracle, 0.0);
  shot.state.world->step_for(2.5);
  ASSERT_EQ(shot.state.world->perceived_objects().size(), 1u);
  const Image image = gl().render(shot.state, 1280, 720);
  EXPECT_TRUE(shot.eyes.on_demand());
  EXPECT_EQ(shot.eyes.pairs(), 0u);
  EXPECT_TRUE(testing::matches_golden(image, "gui_eyes_oracle.png", {64, 0.005, 8}));
}

// The ghosts with the 3 cm camera error, 2.5 s in: the ball where the eyes believe it (3 cm
// off, ringed, a line from the true ball), both cameras' frusta true and believed. Ghosts are
// on by default here: belief and truth differ.
TEST(EyesScreenshotGLTest, TheGhostsOfACameraError) {
  EyesShot shot("stereo-camera-error.toml");
  shot.state.world->step_for(2.5);
  ASSERT_EQ(shot.state.view.ghosts, GhostMode::Auto);
  const GhostsShown shown = ghosts_shown(*shot.state.world, shot.state.view.ghosts);
  ASSERT_TRUE(shown.objects);
  ASSERT_TRUE(shown.body);
  ASSERT_EQ(shot.state.world->perceived_objects().size(), 1u);
  const Vec3 error = shot.state.world->perceived_objects()[0].position -
                     shot.state.world->objects().at(0).pose.translation();
  EXPECT_GT(error.norm(), 0.015);
  // The panels hidden (Tab) and the camera on the ball and the eyes, so both are in sight.
  shot.state.ui.panels_visible = false;
  const EyePoses e = shot.state.world->true_eye_poses();
  const Vec3 eyes = 0.5 * (e.left.translation() + e.right.translation());
  shot.state.camera.target = 0.5 * (eyes + shot.state.world->objects().at(0).pose.translation());
  shot.state.camera.distance = 0.8;
  shot.state.camera.azimuth = 0.9;
  shot.state.camera.elevation = 0.25;
  const Image image = gl().render(shot.state, 1280, 720);
  EXPECT_TRUE(testing::matches_golden(image, "gui_ghosts.png", {64, 0.005, 8}));
}

}  // namespace
}  // namespace periskin::app
