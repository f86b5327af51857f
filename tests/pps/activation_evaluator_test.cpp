#include "pps/activation_evaluator.h"

#include <gtest/gtest.h>

#include <limits>

#include "core/rng.h"

namespace periskin {
namespace {

// A part whose representations hold random counts.
PartRepresentation random_part(const PpsParams& p, int n, Rng& rng) {
  std::vector<int> ids(n);
  for (int k = 0; k < n; ++k) ids[k] = 3 + 12 * k;
  PartRepresentation part("test", p, {}, ids);
  for (int k = 0; k < n; ++k) {
    std::vector<std::uint32_t> pos(p.bin_count()), neg(p.bin_count());
    for (auto& c : pos) c = static_cast<std::uint32_t>(rng.uniform_int(0, 40));
    for (auto& c : neg) c = static_cast<std::uint32_t>(rng.uniform_int(0, 40));
    part.representation(k).set_counts(pos, neg);
  }
  return part;
}

PerceivedObject random_object(Rng& rng, int id, bool shaped = false) {
  PerceivedObject o;
  o.id = id;
  o.position = Vec3(rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2), rng.uniform(-0.12, 0.25));
  o.velocity = Vec3(rng.gaussian(0, 0.1), rng.gaussian(0, 0.1), rng.gaussian(-0.2, 0.1));
  o.radius = rng.uniform() < 0.5 ? -1.0 : rng.uniform(0.0, 0.04);
  if (shaped) {
    const Mat3 r =
        Eigen::AngleAxisd(rng.uniform(0, 6.28), Vec3(rng.gaussian(), rng.gaussian(), 1).normalized())
            .toRotationMatrix();
    o.surface = id % 3 == 0   ? ObjectSurface::box(Vec3(0.02, 0.03, 0.015), r)
                : id % 3 == 1 ? ObjectSurface::dumbbell(0.012, 0.018, 0.0045, r)
                              : ObjectSurface::sphere(0.025);
    o.radius = o.surface.bounding_radius();
  }
  return o;
}

// The scalar path the batch evaluator must agree with.
float expected_activation(const PartRepresentation& part, const TaxelPose& pose, int rep,
                          const std::vector<PerceivedObject>& objects, int* best,
                          const Vec3& taxel_velocity = Vec3::Zero()) {
  double a = 0;
  *best = -1;
  for (std::size_t j = 0; j < objects.size(); ++j) {
    if (!is_finite(objects[j])) continue;
    const TaxelObservation ob = observe(pose, objects[j], part.params(), taxel_velocity);
    if (!ob.inside) continue;
    const double v = part.representation(rep).activation(ob.distance, ob.ttc);
    if (v > a) {
      a = v;
      *best = static_cast<int>(j);
    }
  }
  return static_cast<float>(a);
}

void check_against_scalar(const PpsParams& params, std::uint64_t seed, bool shaped = false,
                          bool moving_taxels = false) {
  Rng rng(seed);
  const PartRepresentation part = random_part(params, 6, rng);
  TaxelBatch batch;
  std::vector<TaxelPose> poses;
  std::vector<Vec3> velocities;
  for (int i = 0; i < 300; ++i) {
    const Vec3 n = Vec3(rng.gaussian(0, 0.3), rng.gaussian(0, 0.3), 1.0).normalized();
    poses.push_back(
        {Vec3(rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1), rng.uniform(-0.02, 0.02)), n});
    batch.add(poses.back().position, poses.back().normal * 2.0,
              i % 7 == 6 ? -1 : i % 6);  // unnormalised on purpose
    velocities.push_back(moving_taxels ? Vec3(rng.gaussian(0, 0.1), rng.gaussian(0, 0.1),
                                              rng.gaussian(0, 0.1))
                                       : Vec3::Zero());
    batch.set_velocity(batch.size() - 1, velocities.back());
  }
  std::vector<PerceivedObject> objects;
  for (int j = 0; j < 5; ++j) objects.push_back(random_object(rng, j, shaped));
  std::vector<float> out(batch.size());
  std::vector<int> best(batch.size());
  const EvaluationStats stats = evaluate_activations(part, batch, objects, out, best);
  EXPECT_EQ(stats.objects_used, 5);
  int active = 0;
  for (std::size_t i = 0; i < batch.size(); ++i) {
    int want_best = -1;
    const float want =
        batch.representation(i) < 0
            ? 0.0f
            : expected_activation(part, poses[i], batch.representation(i), objects, &want_best,
                                  velocities[i]);
    ASSERT_NEAR(out[i], want, 1e-6) << "taxel " << i;
    if (want > 0) {
      EXPECT_EQ(best[i], want_best);
      ++active;
    } else {
      EXPECT_EQ(best[i], -1);
    }
  }
  EXPECT_GT(active, 20);  // the comparison is not vacuous
}

TEST(ActivationEvaluator, MatchesTheScalarPathForEveryPreset) {
  for (RfPreset preset : {RfPreset::Original, RfPreset::Later}) {
    PpsParams p;
    p.rf.preset = preset;
    check_against_scalar(p, 11);
    PpsParams two = PpsParams::two_dimensional();
    two.rf.preset = preset;
    two.ttc_max = 3.0;
    check_against_scalar(two, 2);
  }
}

TEST(ActivationEvaluator, MatchesTheScalarPathForShapedObjectsAndMovingTaxels) {
  for (RfPreset preset : {RfPreset::Original, RfPreset::Later, RfPreset::Custom}) {
    PpsParams p = PpsParams::two_dimensional();
    p.rf.preset = preset;
    p.ttc_max = 3.0;
    check_against_scalar(p, 21, /*shaped=*/true, /*moving_taxels=*/true);
  }
}

TEST(ActivationEvaluator, AnArmMovingAwayFromAStillObjectSeesItRecede) {
  // 2D: the activation needs a TTC in [0, 1.2] s.
  PpsParams p = PpsParams::two_dimensional();
  p.rf.preset = RfPreset::Original;
  PartRepresentation part("test", p, {}, {3});
  std::vector<std::uint32_t> pos(p.bin_count(), 5), neg(p.bin_count(), 5);
  part.representation(0).set_counts(pos, neg);
  TaxelBatch batch = TaxelBatch::for_virtual_taxels(part, std::vector<TaxelPose>{TaxelPose{}});
  const PerceivedObject still(1, Vec3(0, 0, 0.08), Vec3::Zero(), -1.0);
  std::vector<float> out(1);
  batch.set_velocity(0, Vec3(0, 0, 0.1));  // toward it: TTC 0.8 s
  evaluate_activations(part, batch, std::span(&still, 1), out);
  EXPECT_GT(out[0], 0.1f);
  batch.set_velocity(0, Vec3(0, 0, -0.1));  // away from it: TTC -0.8 s, receding
  evaluate_activations(part, batch, std::span(&still, 1), out);
  EXPECT_EQ(out[0], 0.0f);
}

TEST(ActivationEvaluator, MatchesTheScalarPath1DCone) {
  check_against_scalar(PpsParams{}, 1);
}

TEST(ActivationEvaluator, MatchesTheScalarPath2DCone) {
  PpsParams p = PpsParams::two_dimensional();
  p.ttc_max = 3.0;
  check_against_scalar(p, 2);
}

TEST(ActivationEvaluator, MatchesTheScalarPathSphericalSectorMirrored) {
  PpsParams p;
  p.rf.shape = RfShape::SphericalSector;
  p.rf.half_angle = deg2rad(50);
  p.rf.apex_offset = 0.059;
  p.rf.below_skin = BelowSkin::Mirrored;
  check_against_scalar(p, 3);
  p.modality = Modality::D2;
  p.d_bins = 8;
  check_against_scalar(p, 4);
}

TEST(ActivationEvaluator, RadiusIgnoredWhenNotUsed) {
  PpsParams p;
  p.use_object_radius = false;
  check_against_scalar(p, 5);
}

TEST(ActivationEvaluator, MaximumOverObjectsAndNonFiniteObjectsRejected) {
  PpsParams p;
  PartRepresentation part("p", p, {}, {3});
  // f = 1 in the bins near the skin, 0 far away: a closer object activates more.
  std::vector<std::uint32_t> pos(20, 0), neg(20, 0);
  for (int b = 0; b < 20; ++b) (b < 10 ? pos[b] : neg[b]) = 10;
  part.representation(0).set_counts(pos, neg);
  TaxelBatch batch = TaxelBatch::for_virtual_taxels(part, std::vector<TaxelPose>{TaxelPose{}});
  PerceivedObject far, near, bad;
  far.position = Vec3(0, 0, 0.18);
  near.position = Vec3(0, 0, 0.03);
  bad.position = Vec3(0, 0, std::numeric_limits<double>::quiet_NaN());
  const std::vector<PerceivedObject> objects = {far, bad, near};
  float out[1];
  int best[1];
  const EvaluationStats s = evaluate_activations(part, batch, objects, out, best);
  EXPECT_EQ(s.objects_rejected, 1);
  EXPECT_EQ(s.objects_used, 2);
  EXPECT_FLOAT_EQ(out[0], static_cast<float>(part.representation(0).activation(0.03)));
  EXPECT_EQ(best[0], 2);
  const std::vector<PerceivedObject> only_far = {far};
  evaluate_activations(part, batch, only_far, out);
  EXPECT_FLOAT_EQ(out[0], static_cast<float>(part.representation(0).activation(0.18)));
  EXPECT_LT(out[0], 0.4f);
  // Nothing at all: zero.
  evaluate_activations(part, batch, {}, out, best);
  EXPECT_EQ(out[0], 0.0f);
  EXPECT_EQ(best[0], -1);
}

TEST(ActivationEvaluator, PosesFollowSetPose) {
  PartRepresentation part("p", PpsParams{}, {}, {3});
  part.representation(0).set_counts(std::vector<std::uint32_t>(20, 5),
                                    std::vector<std::uint32_t>(20, 5));
  TaxelBatch batch = TaxelBatch::for_virtual_taxels(part, std::vector<TaxelPose>{TaxelPose{}});
  PerceivedObject o;
  o.position = Vec3(0, 0, 0.15);
  const std::vector<PerceivedObject> objects = {o};
  float out[1];
  evaluate_activations(part, batch, objects, out);
  EXPECT_GT(out[0], 0.0f);
  batch.set_pose(0, Vec3::Zero(),
                 -Vec3::UnitZ());  // facing away: 15 cm behind, beyond the RF depth
  evaluate_activations(part, batch, objects, out);
  EXPECT_EQ(out[0], 0.0f);
  EXPECT_TRUE(batch.pose(0).normal.isApprox(-Vec3::UnitZ()));
}

TEST(ActivationEvaluator, BadInputsThrow) {
  PartRepresentation part("p", PpsParams{}, {}, {3, 15});
  EXPECT_THROW(TaxelBatch::for_virtual_taxels(part, std::vector<TaxelPose>(3)), Error);
  TaxelBatch batch;
  batch.add(Vec3::Zero(), Vec3::UnitZ(), 2);  // the part has representations 0 and 1
  std::vector<float> out(1);
  EXPECT_THROW(evaluate_activations(part, batch, {}, out), Error);
  batch.set_representation(0, 1);
  std::vector<float> too_small;
  EXPECT_THROW(evaluate_activations(part, batch, {}, too_small), Error);
  EXPECT_NO_THROW(evaluate_activations(part, batch, {}, out));
}

}  // namespace
}  // namespace periskin
