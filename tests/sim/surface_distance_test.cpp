// D to the real surface of an object, end to end: Bullet drops an object on the
// upturned left palm, and at the first touch the peripersonal space measures D from
// the touched taxels to the object's surface as physics describes it (ObjectSurface),
// which pps reads without knowing Bullet. A cube resting on a face or an edge, a toy
// on its balls and a ball all give D within 3 mm of 0 at the taxel under the contact;
// the bounding sphere of the cube would put it centimetres inside the skin.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "physics/physics_world.h"
#include "pps/receptive_field.h"
#include "skin/procedural_skin.h"

namespace periskin {
namespace {

const RobotModel& icub() {
  static const RobotModel m = RobotModel::icub_v2();
  return m;
}

const SkinModel& skin() {
  static const SkinModel s = make_procedural_skin(icub());
  return s;
}

std::size_t link_of(const std::string& name) {
  return static_cast<std::size_t>(*icub().link_index(name));
}

// The left palm turned up (as the physics tests do).
std::vector<Iso3> palm_up_poses() {
  JointVector q = icub().home();
  const std::array<double, 7> deg{-90, 10, 0, 70, -50, -60, 0};
  for (int j = 0; j < 7; ++j) q[kLeftShoulderPitch + j] = deg2rad(deg[static_cast<std::size_t>(j)]);
  return icub().link_poses(q);
}

struct Touch {
  bool touched = false;
  double nearest_taxel_d = 0;  // D at the touched taxel nearest to the contact point
  double bounding_d = 0;       // the same taxel, D to the bounding sphere (radius only)
};

// Drops `spec` (placed above the palm centre at `height` m) and measures D at the first
// tick that touches the skin.
Touch drop_on_palm(ObjectSpec spec, double height) {
  const std::vector<Iso3> poses = palm_up_poses();
  const BodyShape& cover = icub().shapes()[static_cast<std::size_t>(*icub().shape_index("l_palm_cover"))];
  const Iso3 c = poses[link_of("l_hand")] * cover.local;
  const Vec3 centre = c * Vec3(0, 0, -0.5 * cover.size.z());
  const Vec3 up = -c.linear().col(2);
  spec.pose.translation() = centre + up * height;
  spec.gravity = true;
  PhysicsWorld w(icub(), skin(), {}, poses);
  EXPECT_TRUE(w.add_object(spec).added());
  const SkinPart& hand = *skin().find(SkinPartId::LeftHand);
  const Iso3& hand_pose = poses[link_of("l_hand")];
  Touch out;
  for (int t = 0; t < 600 && !out.touched; ++t) {
    w.step();
    for (const SkinContact& contact : w.contacts()) {
      // The palm's slots (96-143): a touch on a fingertip first is not the face contact.
      if (contact.slots.empty() || contact.slots.front() < 96 || contact.slots.back() > 143)
        continue;
      const ObjectState o = w.objects().front();  // objects() returns a copy
      PerceivedObject seen;
      seen.position = o.pose.translation();
      seen.radius = o.bounding_radius;
      seen.surface = object_surface(o.shape, o.size, o.pose.linear());
      double best = 1e9;
      for (int slot : contact.slots) {
        const Taxel* taxel = hand.taxel_at_slot(slot);
        const Vec3 p = hand_pose * taxel->position;
        const Vec3 n = hand_pose.linear() * taxel->normal;
        const double to_contact = (p - contact.point).norm();
        if (to_contact >= best) continue;
        best = to_contact;
        out.nearest_taxel_d = measure_object(p, n, seen, true).distance;
        PerceivedObject ball = seen;
        ball.surface = ObjectSurface::point();
        out.bounding_d = measure_object(p, n, ball, true).distance;
      }
      out.touched = true;
    }
  }
  return out;
}

ObjectSpec object(ObjectShape shape, double size, const Mat3& rotation = Mat3::Identity()) {
  ObjectSpec s;
  s.shape = shape;
  s.size = size;
  s.mass = 0.05;
  s.pose.linear() = rotation;
  return s;
}

TEST(SurfaceDistance, BallAtContactIsAtZero) {
  const Touch t = drop_on_palm(object(ObjectShape::Sphere, 0.015), 0.03);
  ASSERT_TRUE(t.touched);
  EXPECT_NEAR(t.nearest_taxel_d, 0.0, 0.003);
}

TEST(SurfaceDistance, CubeOnAFaceIsAtZeroWhereItsBoundingSphereIsInside) {
  const Touch t = drop_on_palm(object(ObjectShape::Cube, 0.04), 0.035);
  ASSERT_TRUE(t.touched);
  EXPECT_NEAR(t.nearest_taxel_d, 0.0, 0.003);
  EXPECT_LT(t.bounding_d, -0.006);  // 2 cm - 2 sqrt(3) cm: the bounding sphere is in the skin
}

TEST(SurfaceDistance, CubeOnAnEdgeIsAtZero) {
  // Turned 45 degrees about an axis in the palm plane: an edge points down.
  const Mat3 r = Eigen::AngleAxisd(kPi / 4, Vec3::UnitX()).toRotationMatrix();
  const Touch t = drop_on_palm(object(ObjectShape::Cube, 0.03, r), 0.03);
  ASSERT_TRUE(t.touched);
  EXPECT_NEAR(t.nearest_taxel_d, 0.0, 0.003);
  EXPECT_LT(t.bounding_d, -0.003);  // 1.5 sqrt(2) cm to the edge, 1.5 sqrt(3) cm to the sphere
}

TEST(SurfaceDistance, ToyOnItsBallsIsAtZero) {
  const Touch t = drop_on_palm(object(ObjectShape::Toy, 0.03), 0.03);
  ASSERT_TRUE(t.touched);
  EXPECT_NEAR(t.nearest_taxel_d, 0.0, 0.003);
  EXPECT_LT(t.bounding_d, -0.006);  // a bounding sphere of 3 cm around a 1.2 cm ball
}

}  // namespace
}  // namespace periskin
