// Ghosts in the 3D view: the perceived objects where the robot believes them and the
// believed body where it differs from the true one, shown by default only when belief
// and truth differ (so that an exact oracle's view is unchanged).
#include "sim/view_ghosts.h"

#include <gtest/gtest.h>

#include <memory>

#include "scripted_sources.h"
#include "sim/view_builder.h"

namespace periskin {
namespace {

const RobotModel& robot() {
  static const RobotModel r = RobotModel::icub_v2();
  return r;
}

struct GhostRun {
  explicit GhostRun(const std::string& scene = "")
      : description(parse_scene("[gaze]\nenabled = false\n" + scene, "g.toml", robot())),
        world(description),
        options(ViewOptions::from_scene(description)) {}
  // A still ball 40 cm in front of the chest, perceived at the next camera time.
  void add_ball() {
    ObjectSpec o;
    o.gravity = false;
    o.size = 0.03;
    o.pose = Iso3(Eigen::Translation3d(Vec3(-0.4, 0.0, 0.2)));
    ASSERT_TRUE(world.add_object(o).added());
    world.step_for(0.05);
    ASSERT_EQ(world.perceived_objects().size(), 1u);
  }
  SceneView view() const { return build_scene_view(world, options); }

  SceneDescription description;
  World world;
  ViewOptions options;
};

std::size_t shapes_coloured(const SceneView& v, const Vec4f& colour) {
  std::size_t n = 0;
  for (const ViewShape& s : v.shapes) n += s.color.isApprox(colour);
  return n;
}
std::size_t lines_coloured(const SceneView& v, const Vec4f& colour) {
  std::size_t n = 0;
  for (const ViewLine& l : v.lines) n += l.color.isApprox(colour);
  return n;
}
Vec4f opaque(Vec4f c) {
  c.w() = 1;
  return c;
}

TEST(ViewGhosts, AnExactOracleShowsNoneByDefault) {
  GhostRun r;
  r.add_ball();
  EXPECT_FALSE(ghosts_shown(r.world, GhostMode::Auto).any());
  const SceneView with = r.view();
  r.options.ghosts = GhostMode::Off;
  const SceneView without = r.view();
  EXPECT_EQ(with.shapes.size(), without.shapes.size());
  EXPECT_EQ(with.lines.size(), without.lines.size());
  EXPECT_EQ(with.taxels.size(), without.taxels.size());
  // On: the perceived ball is drawn, where the truth is (no line between them).
  r.options.ghosts = GhostMode::On;
  const SceneView on = r.view();
  EXPECT_EQ(shapes_coloured(on, ghost_object_colour()), 1u);
  EXPECT_EQ(lines_coloured(on, opaque(ghost_object_colour())), 3u * 32u);  // its rings
}

// The oracle 5 cm off: the ghost ball sits there, with a line from the true ball to it.
TEST(ViewGhosts, AnOracleWithAnOffsetShowsWhereItBelievesTheBall) {
  GhostRun r("[perception]\noffset = [0.0, 0.0, 0.05]\n");
  r.add_ball();
  const GhostsShown shown = ghosts_shown(r.world, GhostMode::Auto);
  EXPECT_TRUE(shown.objects);
  EXPECT_FALSE(shown.body);
  const SceneView v = r.view();
  ASSERT_EQ(shapes_coloured(v, ghost_object_colour()), 1u);
  for (const ViewShape& s : v.shapes)
    if (s.color.isApprox(ghost_object_colour())) {
      EXPECT_EQ(s.kind, ViewShape::Kind::Sphere);
      EXPECT_TRUE(s.pose.translation().isApprox(Vec3(-0.4, 0.0, 0.25), 1e-9));
      EXPECT_NEAR(s.size.x(), 0.03, 1e-9);  // the ball's surface, known to the oracle
      EXPECT_EQ(s.pick_id, -1);
    }
  EXPECT_EQ(lines_coloured(v, opaque(ghost_object_colour())), 3u * 32u + 1u);
  r.options.ghosts = GhostMode::Off;
  EXPECT_EQ(shapes_coloured(r.view(), ghost_object_colour()), 0u);
}

// Eyes that number their own tracks (not the oracle): a ghost whenever they see something,
// paired with the nearest true object for the line.
TEST(ViewGhosts, APerceptionThatIsNotTheOracleAlwaysShowsWhatItSees) {
  GhostRun r;
  r.add_ball();
  auto eyes = std::make_unique<testing::ScriptedPerception>();
  eyes->simulation_ids = false;
  TrackedObject seen;
  seen.id = 1;
  seen.position = Vec3(-0.4, 0.0, 0.2);  // exactly the truth
  seen.radius = 0.031;
  eyes->script[1] = {seen};
  r.world.set_perception(std::move(eyes));
  r.world.step();
  EXPECT_TRUE(ghosts_shown(r.world, GhostMode::Auto).objects);
  const SceneView v = r.view();
  ASSERT_EQ(shapes_coloured(v, ghost_object_colour()), 1u);
  for (const ViewShape& s : v.shapes)
    if (s.color.isApprox(ghost_object_colour())) {
      EXPECT_NEAR(s.size.x(), 0.031, 1e-12);
    }
}

// A 10 degree elbow offset: the forearm and hand stand elsewhere in the robot's belief.
TEST(ViewGhosts, AJointOffsetShowsTheBelievedArm) {
  GhostRun r("[belief.joints]\nl_elbow = 10\n");
  const GhostsShown shown = ghosts_shown(r.world, GhostMode::Auto);
  EXPECT_FALSE(shown.objects);
  EXPECT_TRUE(shown.body);
  const SceneView v = r.view();
  // One ghost per body shape on a link past the elbow, none on the rest of the body.
  std::size_t moved = 0;
  for (const BodyShape& s : robot().shapes()) {
    const auto i = static_cast<std::size_t>(s.link);
    const Iso3 d = r.world.link_poses()[i].inverse() * r.world.believed_link_poses()[i];
    moved += d.translation().norm() > kGhostDistance ||
             Eigen::AngleAxisd(d.linear()).angle() > kGhostAngle;
  }
  EXPECT_GT(moved, 5u);
  EXPECT_LT(moved, robot().shapes().size() / 2);
  EXPECT_EQ(shapes_coloured(v, ghost_body_colour()), moved);
  for (const ViewShape& s : v.shapes)
    if (s.color.isApprox(ghost_body_colour())) {
      EXPECT_EQ(s.pick_id, -1);
    }
  // The forearm's and the hand's taxels where the robot believes them.
  const std::size_t ghost_taxels =
      v.taxels.size() - static_cast<std::size_t>(r.world.skin().total_taxels());
  EXPECT_EQ(ghost_taxels, r.world.skin().find(SkinPartId::LeftForearm)->taxels.size() +
                              r.world.skin().find(SkinPartId::LeftHand)->taxels.size());
  // Without the body drawn, no ghost of it; without the taxels, no ghost taxels.
  r.options.show_body = false;
  r.options.show_taxels = false;
  const SceneView bare = r.view();
  EXPECT_EQ(shapes_coloured(bare, ghost_body_colour()), 0u);
  EXPECT_TRUE(bare.taxels.empty());
}

// A part's taxels believed 2 cm off: their ghosts, and no ghost of a link.
TEST(ViewGhosts, ATaxelPoseErrorShowsTheBelievedTaxels) {
  GhostRun r("[belief.parts]\nl_forearm = [0.0, 0.0, 0.02]\n");
  EXPECT_TRUE(ghosts_shown(r.world, GhostMode::Auto).body);
  const SceneView v = r.view();
  EXPECT_EQ(shapes_coloured(v, ghost_body_colour()), 0u);
  const SkinPart& part = *r.world.skin().find(SkinPartId::LeftForearm);
  ASSERT_EQ(v.taxels.size(), r.world.skin().total_taxels() + part.taxels.size());
  const ViewTaxel& ghost = v.taxels.back();
  const Iso3 believed = r.world.believed_part_pose(part);
  EXPECT_TRUE(ghost.position.cast<double>().isApprox(believed * part.taxels.back().position, 1e-6));
  EXPECT_TRUE(ghost.color.isApprox(opaque(ghost_body_colour())));
}

// Cameras believed 3 cm off: both eyes' frusta, true and believed (8 lines each).
TEST(ViewGhosts, ACameraErrorShowsTheTrueAndTheBelievedCameras) {
  GhostRun r("[belief.cameras]\nleft = [0.0, -0.03, 0.0]\nright = [0.0, -0.03, 0.0]\n");
  EXPECT_TRUE(ghosts_shown(r.world, GhostMode::Auto).body);
  const SceneView v = r.view();
  EXPECT_EQ(lines_coloured(v, true_camera_colour()), 16u);
  EXPECT_EQ(lines_coloured(v, opaque(ghost_body_colour())), 16u);
  EXPECT_EQ(shapes_coloured(v, ghost_body_colour()), 0u);  // the head is where it is
  // The believed frustum's apex is the believed camera: 3 cm up the camera's y axis.
  const ViewLine* apex = nullptr;
  for (const ViewLine& l : v.lines)
    if (l.color.isApprox(opaque(ghost_body_colour()))) {
      apex = &l;
      break;
    }
  ASSERT_NE(apex, nullptr);
  const Iso3 eye = r.world.true_eye_poses().left;
  EXPECT_TRUE(apex->from.cast<double>().isApprox(eye * Vec3(0, -0.03, 0), 1e-5));
  r.options.ghosts = GhostMode::Off;
  EXPECT_TRUE(r.view().lines.empty());
}

}  // namespace
}  // namespace periskin
