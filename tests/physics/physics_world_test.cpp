#include "physics/physics_world.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <set>

#include "core/error.h"
#include "core/rng.h"
#include "skin/position_file.h"
#include "skin/procedural_skin.h"
#include "support/icub.h"
#include "support/test_support.h"

namespace periskin {
namespace {

// ---- Fixtures: the procedural iCub and its skin -----------------------------------------------
using testing::icub;
const SkinModel& skin() { return testing::icub_skin(); }

std::size_t link(const std::string& name) {
  const auto i = icub().link_index(name);
  if (!i) throw std::runtime_error("no link " + name);
  return static_cast<std::size_t>(*i);
}

const BodyShape& shape(const std::string& name) {
  const auto i = icub().shape_index(name);
  if (!i) throw std::runtime_error("no shape " + name);
  return icub().shapes()[static_cast<std::size_t>(*i)];
}

std::size_t part_index(SkinPartId id) {
  for (std::size_t p = 0; p < skin().parts().size(); ++p)
    if (skin().parts()[p].id == id) return p;
  throw std::runtime_error("no part");
}

JointVector with_left_arm(const std::array<double, 7>& degrees) {
  JointVector q = icub().home();
  for (int j = 0; j < 7; ++j)
    q[kLeftShoulderPitch + j] = deg2rad(degrees[static_cast<std::size_t>(j)]);
  return q;
}

// The left palm turned up (shoulder forward, elbow bent, wrist supinated).
JointVector palm_up() {
  return with_left_arm({-90, 10, 0, 70, -50, -60, 0});
}

// Centre of the left palm face and its outward normal, in the world frame.
std::pair<Vec3, Vec3> palm_face(const std::vector<Iso3>& poses) {
  const BodyShape& palm = shape("l_palm_cover");
  const Iso3 cover = poses[link("l_hand")] * palm.local;
  const Vec3 n = -cover.linear().col(2);  // the left palm faces the cover's local -z
  return {cover * Vec3(0, 0, -0.5 * palm.size.z()), n};
}

ObjectSpec ball(const Vec3& at, double radius = 0.015) {
  ObjectSpec s;
  s.shape = ObjectShape::Sphere;
  s.size = radius;
  s.pose.translation() = at;
  return s;
}

// Everything a step changes, as raw bytes, for bit-for-bit comparisons.
std::vector<unsigned char> snapshot(const PhysicsWorld& w) {
  std::vector<unsigned char> bytes;
  auto put = [&](const void* p, std::size_t n) {
    const auto* c = static_cast<const unsigned char*>(p);
    bytes.insert(bytes.end(), c, c + n);
  };
  for (const ObjectState& o : w.objects()) {
    put(&o.id, sizeof o.id);
    put(o.pose.matrix().data(), 16 * sizeof(double));
    put(o.linear_velocity.data(), 3 * sizeof(double));
    put(o.angular_velocity.data(), 3 * sizeof(double));
  }
  for (const SkinContact& c : w.contacts()) {
    put(&c.object, sizeof c.object);
    put(&c.impulse, sizeof c.impulse);
    put(c.point.data(), 3 * sizeof(double));
    put(c.slots.data(), c.slots.size() * sizeof(int));
    put(c.pressures.data(), c.pressures.size() * sizeof(double));
  }
  for (const auto& p : w.pressures()) put(p.data(), p.size() * sizeof(double));
  return bytes;
}

std::string field_of(const std::function<void()>& f) {
  return testing::error_field(f);
}

// ---- Construction -----------------------------------------------------------------------------
TEST(PhysicsWorld, OneKinematicBodyPerLinkWithShapes) {
  std::set<int> links_with_shapes;
  for (const BodyShape& s : icub().shapes()) links_with_shapes.insert(s.link);
  const PhysicsWorld w(icub(), skin());
  EXPECT_EQ(w.num_robot_bodies(), static_cast<int>(links_with_shapes.size()));
  EXPECT_DOUBLE_EQ(w.floor_z(), -icub().root_height());
  ASSERT_EQ(w.pressures().size(), skin().parts().size());
  for (std::size_t p = 0; p < skin().parts().size(); ++p)
    EXPECT_EQ(static_cast<int>(w.pressures()[p].size()), skin().parts()[p].num_slots);
  EXPECT_EQ(w.robot_pose().size(), icub().links().size());
}

// ---- Touch --------------------------------------------------------------------------------------
TEST(PhysicsWorld, BallDroppedOnLeftPalmTouchesPalmTaxelsOnly) {
  const std::vector<Iso3> poses = icub().link_poses(palm_up());
  const auto [centre, normal] = palm_face(poses);
  ASSERT_GT(normal.z(), 0.95) << "precondition: the palm faces up";
  PhysicsWorld w(icub(), skin(), {}, poses);
  const double r = 0.015;
  ASSERT_TRUE(w.add_object(ball(centre + Vec3(0, 0, r + 0.02), r)).added());

  const std::size_t hand = part_index(SkinPartId::LeftHand);
  const SkinPart& hand_part = skin().parts()[hand];
  const Mat3 hand_r = poses[link("l_hand")].linear();
  std::set<int> touched;
  int ticks_with_contact = 0;
  for (int t = 0; t < 300; ++t) {
    w.step();
    for (const SkinContact& c : w.contacts()) {
      ASSERT_TRUE(c.part.has_value());
      EXPECT_EQ(*c.part, SkinPartId::LeftHand);
      EXPECT_EQ(c.link, static_cast<int>(link("l_hand")));
      EXPECT_GT(c.normal.dot(normal), 0.9);  // out of the palm
      ASSERT_EQ(c.slots.size(), c.pressures.size());
      if (ticks_with_contact++ == 0) {
        EXPECT_GE(c.slots.size(), 3u) << "a touch activates at least 3 taxels";
        EXPECT_GT(c.force, 0);
      }
      for (std::size_t i = 0; i < c.slots.size(); ++i) {
        touched.insert(c.slots[i]);
        EXPECT_GE(c.pressures[i], 1);
        EXPECT_LE(c.pressures[i], 255);
        EXPECT_EQ(w.pressures()[hand][static_cast<std::size_t>(c.slots[i])] >= c.pressures[i],
                  true);
      }
    }
    for (std::size_t p = 0; p < w.pressures().size(); ++p) {
      if (p == hand) continue;
      for (const double v : w.pressures()[p]) ASSERT_EQ(v, 0.0) << skin().parts()[p].name;
    }
  }
  ASSERT_GT(ticks_with_contact, 0);
  // The touched taxels lie on the palm face, around the point under the ball.
  for (const int slot : touched) {
    const Taxel* t = hand_part.taxel_at_slot(slot);
    ASSERT_NE(t, nullptr);
    const Vec3 p = poses[link("l_hand")] * t->position;
    EXPECT_GT((hand_r * t->normal).dot(normal), 0.95) << slot;
    EXPECT_LT((p - centre).norm(), 0.035) << slot;
  }
}

// Drops a ball on the left palm of a world built palm up; returns the slots of the left
// hand that were touched (and fails on a touch of any other part).
std::set<int> palm_drop_slots(PhysicsWorld& w) {
  const auto [centre, normal] = palm_face(w.robot_pose());
  w.add_object(ball(centre + Vec3(0, 0, 0.035), 0.015));
  std::set<int> touched;
  for (int t = 0; t < 200; ++t) {
    w.step();
    for (const SkinContact& c : w.contacts()) {
      EXPECT_EQ(c.part, SkinPartId::LeftHand);
      touched.insert(c.slots.begin(), c.slots.end());
    }
  }
  return touched;
}

TEST(PhysicsWorld, SwappedSkinIsWhatTheTouchesMapTo) {
  // The left hand's part moved to other slots: the touches follow the new map.
  SkinModel shifted = skin();
  SkinPart hand = *shifted.find(SkinPartId::LeftHand);
  for (Taxel& t : hand.taxels) t.slot = t.slot < 96 ? t.slot + 60 : t.slot + 48;
  hand.taxel2repr.clear();
  for (Taxel& t : hand.taxels) t.representative = -1;
  hand.reindex();
  shifted.replace(hand);

  PhysicsWorld original(icub(), skin(), {}, icub().link_poses(palm_up()));
  PhysicsWorld swapped(icub(), skin(), {}, icub().link_poses(palm_up()));
  swapped.set_skin(shifted);
  const std::set<int> a = palm_drop_slots(original), b = palm_drop_slots(swapped);
  ASSERT_FALSE(a.empty());
  std::set<int> expected;
  for (const int slot : a) expected.insert(slot < 96 ? slot + 60 : slot + 48);
  EXPECT_EQ(b, expected);

  // A part on a link the robot does not have is an error naming the part.
  SkinModel bad = skin();
  SkinPart moved = *bad.find(SkinPartId::Torso);
  moved.link = "tail";
  bad.replace(moved);
  EXPECT_EQ(field_of([&] { swapped.set_skin(bad); }), "skin.torso.link");
}

TEST(PhysicsWorld, RealPalmCalibrationIsTouchedOnItsPalmSlots) {
  PERISKIN_REQUIRE_SHARED(file, "icub-skin-positions/left_hand_V2_1.txt");
  SkinModel real = skin();
  real.replace(read_skin_position_file(file, SkinPartId::LeftHand));
  PhysicsWorld w(icub(), real, {}, icub().link_poses(palm_up()));
  const std::set<int> touched = palm_drop_slots(w);
  ASSERT_GE(touched.size(), 3u) << "the real palm taxels lie on the simulated palm";
  for (const int slot : touched) {
    EXPECT_GE(slot, 96) << "palm slots are 96-143 on the iCub hand port";
    EXPECT_LE(slot, 143);
  }
}

TEST(PhysicsWorld, AMovedWorldKeepsReadingContacts) {
  PhysicsWorld first(icub(), skin(), {}, icub().link_poses(palm_up()));
  PhysicsWorld moved(std::move(first));
  EXPECT_FALSE(palm_drop_slots(moved).empty());
  PhysicsWorld assigned(icub(), skin());
  assigned = std::move(moved);
  assigned.clear_objects();
  EXPECT_FALSE(palm_drop_slots(assigned).empty());
}

TEST(PhysicsWorld, TouchOffTheSkinReportsTheLinkWithoutTaxels) {
  // The head carries no skin: a ball landing on it is a contact with no part.
  const std::vector<Iso3> poses = icub().link_poses(icub().home());
  PhysicsWorld w(icub(), skin(), {}, poses);
  const Iso3 head = poses[link("head")] * shape("head_shell").local;
  w.add_object(ball(head.translation() + Vec3(0, 0, 0.1), 0.02));
  int contacts = 0;
  for (int t = 0; t < 300; ++t) {
    w.step();
    for (const SkinContact& c : w.contacts()) {
      ++contacts;
      EXPECT_EQ(c.link, static_cast<int>(link("head")));
      EXPECT_FALSE(c.part.has_value());
      EXPECT_TRUE(c.slots.empty());
    }
    for (const auto& p : w.pressures())
      for (const double v : p) ASSERT_EQ(v, 0.0);
  }
  EXPECT_GT(contacts, 0);
}

TEST(PhysicsWorld, ATouchOnAPhalanxPressesNoFingertipTaxel) {
  // A ball lands on the index finger's middle phalanx (not skin), just short of the
  // fingertip (skin). With a 16 mm patch, fingertip taxels lie within it and face the
  // contact, but Bullet says which shape was touched, so none is pressed.
  const std::vector<Iso3> poses = icub().link_poses(palm_up());
  const Iso3 tip = poses[link("l_hand")] * shape("l_index_tip").local;
  const BodyShape& tip_shape = shape("l_index_tip");
  const Vec3 axis = tip.linear().col(2);
  const Vec3 tip_start = tip.translation() - axis * (0.5 * tip_shape.size.z() + tip_shape.size.x());
  const Vec3 on_axis = tip_start - 0.002 * axis;
  const double r = 0.01, finger_r = shape("l_index").size.x();
  PhysicsParams params;
  params.min_patch_radius = 0.016;
  PhysicsWorld w(icub(), skin(), params, poses);
  ObjectSpec s = ball(on_axis + Vec3(0, 0, finger_r + r + 0.002), r);
  w.add_object(s);
  const SkinPart& hand = *skin().find(SkinPartId::LeftHand);
  bool touched = false;
  for (int t = 0; t < 60 && !touched; ++t) {
    w.step();
    for (const SkinContact& c : w.contacts()) {
      touched = true;
      EXPECT_EQ(c.part, SkinPartId::LeftHand);
      EXPECT_TRUE(c.slots.empty()) << "slot " << c.slots.front();
      int near_facing = 0;
      for (const Taxel& tx : hand.taxels) {
        const Vec3 p = poses[link("l_hand")] * tx.position;
        const Vec3 n = poses[link("l_hand")].linear() * tx.normal;
        near_facing += (p - c.point).norm() < c.patch_radius && n.dot(c.normal) > 0;
      }
      EXPECT_GT(near_facing, 0) << "precondition: fingertip taxels within the patch";
    }
  }
  EXPECT_TRUE(touched);
}

TEST(PhysicsWorld, ForearmSweepingIntoARestingBallMovesIt) {
  // The elbow closes from 40 to 95 degrees in 0.55 s (100 deg/s); a floating ball sits
  // where the forearm, 11 cm from the elbow, will be at 95 degrees.
  const std::array<double, 7> from = {-30, 30, 0, 40, 0, 0, 0};
  std::array<double, 7> to = from;
  to[3] = 95;
  const std::size_t fore = link("l_forearm");
  auto forearm_point = [&](const std::vector<Iso3>& poses) {
    // The frame's origin is at the wrist and the elbow at y = -0.1413.
    return Vec3(poses[fore] * Vec3(0, -0.1413 + 0.11, 0.006));
  };
  const std::vector<Iso3> start = icub().link_poses(with_left_arm(from));
  const Vec3 target = forearm_point(icub().link_poses(with_left_arm(to)));
  const double r = 0.02;
  ASSERT_GT((target - forearm_point(start)).norm(), 0.042 + r + 0.02) << "no overlap at start";

  PhysicsWorld w(icub(), skin(), {}, start);
  ObjectSpec s = ball(target, r);
  s.gravity = false;
  const int id = w.add_object(s).id;
  const std::size_t fore_part = part_index(SkinPartId::LeftForearm);
  int forearm_touches = 0, first_touch = -1;
  double speed_after_touch = 0;
  const int sweep = 550;
  for (int t = 1; t <= sweep + 200; ++t) {
    std::array<double, 7> a = from;
    a[3] = from[3] + (to[3] - from[3]) * std::min(1.0, static_cast<double>(t) / sweep);
    w.set_robot_pose(icub().link_poses(with_left_arm(a)));
    w.step();
    for (const SkinContact& c : w.contacts())
      if (c.part == SkinPartId::LeftForearm && !c.slots.empty()) ++forearm_touches;
    if (forearm_touches > 0 && first_touch < 0) first_touch = t;
    if (t == first_touch + 2) speed_after_touch = w.object(id)->linear_velocity.norm();
    if (t == 1) {
      EXPECT_TRUE(w.contacts().empty());
    }
  }
  EXPECT_GT(forearm_touches, 0);
  EXPECT_EQ(w.pressures()[fore_part].size(), 384u);
  const ObjectState o = *w.object(id);
  const Vec3 moved = o.pose.translation() - target;
  EXPECT_GT(moved.norm(), 0.03);
  // Pushed the way the forearm moves (from its start position towards the target).
  const Vec3 sweep_dir = (target - forearm_point(start)).normalized();
  EXPECT_GT(moved.normalized().dot(sweep_dir), 0.5);
  // Bullet derived the forearm's velocity from the poses: two ticks after the touch the
  // ball already moves with the skin that hit it (a body teleported from pose to pose
  // would only shove it out by penetration recovery, a few cm/s per tick), and it
  // leaves at least that fast.
  std::array<double, 7> near_end = to;
  near_end[3] = to[3] - (to[3] - from[3]) / sweep;
  const double skin_speed = (forearm_point(icub().link_poses(with_left_arm(to))) -
                             forearm_point(icub().link_poses(with_left_arm(near_end))))
                                .norm() /
                            PhysicsWorld::kTimeStep;
  ASSERT_GT(first_touch, 0);
  EXPECT_LT(first_touch, sweep);
  EXPECT_GT(speed_after_touch, 0.8 * skin_speed) << "skin speed " << skin_speed;
  EXPECT_GT(o.linear_velocity.norm(), 0.8 * skin_speed) << "skin speed " << skin_speed;
}

// ---- Gravity, floor, world bounds ---------------------------------------------------------------
TEST(PhysicsWorld, ObjectsFallAndRestOnTheFloor) {
  PhysicsWorld w(icub(), skin());
  const double z0 = -0.3;
  std::vector<std::pair<int, double>> rest_height;  // id, expected height of the centre
  const ObjectShape shapes[] = {ObjectShape::Sphere, ObjectShape::Cube, ObjectShape::Toy};
  for (int i = 0; i < 3; ++i) {
    ObjectSpec s;
    s.shape = shapes[i];
    s.size = 0.03;
    s.pose.translation() = Vec3(-0.5, -0.25 + 0.25 * i, z0);
    const int id = w.add_object(s).id;
    const double h = s.shape == ObjectShape::Sphere ? s.size
                     : s.shape == ObjectShape::Cube ? 0.5 * s.size
                                                    : object_curvature_radius(s.shape, s.size);
    rest_height.emplace_back(id, h);
  }
  w.step(0.2);  // one call of 200 ticks
  EXPECT_EQ(w.ticks(), 200u);
  for (const ObjectState& o : w.objects()) {
    EXPECT_LT(o.pose.translation().z(), z0 - 0.1);  // falling
    EXPECT_LT(o.linear_velocity.z(), -1.0);
  }
  for (int t = 0; t < 40; ++t) w.step(0.1);
  for (const auto& [id, h] : rest_height) {
    const ObjectState o = *w.object(id);
    EXPECT_NEAR(o.pose.translation().z(), w.floor_z() + h, 0.003) << object_shape_name(o.shape);
    EXPECT_LT(o.linear_velocity.norm(), 0.01) << object_shape_name(o.shape);
  }
  EXPECT_TRUE(w.contacts().empty()) << "floor contacts are not skin contacts";
}

TEST(PhysicsWorld, WithoutAFloorObjectsLeaveTheWorldAndAreRemoved) {
  PhysicsParams p;
  p.floor = false;
  p.world_radius = 2.0;
  PhysicsWorld w(icub(), skin(), p);
  const int id = w.add_object(ball(Vec3(-0.5, 0, 0))).id;
  bool removed = false;
  for (int t = 0; t < 1000 && !removed; ++t) {
    w.step(0.001);
    for (const int r : w.removed_objects()) removed = removed || r == id;
  }
  EXPECT_TRUE(removed);
  EXPECT_EQ(w.num_objects(), 0);
  EXPECT_FALSE(w.object(id).has_value());
}

TEST(PhysicsWorld, GravityCanBeSwitchedPerObject) {
  PhysicsWorld w(icub(), skin());
  ObjectSpec s = ball(Vec3(-0.5, 0, 0.2));
  s.gravity = false;
  const int floating = w.add_object(s).id;
  w.step(0.3);
  EXPECT_EQ(w.object(floating)->pose.translation(), s.pose.translation());
  EXPECT_FALSE(w.object(floating)->gravity);
  ASSERT_TRUE(w.set_object_gravity(floating, true));
  w.step(0.1);
  EXPECT_NEAR(w.object(floating)->linear_velocity.z(), -9.81 * 0.1, 1e-6);
  EXPECT_FALSE(w.set_object_gravity(12345, true));
}

// ---- Carried objects (the paper's approach) ----------------------------------------------------
TEST(PhysicsWorld, CarriedObjectKeepsItsVelocityAndPressesTheSkin) {
  const std::vector<Iso3> poses = icub().link_poses(icub().home());
  PhysicsWorld w(icub(), skin(), {}, poses);
  // Towards the middle of the left forearm's outer side (+z of the forearm frame).
  const Iso3& f = poses[link("l_forearm")];
  const Vec3 on_skin = f * Vec3(0, -0.07, 0.006 + 0.038);
  const Vec3 out = f.linear() * Vec3::UnitZ();
  const double r = 0.02;
  const Vec3 start = on_skin + out * (r + 0.03);
  const int id = w.add_object(ball(start, r)).id;
  const Vec3 v = -out * 0.1;  // 10 cm/s
  ASSERT_TRUE(w.carry_object(id, v));
  w.step(0.1);
  const ObjectState before = *w.object(id);
  EXPECT_TRUE(before.linear_velocity.isApprox(v, 1e-9));
  EXPECT_TRUE(before.pose.translation().isApprox(start + 0.1 * v, 1e-9));
  EXPECT_TRUE(before.gravity) << "its own flag stays; gravity is only suspended while carried";
  ASSERT_TRUE(before.carried_velocity.has_value());
  EXPECT_TRUE(before.carried_velocity->isApprox(v));

  int pressing_ticks = 0;
  for (int t = 0; t < 600; ++t) {
    w.step();
    bool forearm = false;
    for (const SkinContact& c : w.contacts())
      forearm = forearm || (c.part == SkinPartId::LeftForearm && !c.slots.empty());
    pressing_ticks += forearm;
  }
  EXPECT_GT(pressing_ticks, 200) << "a carried object keeps pressing once it touches";
  EXPECT_LT((w.object(id)->pose.translation() - on_skin).norm(), r + 0.01);

  ASSERT_TRUE(w.release_object(id));
  EXPECT_FALSE(w.object(id)->carried_velocity.has_value());
  EXPECT_FALSE(w.carry_object(999, v));
  EXPECT_FALSE(w.release_object(999));
}

// ---- The cap on objects -------------------------------------------------------------------------
TEST(PhysicsWorld, RefusesObjectsPastTheCapWithAMessage) {
  PhysicsParams p;
  p.max_objects = 3;
  PhysicsWorld w(icub(), skin(), p);
  std::vector<int> ids;
  for (int i = 0; i < 3; ++i) {
    const AddObjectResult r = w.add_object(ball(Vec3(-0.5, 0.1 * i, 0.3)));
    ASSERT_TRUE(r.added());
    EXPECT_TRUE(r.refusal.empty());
    ids.push_back(r.id);
  }
  EXPECT_EQ(std::set<int>(ids.begin(), ids.end()).size(), 3u);
  const AddObjectResult refused = w.add_object(ball(Vec3(-0.5, 0.4, 0.3)));
  EXPECT_FALSE(refused.added());
  EXPECT_EQ(refused.id, -1);
  EXPECT_NE(refused.refusal.find("cap"), std::string::npos) << refused.refusal;
  EXPECT_NE(refused.refusal.find('3'), std::string::npos) << refused.refusal;
  EXPECT_EQ(w.num_objects(), 3);
  w.step(0.01);

  EXPECT_TRUE(w.remove_object(ids[1]));
  EXPECT_FALSE(w.remove_object(ids[1]));
  const AddObjectResult again = w.add_object(ball(Vec3(-0.5, 0.4, 0.3)));
  ASSERT_TRUE(again.added());
  EXPECT_GT(again.id, ids.back()) << "ids are never reused";
  w.clear_objects();
  EXPECT_EQ(w.num_objects(), 0);
  w.step(0.01);
  EXPECT_TRUE(w.add_object(ball(Vec3(-0.5, 0, 0.3))).added());
}

// ---- Continuous collision detection -------------------------------------------------------------
TEST(PhysicsWorld, FastSmallBallThrownAtTheChestDoesNotTunnel) {
  PhysicsWorld w(icub(), skin());
  const std::vector<Iso3>& poses = w.robot_pose();
  const Iso3 chest = poses[link("chest")] * shape("chest_cover").local;
  const Vec3 front = chest * Vec3(-0.5 * shape("chest_cover").size.x(), 0, 0);  // x is backward
  ObjectSpec s = ball(front + Vec3(-0.4, 0, 0), 0.01);
  s.gravity = false;
  s.linear_velocity = Vec3(10, 0, 0);
  const int id = w.add_object(s).id;
  int torso_touches = 0;
  for (int t = 0; t < 150; ++t) {
    w.step();
    for (const SkinContact& c : w.contacts())
      if (c.part == SkinPartId::Torso && !c.slots.empty()) ++torso_touches;
    ASSERT_LT(w.object(id)->pose.translation().x(), front.x()) << "tick " << t;
  }
  EXPECT_GT(torso_touches, 0);
  EXPECT_LT(w.object(id)->linear_velocity.x(), 0) << "bounced back";
}

// A 1 cm ball at 100 m/s moves 10 cm per tick: without CCD it skips over the 3 cm thick
// hand; with CCD it stops on the palm.
double shoot_through_palm(bool ccd, int* palm_touches) {
  PhysicsParams p;
  p.ccd = ccd;
  const std::vector<Iso3> poses = icub().link_poses(icub().home());
  PhysicsWorld w(icub(), skin(), p, poses);
  const Iso3& hand = poses[link("l_hand")];
  ObjectSpec s = ball(hand * Vec3(-0.028, 0, -0.35), 0.01);  // 35 cm in front of the palm
  s.gravity = false;
  s.linear_velocity = hand.linear() * Vec3(0, 0, 100);
  const int id = w.add_object(s).id;
  *palm_touches = 0;
  for (int t = 0; t < 20; ++t) {
    w.step();
    for (const SkinContact& c : w.contacts())
      if (c.part == SkinPartId::LeftHand && !c.slots.empty()) ++*palm_touches;
  }
  return (hand.inverse() * w.object(id)->pose.translation()).z();  // < 0: in front of the palm
}

TEST(PhysicsWorld, ContinuousCollisionDetectionStopsAVeryFastBall) {
  int touches_without = 0, touches_with = 0;
  EXPECT_GT(shoot_through_palm(false, &touches_without), 0.1) << "control: it tunnels without CCD";
  EXPECT_EQ(touches_without, 0);
  EXPECT_LT(shoot_through_palm(true, &touches_with), 0.0);
  EXPECT_GT(touches_with, 0);
}

// ---- Determinism --------------------------------------------------------------------------------
// Six objects thrown at the body while the arms and the torso move; returns the number
// of skin contacts seen, and a snapshot every 25 ticks.
int run_scenario(PhysicsWorld& w, int ticks, std::vector<std::vector<unsigned char>>& frames) {
  Rng rng(7);
  const ObjectShape shapes[] = {ObjectShape::Sphere, ObjectShape::Cube, ObjectShape::Toy};
  for (int i = 0; i < 6; ++i) {
    ObjectSpec s;
    s.shape = shapes[i % 3];
    s.size = rng.uniform(0.015, 0.04);
    s.mass = rng.uniform(0.02, 0.2);
    s.pose.translation() =
        Vec3(rng.uniform(-0.6, -0.4), rng.uniform(-0.25, 0.25), rng.uniform(0, 0.2));
    s.pose.linear() = Eigen::AngleAxisd(rng.uniform(0, 3), Vec3(1, 2, 3).normalized()).matrix();
    s.linear_velocity = Vec3(rng.uniform(2, 3), 0, rng.uniform(0.5, 1.5));
    s.angular_velocity = Vec3(rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-5, 5));
    w.add_object(s);
  }
  int contacts = 0;
  JointVector q = icub().home();
  for (int t = 0; t < ticks; ++t) {
    q[kLeftShoulderYaw] = 0.4 * std::sin(0.004 * t);
    q[kRightElbow] = deg2rad(45) + 0.3 * std::sin(0.003 * t);
    q[kTorsoYaw] = 0.2 * std::sin(0.002 * t);
    w.set_robot_pose(icub().link_poses(q));
    w.step();
    for (const SkinContact& c : w.contacts()) contacts += c.part.has_value() && !c.slots.empty();
    if (t % 25 == 0) frames.push_back(snapshot(w));
  }
  return contacts;
}

TEST(PhysicsWorld, SameInputsGiveBitIdenticalStates) {
  std::vector<std::vector<unsigned char>> a, b;
  PhysicsWorld wa(icub(), skin()), wb(icub(), skin());
  const int contacts_a = run_scenario(wa, 1500, a);
  const int contacts_b = run_scenario(wb, 1500, b);
  EXPECT_GT(contacts_a, 10) << "the scenario must touch the skin for the comparison to mean much";
  EXPECT_EQ(contacts_a, contacts_b);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i], b[i]) << "frame " << i;
}

TEST(PhysicsWorld, SteppingInOneCallEqualsSteppingTickByTick) {
  // Ten 1 ms steps and one 10 ms step with the same target pose: same body and objects.
  const JointVector q0 = icub().home();
  JointVector q1 = q0;
  q1[kLeftElbow] += 0.2;
  PhysicsWorld a(icub(), skin()), b(icub(), skin());
  for (PhysicsWorld* w : {&a, &b}) w->add_object(ball(Vec3(-0.3, -0.2, 0.2)));
  a.set_robot_pose(icub().link_poses(q1));
  a.step(0.010);
  for (int k = 1; k <= 10; ++k) {
    b.set_robot_pose(icub().link_poses(q1));
    b.step(0.001);
  }
  EXPECT_EQ(a.ticks(), 10u);
  EXPECT_EQ(b.ticks(), 10u);
  EXPECT_DOUBLE_EQ(a.time(), 0.010);
  for (std::size_t i = 0; i < a.robot_pose().size(); ++i)
    EXPECT_TRUE(a.robot_pose()[i].isApprox(icub().link_poses(q1)[i], 1e-12));
  // The falling ball does not touch the arm: same state both ways.
  EXPECT_TRUE(a.objects()[0].pose.isApprox(b.objects()[0].pose, 1e-12));
}

// ---- Bad input ----------------------------------------------------------------------------------
TEST(PhysicsWorld, BadInputIsAnErrorNamingTheFieldAndLeavesTheWorldIntact) {
  PhysicsWorld w(icub(), skin()), control(icub(), skin());
  for (PhysicsWorld* x : {&w, &control}) x->add_object(ball(Vec3(-0.3, -0.2, 0.2)));
  const double nan = std::nan("");
  const double inf = std::numeric_limits<double>::infinity();

  ObjectSpec s = ball(Vec3(-0.5, 0, 0));
  s.size = nan;
  EXPECT_EQ(field_of([&] { w.add_object(s); }), "object.size");
  s.size = 3.0;
  EXPECT_EQ(field_of([&] { w.add_object(s); }), "object.size");
  s = ball(Vec3(-0.5, 0, 0));
  s.mass = 1e6;
  EXPECT_EQ(field_of([&] { w.add_object(s); }), "object.mass");
  s.mass = 0;
  EXPECT_EQ(field_of([&] { w.add_object(s); }), "object.mass");
  s = ball(Vec3(nan, 0, 0));
  EXPECT_EQ(field_of([&] { w.add_object(s); }), "object.pose");
  s = ball(Vec3(-0.5, 0, 0));
  s.pose.linear() *= 2.0;
  EXPECT_EQ(field_of([&] { w.add_object(s); }), "object.pose");
  s = ball(Vec3(500, 0, 0));
  EXPECT_EQ(field_of([&] { w.add_object(s); }), "object.pose");
  s = ball(Vec3(-0.5, 0, 0));
  s.linear_velocity = Vec3(inf, 0, 0);
  EXPECT_EQ(field_of([&] { w.add_object(s); }), "object.linear_velocity");
  s.linear_velocity = Vec3(1e4, 0, 0);
  EXPECT_EQ(field_of([&] { w.add_object(s); }), "object.linear_velocity");
  s = ball(Vec3(-0.5, 0, 0));
  s.color = Vec4f(1, 0, 0, std::nanf(""));
  EXPECT_EQ(field_of([&] { w.add_object(s); }), "object.color");

  const int id = w.objects()[0].id;
  EXPECT_EQ(field_of([&] { w.set_object_velocity(id, Vec3(nan, 0, 0)); }),
            "object.linear_velocity");
  EXPECT_EQ(field_of([&] { w.set_object_velocity(id, Vec3::Zero(), Vec3(0, 0, inf)); }),
            "object.angular_velocity");
  EXPECT_EQ(field_of([&] { w.carry_object(id, Vec3(0, nan, 0)); }), "object.carried_velocity");
  Iso3 bad = Iso3::Identity();
  bad.translation().x() = inf;
  EXPECT_EQ(field_of([&] { w.set_object_pose(id, bad); }), "object.pose");

  std::vector<Iso3> poses = icub().link_poses(icub().home());
  poses[7].translation().y() = nan;
  EXPECT_EQ(field_of([&] { w.set_robot_pose(poses); }).rfind("link_poses[7]", 0), 0u);
  EXPECT_EQ(field_of([&] { w.place_robot(poses); }).rfind("link_poses[7]", 0), 0u);
  poses.pop_back();
  EXPECT_EQ(field_of([&] { w.set_robot_pose(poses); }), "link_poses");

  EXPECT_EQ(field_of([&] { w.step(0.0015); }), "physics.dt");
  EXPECT_EQ(field_of([&] { w.step(0.0); }), "physics.dt");
  EXPECT_EQ(field_of([&] { w.step(-0.001); }), "physics.dt");
  EXPECT_EQ(field_of([&] { w.step(nan); }), "physics.dt");
  EXPECT_EQ(field_of([&] { w.step(100.0); }), "physics.dt");

  PhysicsParams p;
  p.max_objects = -1;
  EXPECT_EQ(field_of([&] { PhysicsWorld x(icub(), skin(), p); }), "physics.max_objects");

  // Nothing of the above changed the world: it runs on exactly like the control.
  EXPECT_EQ(w.num_objects(), 1);
  EXPECT_EQ(w.ticks(), 0u);
  for (int t = 0; t < 300; ++t) {
    w.step();
    control.step();
  }
  EXPECT_EQ(snapshot(w), snapshot(control));
}

TEST(PhysicsWorld, ObjectStatesIntoACallerVectorEqualTheReturnedOnes) {
  PhysicsWorld w(icub(), skin());
  ObjectSpec cube = ball(Vec3(-0.5, 0.1, 0.2), 0.03);
  cube.shape = ObjectShape::Cube;
  cube.color = Vec4f(0.1f, 0.2f, 0.3f, 1.0f);
  w.add_object(ball(Vec3(-0.5, -0.1, 0.2)));
  w.add_object(cube);
  w.step(0.05);
  std::vector<ObjectState> out(5);  // stale content is replaced
  w.objects(out);
  const std::vector<ObjectState> returned = w.objects();
  ASSERT_EQ(out.size(), 2u);
  ASSERT_EQ(returned.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(out[i].id, returned[i].id);
    EXPECT_TRUE(out[i].pose.isApprox(returned[i].pose, 0));
  }
  EXPECT_LT(out[0].id, out[1].id);
  EXPECT_EQ(out[1].shape, ObjectShape::Cube);
  EXPECT_EQ(out[1].color, cube.color);
  EXPECT_DOUBLE_EQ(out[1].bounding_radius, object_bounding_radius(ObjectShape::Cube, 0.03));
  EXPECT_DOUBLE_EQ(out[1].mass, cube.mass);
}

TEST(PhysicsWorld, UnknownIdsChangeNothing) {
  PhysicsWorld w(icub(), skin());
  EXPECT_FALSE(w.object(3).has_value());
  EXPECT_FALSE(w.set_object_pose(3, Iso3::Identity()));
  EXPECT_FALSE(w.set_object_velocity(3, Vec3::Zero()));
  EXPECT_FALSE(w.remove_object(3));
  EXPECT_EQ(w.num_objects(), 0);
}

TEST(PhysicsWorld, TeleportingAnObjectMovesItThere) {
  PhysicsWorld w(icub(), skin());
  const int id = w.add_object(ball(Vec3(-0.5, 0, 0))).id;
  Iso3 to = Iso3::Identity();
  to.translation() = Vec3(-0.6, 0.3, 0.1);
  ASSERT_TRUE(w.set_object_pose(id, to));
  EXPECT_TRUE(w.object(id)->pose.isApprox(to));
  ASSERT_TRUE(w.set_object_velocity(id, Vec3(0, 0, 1)));
  w.step(0.01);
  EXPECT_GT(w.object(id)->pose.translation().z(), to.translation().z());
}

}  // namespace
}  // namespace periskin
