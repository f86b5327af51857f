#include "pps/original_parzen.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/rng.h"
#include "pps/representation.h"

namespace periskin {
namespace {

PpsParams unit_params() {
  PpsParams p;
  p.d_min = 0.0;
  p.d_max = 3.0;
  p.d_bins = 3;
  return p;
}

TEST(OriginalParzen, KernelsAtLeftEdgesRescaledToPeakOne) {
  // f = (1, 0, 0): the original's curve is N(x; 0, 1) (left edge of bin 0), peaking at x = 0.
  const OriginalParzenEvaluator ref(unit_params(), {2, 0, 0}, {0, 0, 0});
  EXPECT_NEAR(ref.kernel_sum(0.0, 0.0), 1.0 / std::sqrt(2 * kPi), 1e-12);
  EXPECT_NEAR(ref.activation(0.0), 1.0, 1e-12);
  EXPECT_NEAR(ref.activation(1.0), std::exp(-0.5), 1e-12);
  EXPECT_NEAR(ref.activation(2.5), std::exp(-3.125), 1e-12);
  EXPECT_EQ(ref.activation(-0.01), 0.0);
  EXPECT_EQ(ref.activation(3.01), 0.0);
  const OriginalParzenEvaluator empty(unit_params(), {0, 0, 0}, {0, 0, 0});
  EXPECT_EQ(empty.activation(1.0), 0.0);
}

TEST(OriginalParzen, InsideTheDataThePeakOneCurveIsTheOriginalShiftedByHalfABin) {
  // With every bin sampled, away from the range's ends (where the original's kernel sum
  // runs out of bins), the two curves differ only by the half-bin shift of the kernel
  // centres and by a constant factor.
  Rng rng(5);
  PpsParams p;
  p.normalisation = Normalisation::PeakOne;
  std::vector<std::uint32_t> pos(20), neg(20);
  for (int b = 0; b < 20; ++b) {
    pos[b] = static_cast<std::uint32_t>(rng.uniform_int(1, 30));
    neg[b] = static_cast<std::uint32_t>(rng.uniform_int(0, 30));
  }
  Representation1D ours(p);
  ours.set_counts(pos, neg);
  const OriginalParzenEvaluator ref(p, pos, neg);
  const double half = 0.5 * p.d_bin_width();
  double lo = 1e9, hi = 0;
  for (int k = 0; k <= 100; ++k) {
    const double x = -0.1 + 4 * p.d_bin_width() + 0.3 * 0.6 * k / 100.0;  // 4 bins in
    const double ratio = ours.smoothed(x + half) / ref.activation(x);
    lo = std::min(lo, ratio);
    hi = std::max(hi, ratio);
  }
  EXPECT_LT(hi / lo, 1.02);
}

TEST(OriginalParzen, TwoDimensional) {
  const PpsParams p = PpsParams::two_dimensional();
  std::vector<std::uint32_t> pos(32, 0), neg(32, 0);
  pos[2 * 4 + 1] = 7;  // a single non-empty bin: the peak is its lower-left corner
  const OriginalParzenEvaluator ref(p, pos, neg);
  const double d0 = p.d_min + 2 * p.d_bin_width(), t0 = p.ttc_min + 1 * p.ttc_bin_width();
  EXPECT_NEAR(ref.activation(d0, t0), 1.0, 1e-12);
  const double u = 0.5;  // half a sigma away in D
  EXPECT_NEAR(ref.activation(d0 + u * p.d_bin_width(), t0), std::exp(-0.5 * u * u), 1e-12);
  EXPECT_EQ(ref.activation(d0, -0.1), 0.0);
}

TEST(OriginalParzen, BatchFollowsRfAndPerQueryEvaluation) {
  const PpsParams p;
  std::vector<std::uint32_t> pos(20, 3), neg(20, 1);
  pos[5] = 30;
  const std::vector<OriginalParzenEvaluator> evals = {OriginalParzenEvaluator(p, pos, neg)};
  TaxelBatch batch;
  batch.add(Vec3::Zero(), Vec3::UnitZ(), 0);
  batch.add(Vec3(1, 0, 0), Vec3::UnitZ(), 0);   // far from the object
  batch.add(Vec3(0, 0, 0), Vec3::UnitZ(), -1);  // no representation
  PerceivedObject o;
  o.position = Vec3(0.0, 0.01, 0.12);
  std::vector<float> out(3);
  evaluate_activations_original(p, evals, batch, std::vector<PerceivedObject>{o}, out);
  EXPECT_NEAR(out[0], evals[0].activation(o.position.norm()), 1e-6);
  EXPECT_GT(out[0], 0.0f);
  EXPECT_EQ(out[1], 0.0f);
  EXPECT_EQ(out[2], 0.0f);
  EXPECT_THROW(OriginalParzenEvaluator(p, {1, 2}, {1, 2}), Error);
}

}  // namespace
}  // namespace periskin
