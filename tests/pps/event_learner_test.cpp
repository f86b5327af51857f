#include "pps/event_learner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace periskin {
namespace {

// Three virtual taxels on the plane z = 0, normals +z: 0 at the origin, 1 at 5 cm,
// 2 a metre away (never reached by the scripted objects).
struct Scene {
  PartRepresentation part{"l_forearm", PpsParams{}, {3, 3, 15, 15, 27}, {3, 15, 27}};
  std::vector<TaxelPose> poses = {{Vec3(0, 0, 0), Vec3::UnitZ()},
                                  {Vec3(0.05, 0, 0), Vec3::UnitZ()},
                                  {Vec3(1.0, 0, 0), Vec3::UnitZ()}};
};

// An object falling straight onto taxel 0: z(t) = z0 - speed * t.
PerceivedObject falling(double t, double z0, double speed, int id = 1) {
  PerceivedObject o;
  o.id = id;
  o.position = Vec3(0, 0, z0 - speed * t);
  o.velocity = Vec3(0, 0, -speed);
  return o;
}

// Observes the fall every `tick` seconds until just before contact; returns the contact time.
double run_fall(PartLearner& learner, const Scene& s, double z0, double speed, double tick,
                int id = 1) {
  const double contact = z0 / speed;
  const int ticks = static_cast<int>(std::floor(contact / tick - 1e-9));
  for (int k = 0; k <= ticks; ++k) {
    const double t = k * tick;
    const PerceivedObject o[1] = {falling(t, z0, speed, id)};
    learner.observe(t, s.poses, o);
  }
  return contact;
}

TEST(PartLearner, ScriptedFallGivesPositivesForTheTouchedTaxelAndNegativesForTheOthers) {
  Scene s;
  PartLearner learner(s.part);
  const double z0 = 0.2525, speed = 0.1, step = s.part.params().sample_step;
  const double contact = run_fall(learner, s, z0, speed, 0.001);
  const int touched[] = {3};
  const LearningReport r = learner.learn_contact(contact, 1, touched, s.part);
  ASSERT_TRUE(r.learned);
  EXPECT_EQ(r.touched, 1);

  // Expected, from the trajectory: samples at t_k = k * 50 ms within the last 3 s before
  // contact; taxel 0 sees the object in its RF while z <= 0.2 (D = z); taxel 1 sees it
  // while it is inside its cone (lateral 5 cm), at D = sqrt(0.05^2 + z^2); samples out of
  // the D range are not counted.
  const ReceptiveField rf(s.part.params());
  const BinAxis axis{-0.1, 0.2, 20};
  std::vector<std::uint32_t> pos0(20, 0), neg1(20, 0);
  int in0 = 0, in1 = 0, buffered = 0;
  for (int k = 0; k * step < contact; ++k) {
    const double t = k * step;
    if (t < contact - 3.0 - 1e-9) continue;
    const double z = z0 - speed * t;
    const bool a = rf.contains(Vec3(0, 0, z)), b = rf.contains(Vec3(-0.05, 0, z));
    if (a || b) ++buffered;
    if (a) {
      ++in0;
      ++pos0[axis.index_of(z)];
    }
    const int bin1 = axis.index_of(std::hypot(0.05, z));  // in its RF but beyond 0.2 m: not counted
    if (b && bin1 >= 0) {
      ++in1;
      ++neg1[bin1];
    }
  }
  ASSERT_GT(in0, 30);
  ASSERT_GT(in1, 10);
  EXPECT_EQ(r.samples_in_buffer, buffered);
  EXPECT_EQ(r.positive_examples, in0);
  EXPECT_EQ(r.negative_examples, in1);
  EXPECT_EQ(s.part.by_id(3).positive_counts(), pos0);
  EXPECT_EQ(s.part.by_id(3).negative_counts(), std::vector<std::uint32_t>(20, 0));
  EXPECT_EQ(s.part.by_id(15).negative_counts(), neg1);
  EXPECT_EQ(s.part.by_id(15).positive_counts(), std::vector<std::uint32_t>(20, 0));
  EXPECT_EQ(s.part.by_id(27).total_samples(), 0u);  // never inside its RF
  EXPECT_EQ(learner.learned_events(), 1u);
  EXPECT_EQ(learner.buffered_samples(1), 0);  // cleared after learning
}

TEST(PartLearner, OnlyTheLastBufferLengthIsLearned) {
  Scene s;
  PartLearner learner(s.part);
  // 5 cm/s from 20 cm: 4 s inside the RF, of which only the last 3 s are buffered.
  const double contact = run_fall(learner, s, 0.1995, 0.05, 0.01);
  const int touched[] = {3};
  const LearningReport r = learner.learn_contact(contact, 1, touched, s.part);
  const double step = s.part.params().sample_step;
  int expected = 0;
  for (int k = 0; k * step < contact; ++k)
    if (k * step >= contact - 3.0 - 1e-9) ++expected;
  EXPECT_EQ(r.positive_examples, expected);
  EXPECT_LE(expected, 61);
  EXPECT_GE(expected, 59);
}

TEST(PartLearner, ApproachThatNeverTouchesProducesNothing) {
  Scene s;
  PartLearner learner(s.part);
  // Comes down to 5 cm, then goes away again.
  for (int k = 0; k <= 300; ++k) {
    const double t = k * 0.01;
    const double z = 0.05 + std::abs(0.15 - 0.1 * t);
    PerceivedObject o;
    o.id = 4;
    o.position = Vec3(0, 0, z);
    const PerceivedObject objs[1] = {o};
    learner.observe(t, s.poses, objs);
  }
  EXPECT_EQ(s.part.total_samples(), 0u);
  // A different object touching learns nothing from object 4's buffer.
  const int touched[] = {3};
  EXPECT_FALSE(learner.learn_contact(3.0, 9, touched, s.part).learned);
  EXPECT_EQ(s.part.total_samples(), 0u);
}

TEST(PartLearner, BufferIsClearedAfterTheObjectLeftEveryRfForIdleClear) {
  Scene s;
  PartLearner learner(s.part);
  const double step = s.part.params().sample_step;
  double t = 0;
  for (; t < 1.0; t += step) {  // inside taxel 0's RF
    const PerceivedObject o[1] = {falling(0, 0.1, 0)};
    learner.observe(t, s.poses, o);
  }
  ASSERT_GT(learner.buffered_samples(1), 10);
  PerceivedObject away = falling(0, 0.1, 0);
  away.position = Vec3(0.5, 0.5, 0.1);  // outside every RF, still tracked
  for (; t < 1.0 + s.part.params().idle_clear + 0.2; t += step) {
    const PerceivedObject o[1] = {away};
    learner.observe(t, s.poses, o);
  }
  EXPECT_EQ(learner.buffered_samples(1), 0);
  const int touched[] = {3};
  EXPECT_FALSE(learner.learn_contact(t, 1, touched, s.part).learned);
}

TEST(PartLearner, AContactIsLearnedOnceUntilTheObjectLeaves) {
  Scene s;
  PartLearner learner(s.part);
  const double contact = run_fall(learner, s, 0.15, 0.1, 0.01);
  const int touched[] = {3};
  ASSERT_TRUE(learner.learn_contact(contact, 1, touched, s.part).learned);
  const std::uint64_t after_first = s.part.total_samples();
  // The object rests on the skin for a while: no new samples, no second learning.
  for (double t = contact; t < contact + 1.0; t += 0.01) {
    const PerceivedObject o[1] = {falling(0, 0.001, 0)};
    learner.observe(t, s.poses, o);
    learner.learn_contact(t, 1, touched, s.part);
  }
  EXPECT_EQ(s.part.total_samples(), after_first);
  // It leaves every RF, then comes again: a new event.
  PerceivedObject away = falling(0, 0.1, 0);
  away.position = Vec3(0.5, 0.5, 0.1);
  const PerceivedObject leave[1] = {away};
  learner.observe(contact + 1.1, s.poses, leave);
  PartLearner& l = learner;
  double t0 = contact + 1.2;
  for (int k = 0; k < 100; ++k) {
    const PerceivedObject o[1] = {falling(k * 0.01, 0.15, 0.1)};
    l.observe(t0 + k * 0.01, s.poses, o);
  }
  EXPECT_TRUE(learner.learn_contact(t0 + 1.5, 1, touched, s.part).learned);
  EXPECT_GT(s.part.total_samples(), after_first);
  EXPECT_EQ(learner.learned_events(), 2u);
}

TEST(PartLearner, NonFiniteInputIsRejectedAndCounted) {
  Scene s;
  PartLearner learner(s.part);
  PerceivedObject bad = falling(0, 0.1, 0.1);
  bad.position.x() = std::numeric_limits<double>::quiet_NaN();
  PerceivedObject inf_vel = falling(0, 0.1, 0.1, 2);
  inf_vel.velocity.z() = -std::numeric_limits<double>::infinity();
  const PerceivedObject objs[2] = {bad, inf_vel};
  learner.observe(0.0, s.poses, objs);
  EXPECT_EQ(learner.rejected_non_finite(), 2u);
  EXPECT_EQ(learner.tracked_objects(), 0);
  std::vector<TaxelPose> bad_poses = s.poses;
  bad_poses[1].normal.y() = std::numeric_limits<double>::infinity();
  const PerceivedObject good[1] = {falling(0, 0.1, 0.1)};
  learner.observe(0.05, bad_poses, good);
  EXPECT_EQ(learner.rejected_non_finite(), 3u);
  learner.observe(std::numeric_limits<double>::quiet_NaN(), s.poses, good);
  EXPECT_EQ(learner.rejected_non_finite(), 4u);
  const int touched[] = {3};
  EXPECT_FALSE(learner.learn_contact(0.2, 1, touched, s.part).learned);
  EXPECT_EQ(s.part.total_samples(), 0u);
}

TEST(PartLearner, SamplesEverySampleStepWhateverTheTickRate) {
  Scene s;
  PartLearner learner(s.part);
  for (int k = 0; k < 1000; ++k) {  // 1 s at 1 kHz, inside the RF
    const PerceivedObject o[1] = {falling(0, 0.1, 0)};
    learner.observe(k * 0.001, s.poses, o);
  }
  EXPECT_EQ(learner.buffered_samples(1), 20);  // t = 0, 0.05, ..., 0.95
}

TEST(PartLearner, UnknownTouchedIdsAreCountedAndMismatchesThrow) {
  Scene s;
  PartLearner learner(s.part);
  const double contact = run_fall(learner, s, 0.15, 0.1, 0.01);
  const int unknown[] = {99, 100};
  const LearningReport none = learner.learn_contact(contact, 1, unknown, s.part);
  EXPECT_FALSE(none.learned);
  EXPECT_EQ(none.unknown_touched_ids, 2);
  EXPECT_EQ(learner.buffered_samples(1) > 0, true);  // nothing consumed
  const int mixed[] = {99, 3};
  const LearningReport r = learner.learn_contact(contact, 1, mixed, s.part);
  EXPECT_TRUE(r.learned);
  EXPECT_EQ(r.unknown_touched_ids, 1);

  EXPECT_THROW(learner.observe(0, std::vector<TaxelPose>(2), {}), Error);
  PartRepresentation other("other", PpsParams{}, {}, {1});
  EXPECT_THROW(learner.learn_contact(0, 1, mixed, other), Error);
}

// A contact that pressed only taxels without a representation (a fingertip beside the
// palm's modules): the original's rule learns nothing; the paper's wording ("the other
// taxels on the same body part") gives every taxel that saw the object its negatives.
TEST(PartLearner, AContactOffTheRepresentedTaxelsTeachesNegativesUnderThePartRule) {
  Scene s;
  PartLearner learner(s.part);
  const double contact = run_fall(learner, s, 0.15, 0.1, 0.01);
  const LearningReport none = learner.learn_contact(contact, 1, {}, s.part);
  EXPECT_FALSE(none.learned);
  EXPECT_EQ(s.part.by_id(3).total_samples(), 0u);
  const LearningReport r =
      learner.learn_contact(contact, 1, {}, s.part, ContactRule::AnyOnPart);
  ASSERT_TRUE(r.learned);
  EXPECT_EQ(r.touched, 0);
  EXPECT_EQ(r.positive_examples, 0);
  EXPECT_GT(r.negative_examples, 0);
  EXPECT_GT(s.part.by_id(3).negative_counts()[static_cast<std::size_t>(BinAxis{-0.1, 0.2, 20}.index_of(0.1))], 0u);
  EXPECT_EQ(s.part.by_id(3).positive_counts(), std::vector<std::uint32_t>(20, 0));
  EXPECT_EQ(to_string(ContactRule::AnyOnPart), "part");
  EXPECT_EQ(contact_rule_from_string("represented"), ContactRule::Represented);
  EXPECT_FALSE(contact_rule_from_string("fingers"));
}

// The 2015 right-hand template maps module 124's taxels to 124 but gives it no
// representation: a contact there is an event (its representative is touched), so the
// represented taxels that saw the object learn it as a negative, under the default rule.
TEST(PartLearner, AContactOnAMappedModuleWithoutARepresentationTeachesNegatives) {
  Scene s;
  s.part = PartRepresentation("r_hand", PpsParams{}, {3, 3, 15, 15, 27, 124, 124}, {3, 15, 27});
  PartLearner learner(s.part);
  const double contact = run_fall(learner, s, 0.15, 0.1, 0.01);
  const int slots[] = {5, 6};
  const std::vector<int> ids = s.part.touched_module_ids(slots);
  ASSERT_EQ(ids, (std::vector<int>{124}));
  const LearningReport r = learner.learn_contact(contact, 1, ids, s.part);
  ASSERT_TRUE(r.learned);
  EXPECT_EQ(r.touched, 0);
  EXPECT_EQ(r.unknown_touched_ids, 1);
  EXPECT_EQ(r.unrepresented_modules, 1);
  EXPECT_EQ(r.positive_examples, 0);
  EXPECT_GT(r.negative_examples, 0);
  EXPECT_GT(s.part.by_id(3).negative_counts()[static_cast<std::size_t>(
                BinAxis{-0.1, 0.2, 20}.index_of(0.1))],
            0u);
  EXPECT_EQ(s.part.by_id(27).total_samples(), 0u);  // a metre away: never in its field
}

TEST(PartLearner, TwoDimensionalLearningUsesTtc) {
  PartRepresentation part("p", PpsParams::two_dimensional(), {}, {3});
  PartLearner learner(part);
  const std::vector<TaxelPose> poses = {TaxelPose{}};
  const double z0 = 0.1995, speed = 0.25;
  const double contact = z0 / speed;
  for (int k = 0; k * 0.05 < contact; ++k) {
    const PerceivedObject o[1] = {falling(k * 0.05, z0, speed)};
    learner.observe(k * 0.05, poses, o);
  }
  const int touched[] = {3};
  const LearningReport r = learner.learn_contact(contact, 1, touched, part);
  // TTC = z / speed <= 0.8 s: every sample is within [0, 1.2] s.
  int expected = 0;
  std::vector<std::uint32_t> want(32, 0);
  for (int k = 0; k * 0.05 < contact; ++k) {
    const double z = z0 - speed * k * 0.05;
    ++expected;
    ++want[part.representation(0).bin_index(z, z / speed)];
  }
  EXPECT_EQ(r.positive_examples, expected);
  EXPECT_EQ(part.representation(0).positive_counts(), want);
}

}  // namespace
}  // namespace periskin
