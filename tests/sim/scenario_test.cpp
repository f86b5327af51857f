// Scenarios of the whole learning loop, headless and deterministic.
#include <gtest/gtest.h>

#include "sim/world.h"

namespace periskin {
namespace {

const RobotModel& robot() {
  static const RobotModel r = RobotModel::icub_v2();
  return r;
}

SceneDescription shower_scene(int count, std::uint64_t seed) {
  SceneDescription d = parse_scene("", "shower.toml", robot());
  d.seed = seed;
  ShowerSpec s;
  s.request.count = count;
  s.request.approach.part = SkinPartId::LeftForearm;
  d.showers.push_back(s);
  return d;
}

// Runs until the shower is over (bounded).
void run_shower(World& w) {
  w.step();  // starts the scheduled shower
  for (int i = 0; i < 4000 && (w.shower().active || w.objects().size()); ++i) w.step_for(0.25);
  ASSERT_FALSE(w.shower().active) << "the shower did not finish";
}

std::uint64_t part_samples(const World& w, SkinPartId id) {
  return w.pps().part(*w.part_index(id)).total_samples();
}

TEST(Scenario, ShowerAtTheLeftForearmLearnsThereAndNowhereElse) {
  World w(shower_scene(100, 7));
  run_shower(w);
  const ShowerStatus& s = w.shower();
  EXPECT_EQ(s.started, 100);
  EXPECT_EQ(s.touched + s.missed, 100);
  // Landing points spread 5 cm (sigma) about a taxel of a 14 cm forearm whose skin
  // covers part of it: about a third of the approaches press taxels.
  EXPECT_GT(s.touched, 25);
  EXPECT_GE(w.counters().learned_events, static_cast<std::uint64_t>(s.touched) * 3 / 4)
      << "most touches turn into examples";

  const std::size_t p = *w.part_index(SkinPartId::LeftForearm);
  const PartRepresentation& rep = w.pps().part(p);
  int with_positives = 0, with_negatives = 0;
  for (int i = 0; i < rep.size(); ++i) {
    std::uint64_t pos = 0, neg = 0;
    for (auto c : rep.representation(i).positive_counts()) pos += c;
    for (auto c : rep.representation(i).negative_counts()) neg += c;
    with_positives += pos > 0;
    with_negatives += neg > 0;
  }
  // Approaches land on random virtual taxels: many get positives; the taxels the
  // objects pass by get negatives (a taxel on the far side of the arm sees none).
  EXPECT_GT(with_positives, rep.size() / 2);
  EXPECT_GE(with_negatives, rep.size() * 3 / 4);
  // The learned probability of contact is higher near the skin than far from it.
  std::uint64_t pos_near = 0, all_near = 0, pos_far = 0, all_far = 0;
  for (int i = 0; i < rep.size(); ++i) {
    const Representation& r = rep.representation(i);
    for (int b = 0; b < r.bin_count(); ++b) {
      const auto pos = r.positive_counts()[static_cast<std::size_t>(b)];
      const auto all = pos + r.negative_counts()[static_cast<std::size_t>(b)];
      const double d = r.d_axis().centre(b);
      if (d > 0 && d < 0.04) pos_near += pos, all_near += all;
      if (d > 0.12) pos_far += pos, all_far += all;
    }
  }
  ASSERT_GT(all_near, 0u);
  ASSERT_GT(all_far, 0u);
  EXPECT_GT(double(pos_near) / all_near, 1.5 * double(pos_far) / all_far);

  // Learning stays on the parts that were touched. With a 5 cm landing spread an
  // approach at a taxel near the elbow can graze the upper arm, which then learns
  // from that touch (as it should); every part no object touched stays blank.
  const auto& touches = w.counters().part_contacts;
  EXPECT_GT(touches.at(SkinPartId::LeftForearm), 9 * (w.counters().contacts / 10));
  for (SkinPartId other : kAllSkinParts) {
    if (other == SkinPartId::LeftForearm) continue;
    const bool touched = touches.count(other) > 0;
    if (!touched) {
      EXPECT_EQ(part_samples(w, other), 0u) << skin_part_name(other);
    }
  }
  for (SkinPartId far : {SkinPartId::RightHand, SkinPartId::RightForearm, SkinPartId::RightUpperArm,
                         SkinPartId::Torso}) {
    EXPECT_EQ(touches.count(far), 0u) << skin_part_name(far);
    EXPECT_EQ(part_samples(w, far), 0u) << skin_part_name(far);
  }
}

TEST(Scenario, SameSeedSameLearning) {
  World a(shower_scene(15, 3)), b(shower_scene(15, 3)), c(shower_scene(15, 4));
  run_shower(a);
  run_shower(b);
  run_shower(c);
  const std::size_t p = *a.part_index(SkinPartId::LeftForearm);
  bool differs = false;
  for (int i = 0; i < a.pps().part(p).size(); ++i) {
    EXPECT_EQ(a.pps().part(p).representation(i).positive_counts(),
              b.pps().part(p).representation(i).positive_counts());
    EXPECT_EQ(a.pps().part(p).representation(i).negative_counts(),
              b.pps().part(p).representation(i).negative_counts());
    differs |= a.pps().part(p).representation(i).negative_counts() !=
               c.pps().part(p).representation(i).negative_counts();
  }
  EXPECT_EQ(a.time(), b.time());
  EXPECT_TRUE(differs) << "another seed should give other approaches";
}

TEST(Scenario, ApproachTouchesItsTaxelAndIsWithdrawn) {
  World w(parse_scene("", "a.toml", robot()));
  ApproachRequest r;
  r.part = SkinPartId::RightHand;
  r.slot = 101;  // a palm region of the right hand
  r.landing_sigma = 0;
  r.start_spread = 0;
  r.speed_min = r.speed_max = 0.15;
  const AddObjectResult added = w.start_approach(r);
  ASSERT_TRUE(added.added());
  bool touched = false, pressed_slot = false;
  const std::size_t p = *w.part_index(SkinPartId::RightHand);
  for (int i = 0; i < 5000 && w.object(added.id); ++i) {
    w.step();
    for (const SkinContact& c : w.contacts()) {
      if (c.object != added.id || c.part != SkinPartId::RightHand) continue;
      touched = true;
      for (int s : c.slots)
        pressed_slot |= w.pps().part(p).representation_of_slot(s) == w.pps().part(p).index_of(101);
    }
  }
  EXPECT_TRUE(touched);
  EXPECT_TRUE(pressed_slot) << "the touch presses the module of the target taxel";
  EXPECT_FALSE(w.object(added.id)) << "the object is removed after the withdrawal";
  EXPECT_EQ(w.counters().approach_touches, 1u);
  EXPECT_EQ(w.counters().learned_events, 1u);
  EXPECT_GT(w.pps().part(p).by_id(101).total_samples(), 0u);
}

TEST(Scenario, AnApproachThatNeverTouchesTeachesNothing) {
  World w(parse_scene("", "a.toml", robot()));
  ApproachRequest r;
  r.part = SkinPartId::Torso;
  r.landing_sigma = 0;
  r.start_spread = 0;
  r.speed_min = r.speed_max = 0.15;
  r.overshoot = -0.15;  // turn back 15 cm before the landing point: a near miss
  const AddObjectResult added = w.start_approach(r);
  ASSERT_TRUE(added.added());
  for (int i = 0; i < 6000 && w.object(added.id); ++i) w.step();
  EXPECT_FALSE(w.object(added.id));
  EXPECT_EQ(w.counters().approach_misses, 1u);
  EXPECT_EQ(w.pps().representation().total_samples(), 0u);
}

TEST(Scenario, ThrowReachesItsTarget) {
  World w(parse_scene("[physics]\nfloor = true\n", "t.toml", robot()));
  ThrowRequest t;
  t.from = Vec3(-1.2, 0.3, 0.5);
  t.target = Vec3(-0.6, 0.0, 0.2);  // in front of the robot, in free space
  t.speed = 3.0;
  t.object.size = 0.01;
  const AddObjectResult r = w.throw_object(t);
  ASSERT_TRUE(r.added());
  double closest = 1e9;
  for (int i = 0; i < 600 && w.object(r.id); ++i) {
    w.step();
    if (auto o = w.object(r.id))
      closest = std::min(closest, (o->pose.translation() - t.target).norm());
  }
  EXPECT_LT(closest, 0.01) << "the ballistic aim passes within 1 cm of the target";
}

TEST(Scenario, DragFollowsTheTargetAndReleaseKeepsTheVelocity) {
  World w(parse_scene("", "d.toml", robot()));
  ObjectSpec o;
  o.pose = Iso3(Eigen::Translation3d(Vec3(-0.6, 0.3, 0.3)));
  const int id = w.add_object(o).id;
  ASSERT_GE(id, 0);
  const Vec3 target(-0.6, 0.4, 0.35);
  ASSERT_TRUE(w.drag_object(id, target));
  w.step_for(1.0);
  EXPECT_LT((w.object(id)->pose.translation() - target).norm(), 0.005);
  EXPECT_FALSE(w.object(id)->gravity && w.object(id)->carried_velocity == std::nullopt);
  w.release_drag();
  EXPECT_FALSE(w.dragged_object());
  w.step_for(0.5);
  EXPECT_LT(w.object(id)->pose.translation().z(), 0.3) << "released, it falls";
}

TEST(Scenario, ObjectCapIsRefusedWithAMessage) {
  SceneDescription d = parse_scene("[physics]\nmax_objects = 2\n", "c.toml", robot());
  World w(d);
  ObjectSpec o;
  o.gravity = false;
  o.pose = Iso3(Eigen::Translation3d(Vec3(-1, 0, 0.5)));
  EXPECT_TRUE(w.add_object(o).added());
  o.pose.translation().y() += 0.2;
  EXPECT_TRUE(w.add_object(o).added());
  o.pose.translation().y() += 0.2;
  const AddObjectResult third = w.add_object(o);
  EXPECT_FALSE(third.added());
  EXPECT_FALSE(third.refusal.empty());
  EXPECT_EQ(w.counters().refusals, 1u);
  ASSERT_FALSE(w.events().empty());
  EXPECT_EQ(w.events().back().text, third.refusal);
  w.clear_objects();
  EXPECT_TRUE(w.objects().empty());
}

}  // namespace
}  // namespace periskin
