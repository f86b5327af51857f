// The movers one by one (sim/object_movers.h) on a real Bullet world: an approach
// through its phases, a shower's schedule and counts, a drag's spring; then what
// ObjectMovers does when the user acts on an object another mover holds.
#include "sim/object_movers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>

#include "sim/tick_rig.h"
#include "support/test_support.h"

namespace periskin {
namespace {

const RobotModel& robot() { return testing::icub(); }
const SkinModel& skin() { return testing::icub_skin(); }

// A model and state (for the skin, the RNG, the log, the counters) and the objects' world.
struct Rig : testing::TickRig {
  MoverContext ctx() { return movers(); }
};

std::string rejected_field(const std::function<void()>& f) {
  return testing::error_field(f, "(accepted)");
}

ApproachRequest straight_at(SkinPartId part, int slot) {
  ApproachRequest r;
  r.part = part;
  r.slot = slot;
  r.landing_sigma = 0;
  r.start_spread = 0;
  r.speed_min = r.speed_max = 0.15;
  return r;
}

TEST(Approach, IsPlannedAboveItsTaxelAndHeadsForIt) {
  Rig r;
  MoverContext ctx = r.ctx();
  const ApproachRequest req = straight_at(SkinPartId::RightHand, 101);
  const Approach a = Approach::plan(ctx, req);
  const std::size_t p = *r.model.part_index(SkinPartId::RightHand);
  const SkinPart& part = skin().parts()[p];
  const Iso3& pose = r.state.link_poses[static_cast<std::size_t>(r.model.part_links[p])];
  const Vec3 taxel = pose * part.taxel_at_slot(101)->position;
  const Vec3 normal = (pose.linear() * part.taxel_at_slot(101)->normal).normalized();
  const ObjectSpec spec = a.object_spec();
  EXPECT_FALSE(spec.gravity);
  const Vec3 start = spec.pose.translation();
  const double height = (start - taxel).dot(normal);
  EXPECT_GE(height, req.start_distance_min - 1e-9);
  EXPECT_LE(height, req.start_distance_max + 1e-9);
  EXPECT_NEAR(a.velocity().norm(), 0.15, 1e-12);
  // Straight at the taxel (no spread): the velocity is along -normal.
  EXPECT_NEAR(a.velocity().normalized().dot(-normal), 1.0, 1e-9);
  EXPECT_EQ(a.phase(), ApproachPhase::Approaching);
  EXPECT_EQ(a.outcome().slot, 101);
  EXPECT_TRUE(std::isinf(a.outcome().min_distance));
}

TEST(Approach, BadRequestsAreRefusedNamingTheField) {
  Rig r;
  MoverContext ctx = r.ctx();
  ApproachRequest req = straight_at(SkinPartId::LeftForearm, 207);
  req.speed_min = 0;
  EXPECT_EQ(rejected_field([&] { Approach::plan(ctx, req); }), "approach.speed");
  req = straight_at(SkinPartId::LeftForearm, 207);
  req.landing_sigma = 1;
  EXPECT_EQ(rejected_field([&] { Approach::plan(ctx, req); }), "approach.spread");
  req = straight_at(SkinPartId::LeftForearm, 100000);
  EXPECT_EQ(rejected_field([&] { Approach::plan(ctx, req); }), "approach.slot");
}

// Approaching -> pressing (on the touch) -> withdrawing (after `hold`) -> removed.
TEST(Approach, PressesHoldsAndWithdraws) {
  Rig r;
  MoverContext ctx = r.ctx();
  ApproachRequest req = straight_at(SkinPartId::RightHand, 101);
  Approach a = Approach::plan(ctx, req);
  const AddObjectResult added = r.physics().add_object(a.object_spec());
  ASSERT_TRUE(added.added());
  a.attach(added.id);
  r.physics().carry_object(added.id, a.velocity());
  std::vector<ApproachPhase> phases{a.phase()};
  double pressed_at = -1, withdrawn_at = -1;
  bool done = false;
  for (int i = 0; i < 10000 && !done; ++i) {
    MoverContext c = r.ctx();
    done = a.tick(c);
    if (a.phase() != phases.back()) {
      phases.push_back(a.phase());
      (a.phase() == ApproachPhase::Pressing ? pressed_at : withdrawn_at) = r.state.time;
    }
    r.physics_tick();
    for (const SkinContact& contact : r.physics().contacts())
      if (contact.object == added.id) a.on_contact(contact, robot());
  }
  ASSERT_TRUE(done);
  EXPECT_EQ(phases, (std::vector<ApproachPhase>{ApproachPhase::Approaching, ApproachPhase::Pressing,
                                                ApproachPhase::Withdrawing}));
  EXPECT_NEAR(withdrawn_at - pressed_at, req.hold, 0.002);
  EXPECT_TRUE(a.outcome().touched);
  EXPECT_EQ(a.outcome().touched_part, SkinPartId::RightHand);
  EXPECT_LT(a.outcome().min_distance, 0.005);
  EXPECT_FALSE(r.physics().object(added.id)) << "removed after the withdrawal";
  EXPECT_GT(a.outcome().end, withdrawn_at);
}

TEST(Approach, EndsWhenItsObjectIsGoneAndTellsABumpFromATouch) {
  Rig r;
  MoverContext ctx = r.ctx();
  Approach a = Approach::plan(ctx, straight_at(SkinPartId::LeftForearm, 207));
  const AddObjectResult added = r.physics().add_object(a.object_spec());
  a.attach(added.id);
  SkinContact bump;
  bump.object = added.id;
  bump.link = *robot().link_index("chest");
  a.on_contact(bump, robot());
  EXPECT_TRUE(a.outcome().bumped);
  EXPECT_EQ(a.outcome().bumped_link, "chest");
  EXPECT_FALSE(a.outcome().touched);
  r.physics().remove_object(added.id);
  r.state.time = 1.5;
  MoverContext later = r.ctx();
  EXPECT_TRUE(a.tick(later));
  EXPECT_EQ(a.outcome().object, added.id);
  EXPECT_DOUBLE_EQ(a.outcome().end, 1.5);
}

TEST(Shower, StartsItsApproachesOneAtATimeWithTheGap) {
  Rig r;
  MoverContext ctx = r.ctx();
  Shower s;
  ShowerRequest req;
  req.count = 2;
  req.gap = 0.5;
  req.approach.part = SkinPartId::Torso;
  s.start(ctx, req);
  EXPECT_TRUE(s.status().active);
  EXPECT_EQ(s.status().count, 2);
  EXPECT_EQ(s.status().part, SkinPartId::Torso);
  EXPECT_TRUE(s.approach_due(ctx, false));
  EXPECT_FALSE(s.approach_due(ctx, true)) << "one of its approaches is in flight";
  s.approach_started(ctx, true);
  ApproachOutcome touched;
  touched.touched = true;
  r.state.time = 3.0;
  MoverContext at3 = r.ctx();
  s.approach_ended(at3, touched);
  EXPECT_EQ(s.status().touched, 1);
  EXPECT_FALSE(s.approach_due(at3, false)) << "the gap";
  r.state.time = 3.5;
  MoverContext at35 = r.ctx();
  EXPECT_TRUE(s.approach_due(at35, false));
  s.approach_started(at35, true);
  s.approach_ended(at35, ApproachOutcome{});
  EXPECT_FALSE(s.status().active);
  EXPECT_EQ(s.status().missed, 1);
  EXPECT_FALSE(s.pending());
  EXPECT_EQ(r.state.log.events().back().text, "shower done: 1 of 2 approaches touched");
}

TEST(Shower, ScheduledShowersWaitForTheirTimeAndForEachOther) {
  Rig r;
  Shower s;
  ShowerRequest a, b;
  a.count = 1;
  b.count = 3;
  s.schedule(2.0, b);
  s.schedule(1.0, a);
  EXPECT_TRUE(s.pending());
  MoverContext at0 = r.ctx();
  EXPECT_FALSE(s.approach_due(at0, false));
  EXPECT_FALSE(s.status().active);
  r.state.time = 1.0;
  MoverContext at1 = r.ctx();
  EXPECT_TRUE(s.approach_due(at1, false));
  EXPECT_EQ(s.status().count, 1) << "the earlier one first";
  s.approach_started(at1, false);  // refused at the object cap: tried again a second later
  r.state.time = 2.5;
  MoverContext at25 = r.ctx();
  EXPECT_FALSE(s.approach_due(at25, false)) << "all of it started";
  EXPECT_EQ(s.status().count, 1) << "the later one waits while one runs";
  s.stop(at25);
  EXPECT_FALSE(s.status().active);
  EXPECT_TRUE(s.approach_due(at25, false));
  EXPECT_EQ(s.status().count, 3);
  ShowerRequest bad;
  bad.count = 0;
  EXPECT_EQ(rejected_field([&] { s.start(at25, bad); }), "shower.count");
}

TEST(Drag, PullsItsObjectTowardTheTargetAndLetsGoWithItsVelocity) {
  Rig r;
  ObjectSpec o;
  o.pose = Iso3(Eigen::Translation3d(Vec3(-0.6, 0.3, 0.4)));
  const int id = r.physics().add_object(o).id;
  Drag d;
  EXPECT_FALSE(d.grab(r.physics(), id + 1, Vec3::Zero()));
  EXPECT_FALSE(d.grab(r.physics(), id, Vec3(std::numeric_limits<double>::quiet_NaN(), 0, 0)));
  EXPECT_FALSE(d.object());
  const Vec3 target(-0.6, 0.3, 0.6);
  ASSERT_TRUE(d.grab(r.physics(), id, target));
  for (int i = 0; i < 1000; ++i) {
    d.tick(r.physics());
    r.physics_tick();
  }
  EXPECT_LT((r.physics().object(id)->pose.translation() - target).norm(), 0.01)
      << "held at the target against gravity";
  d.tick(r.physics());
  r.physics_tick();
  d.release(r.physics());
  EXPECT_FALSE(d.object());
  for (int i = 0; i < 300; ++i) r.physics_tick();
  EXPECT_LT(r.physics().object(id)->pose.translation().z(), target.z() - 0.2) << "falls when let go";
  d.grab(r.physics(), id, target);
  r.physics().remove_object(id);
  d.tick(r.physics());
  EXPECT_FALSE(d.object()) << "its object is gone";
}

TEST(ObjectMovers, AUserActionOnAnApproachedObjectEndsTheApproach) {
  Rig r;
  ObjectMovers m;
  MoverContext ctx = r.ctx();
  const AddObjectResult a = m.start_approach(ctx, straight_at(SkinPartId::LeftForearm, 207));
  ASSERT_TRUE(a.added());
  EXPECT_EQ(r.state.counters.approaches, 1u);
  EXPECT_EQ(m.approach_phase(a.id), ApproachPhase::Approaching);
  ASSERT_TRUE(m.drag_object(ctx, a.id, Vec3(-0.5, 0, 0.5)));
  EXPECT_FALSE(m.approach_phase(a.id)) << "dragged away from its approach";
  EXPECT_EQ(m.dragged_object(), a.id);
  EXPECT_TRUE(m.remove_object(ctx, a.id));
  EXPECT_FALSE(m.dragged_object());

  ShowerRequest s;
  s.count = 5;
  m.start_shower(ctx, s);
  m.tick(ctx);
  EXPECT_EQ(m.shower().started, 1);
  m.clear_objects(ctx);
  EXPECT_FALSE(m.shower().active);
  EXPECT_EQ(r.physics().num_objects(), 0);
  EXPECT_EQ(r.state.log.events().back().text, "shower stopped after 1 approaches");
  EXPECT_TRUE(m.outcomes().empty()) << "cleared approaches have no outcome";

  ThrowRequest t;
  t.from = Vec3(-1, 0, 0.3);
  t.target = Vec3(0, 0, 0.3);
  t.speed = 0;
  EXPECT_EQ(rejected_field([&] { m.throw_object(ctx, t); }), "throw");
  t.speed = 3;
  const AddObjectResult thrown = m.throw_object(ctx, t);
  ASSERT_TRUE(thrown.added());
  EXPECT_EQ(r.state.counters.throws, 1u);
  EXPECT_TRUE(r.physics().object(thrown.id)->linear_velocity.isApprox(
      throw_velocity(t.from, t.target, t.speed, r.physics().params().gravity)));
}

}  // namespace
}  // namespace periskin
