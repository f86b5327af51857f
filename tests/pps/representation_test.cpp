#include "pps/representation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/rng.h"

namespace periskin {
namespace {

// 3 bins of width 1 over [0, 3]: easy numbers for hand computation.
PpsParams unit_params(Normalisation n = Normalisation::Probability, double sigma = 1.0) {
  PpsParams p;
  p.d_min = 0.0;
  p.d_max = 3.0;
  p.d_bins = 3;
  p.sigma_bins = sigma;
  p.normalisation = n;
  return p;
}

TEST(BinAxis, ExactRangeLimitsStayInside) {
  const BinAxis a{-0.1, 0.2, 20};
  EXPECT_EQ(a.index_of(-0.1), 0);
  EXPECT_EQ(a.index_of(0.2), 19);  // the original code indexed bin 20 (one past the end) here
  EXPECT_EQ(a.index_of(std::nextafter(0.2, 0.0)), 19);
  EXPECT_EQ(a.index_of(std::nextafter(0.2, 1.0)), -1);
  EXPECT_EQ(a.index_of(std::nextafter(-0.1, -1.0)), -1);
  EXPECT_EQ(a.index_of(std::numeric_limits<double>::quiet_NaN()), -1);
  EXPECT_EQ(a.index_of(std::numeric_limits<double>::infinity()), -1);
  const BinAxis b{0.0, 1.0, 4};
  EXPECT_EQ(b.index_of(0.25), 1);  // a left edge belongs to its bin
  EXPECT_EQ(b.index_of(0.5), 2);
  EXPECT_EQ(b.index_of(0.7499), 2);
  EXPECT_DOUBLE_EQ(b.centre(0), 0.125);
  EXPECT_DOUBLE_EQ(b.left_edge(3), 0.75);
}

TEST(Representation, TwoDIndexingIsRowMajorDByTtc) {
  const Representation2D r;  // 8 x 4 over [-0.1, 0.2] x [0, 1.2]
  const double wd = r.d_axis().width(), wt = r.ttc_axis().width();
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 4; ++j)
      EXPECT_EQ(r.bin_index(r.d_axis().centre(i), r.ttc_axis().centre(j)), i * 4 + j);
  EXPECT_EQ(r.bin_index(-0.1, 0.0), 0);
  EXPECT_EQ(r.bin_index(0.2, 1.2), 31);
  EXPECT_EQ(r.bin_index(0.2, 0.0), 28);
  EXPECT_EQ(r.bin_index(-0.1 + wd, 2 * wt), 1 * 4 + 2);
  EXPECT_EQ(r.bin_index(0.0, -0.01), -1);
  EXPECT_EQ(r.bin_index(0.0, 1.21), -1);
  EXPECT_EQ(r.bin_index(0.0, std::numeric_limits<double>::infinity()), -1);
  const Representation1D one;
  EXPECT_EQ(one.bin_index(0.0, 99.0), one.bin_index(0.0, 0.0));  // 1D ignores TTC
}

TEST(Representation, CountsAndFrequency) {
  Representation1D r(unit_params());
  EXPECT_TRUE(r.add_sample(0.5, true));
  EXPECT_TRUE(r.add_sample(0.5, true));
  EXPECT_TRUE(r.add_sample(0.5, false));
  EXPECT_TRUE(r.add_sample(2.5, false));
  EXPECT_FALSE(r.add_sample(3.5, true));  // out of range: nothing changes
  EXPECT_FALSE(r.add_sample(std::numeric_limits<double>::quiet_NaN(), true));
  EXPECT_EQ(r.positive_counts()[0], 2u);
  EXPECT_EQ(r.negative_counts()[0], 1u);
  EXPECT_EQ(r.negative_counts()[2], 1u);
  EXPECT_EQ(r.total_samples(), 4u);
  EXPECT_DOUBLE_EQ(r.frequency(0), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(r.frequency(1), 0.0);  // empty bin
  EXPECT_DOUBLE_EQ(r.frequency(2), 0.0);

  PpsParams strict = unit_params();
  strict.min_bin_samples = 4;
  Representation1D s(strict);
  s.set_counts({3, 4, 0}, {0, 0, 1});
  EXPECT_DOUBLE_EQ(s.frequency(0), 0.0);  // 3 samples < 4
  EXPECT_DOUBLE_EQ(s.frequency(1), 1.0);
}

// Bins past both ends of the range [0, 3], where no object is ever recorded: f = 0 for
// the kernel average (5 on each side for sigma 1: the kernel's reach).
double past_the_end(double x) {
  double s = 0;
  for (int k = 0; k < 5; ++k)
    for (double c : {3.5 + k, -0.5 - k}) s += std::exp(-0.5 * (x - c) * (x - c));
  return s;
}

// f = (1, 0.25, -): bins 0 and 1 sampled, bin 2 empty; kernel centres 0.5, 1.5, 2.5,
// sigma 1. The curve averages f over the sampled bins and the bins past the range's
// end, and falls off like the kernel beyond the last sampled bin's edge (x = 2).
double hand_curve(double x) {
  const double k0 = std::exp(-0.5 * (x - 0.5) * (x - 0.5));
  const double k1 = std::exp(-0.5 * (x - 1.5) * (x - 1.5));
  const double beyond = std::max(0.0, x - 2.0);
  return (k0 * 1.0 + k1 * 0.25) / (k0 + k1 + past_the_end(x)) *
         std::exp(-0.5 * beyond * beyond);
}

TEST(Representation, SmoothingMatchesHandComputedProbability) {
  Representation1D r(unit_params());
  r.set_counts({5, 1, 0}, {0, 3, 0});
  for (double x : {0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0}) {
    EXPECT_NEAR(r.smoothed(x), hand_curve(x), 1e-12) << x;
    EXPECT_NEAR(r.activation(x), r.smoothed(x), 2e-3) << x;  // the table, the same curve
  }
  // Inside the data the empty bin does not pull the curve toward 0: at the middle of the
  // last sampled bin it averages the two sampled bins (and the far-away range end).
  const double e05 = std::exp(-0.5);
  EXPECT_NEAR(r.smoothed(1.5), (e05 + 0.25) / (e05 + 1.0 + past_the_end(1.5)), 1e-12);
}

TEST(Representation, SmoothingMatchesHandComputedPeakOne) {
  Representation1D r(unit_params(Normalisation::PeakOne));
  r.set_counts({5, 1, 0}, {0, 3, 0});
  // The same curve divided by its maximum over the table grid (8 points per bin).
  double peak = 0;
  for (int k = 0; k <= 24; ++k) peak = std::max(peak, hand_curve(k / 8.0));
  for (double x : {0.0, 0.5, 1.5, 2.9}) {
    EXPECT_NEAR(r.smoothed(x), hand_curve(x) / peak, 1e-12) << x;
    EXPECT_NEAR(r.activation(x), hand_curve(x) / peak, 2e-3) << x;
  }
  double table_max = 0;
  for (float v : r.table().values) table_max = std::max(table_max, static_cast<double>(v));
  EXPECT_FLOAT_EQ(table_max, 1.0f);  // the original normalisation: peaks at 1
}

TEST(Representation, NoEdgeBiasThePeakStaysInTheFirstSampledBin) {
  // What every learning trajectory leaves: nothing nearer than the contact (here +8 cm,
  // bin 12 of [-0.1, 0.2] in 20 bins), f highest at the contact and lower beyond.
  for (Normalisation n : {Normalisation::Probability, Normalisation::PeakOne}) {
    PpsParams p;
    p.normalisation = n;
    Representation1D r(p);
    std::vector<std::uint32_t> pos(20, 0), neg(20, 0);
    for (int b = 12; b < 20; ++b) {
      pos[b] = b == 12 ? 60 : 30;
      neg[b] = b == 12 ? 40 : 70;
    }
    r.set_counts(pos, neg);
    double best = -1, at = 0;
    for (int k = 0; k <= 3000; ++k) {
      const double d = -0.1 + 0.3 * k / 3000.0;
      if (r.smoothed(d) > best) best = r.smoothed(d), at = d;
    }
    // In the first sampled bin [0.08, 0.095], or a few mm before it where the fall-off
    // starts (quadratically: flat at the data's edge).
    EXPECT_GE(at, 0.08 - 0.004) << to_string(n);
    EXPECT_LE(at, 0.095) << to_string(n);
    // 0 where the data do not reach: two bins below the contact little, four bins below
    // nothing at all.
    EXPECT_LT(r.activation(0.05), 0.2 * best) << to_string(n);
    EXPECT_LT(r.activation(0.02), 1e-3) << to_string(n);
  }
}

TEST(Representation, TheCurveFallsOffTowardTheEndOfTheRange) {
  // Uniform data over the whole range: flat inside, half way down at both ends (the
  // field ends there: nothing is recorded beyond). As a probability, to read f itself.
  PpsParams p;
  p.normalisation = Normalisation::Probability;
  Representation1D r(p);
  r.set_counts(std::vector<std::uint32_t>(20, 30), std::vector<std::uint32_t>(20, 70));
  EXPECT_NEAR(r.smoothed(0.05), 0.3, 1e-3);
  EXPECT_NEAR(r.smoothed(0.2), 0.3 * 0.5, 0.02);
  EXPECT_NEAR(r.smoothed(-0.1), 0.3 * 0.5, 0.02);
  // An object entering the field at its far end meets a rising activation, not a step.
  EXPECT_LT(r.activation(0.199), 0.6 * r.activation(0.15));
}

TEST(Representation, BinsBelowTheMinimumCountAsUnsampled) {
  PpsParams p = unit_params();
  p.min_bin_samples = 10;
  Representation1D r(p);
  r.set_counts({20, 1, 0}, {20, 2, 0});  // bin 1 holds 3 samples: not enough
  EXPECT_NEAR(r.smoothed(0.5), 0.5 / (1.0 + past_the_end(0.5)), 1e-12);
  EXPECT_NEAR(r.smoothed(1.5),  // beyond the data
              0.5 * std::exp(-0.5) / (std::exp(-0.5) + past_the_end(1.5)) * std::exp(-0.125),
              1e-12);
  EXPECT_EQ(r.frequency(1), 0.0);
}

TEST(Representation, ActivationIsAProbabilityAndZeroOutsideTheRange) {
  Rng rng(3);
  for (double sigma : {0.25, 1.0, 4.0}) {
    for (Normalisation n : {Normalisation::Probability, Normalisation::PeakOne}) {
      PpsParams p;
      p.sigma_bins = sigma;
      p.normalisation = n;
      Representation1D r(p);
      std::vector<std::uint32_t> pos(20), neg(20);
      for (int b = 0; b < 20; ++b) {
        pos[b] = static_cast<std::uint32_t>(rng.uniform_int(0, 50));
        neg[b] = static_cast<std::uint32_t>(rng.uniform_int(0, 50));
      }
      r.set_counts(pos, neg);
      double worst = 0;
      for (int k = 0; k <= 3000; ++k) {
        const double d = -0.1 + 0.3 * k / 3000.0;
        const double a = r.activation(d);
        ASSERT_GE(a, 0.0);
        ASSERT_LE(a, 1.0);
        worst = std::max(worst, std::abs(a - r.smoothed(d)));
      }
      EXPECT_LT(worst, 3e-3) << "sigma " << sigma;
      EXPECT_EQ(r.activation(-0.1 - 1e-9), 0.0);
      EXPECT_EQ(r.activation(0.2 + 1e-9), 0.0);
      EXPECT_EQ(r.activation(std::numeric_limits<double>::quiet_NaN()), 0.0);
    }
  }
}

TEST(Representation, TwoDTableStaysCloseToTheExactCurve) {
  Rng rng(11);
  Representation2D r;
  std::vector<std::uint32_t> pos(32), neg(32);
  for (int b = 0; b < 32; ++b) {
    pos[b] = static_cast<std::uint32_t>(rng.uniform_int(0, 30));
    neg[b] = static_cast<std::uint32_t>(rng.uniform_int(0, 30));
  }
  r.set_counts(pos, neg);
  double worst = 0;
  for (int i = 0; i <= 120; ++i)
    for (int j = 0; j <= 60; ++j) {
      const double d = -0.1 + 0.3 * i / 120.0, t = 1.2 * j / 60.0;
      const double a = r.activation(d, t);
      ASSERT_GE(a, 0.0);
      ASSERT_LE(a, 1.0);
      worst = std::max(worst, std::abs(a - r.smoothed(d, t)));
    }
  EXPECT_LT(worst, 1e-2);
  EXPECT_EQ(r.activation(0.0, -0.1), 0.0);
  EXPECT_EQ(r.activation(0.0, 1.3), 0.0);
}

TEST(Representation, TableIsRebuiltWhenCountsChange) {
  Representation1D r(unit_params());
  EXPECT_EQ(r.activation(0.5), 0.0);
  r.add_sample(0.5, true);
  const double after_one = r.activation(0.5);
  EXPECT_GT(after_one, 0.0);
  const LearningSample negatives[3] = {{0.5, 0, false}, {0.6, 0, false}, {9.0, 0, false}};
  EXPECT_EQ(r.add_samples(negatives), 2);  // the last is out of range
  EXPECT_LT(r.activation(0.5), after_one);
  r.clear();
  EXPECT_EQ(r.total_samples(), 0u);
  EXPECT_EQ(r.activation(0.5), 0.0);
}

TEST(Representation, SetCountsRejectsWrongSizes) {
  Representation1D r;
  EXPECT_THROW(r.set_counts(std::vector<std::uint32_t>(19), std::vector<std::uint32_t>(20)), Error);
  EXPECT_THROW(r.set_counts(std::vector<std::uint32_t>(20), std::vector<std::uint32_t>(21)), Error);
  EXPECT_EQ(r.total_samples(), 0u);
}

TEST(Representation, TinySigmaGivesTheBinFrequencyNotNaN) {
  Representation1D r(unit_params(Normalisation::Probability, 0.01));
  r.set_counts({3, 1, 0}, {1, 1, 4});
  EXPECT_NEAR(r.activation(0.5), 0.75, 1e-6);
  EXPECT_NEAR(r.activation(1.5), 0.5, 1e-6);
  EXPECT_NEAR(r.activation(2.5), 0.0, 1e-6);
  for (float v : r.table().values) EXPECT_TRUE(std::isfinite(v));
}

TEST(Representation, TypedClassesFixTheModality) {
  PpsParams p2 = PpsParams::two_dimensional();
  EXPECT_EQ(Representation1D(p2).modality(), Modality::D1);
  EXPECT_EQ(Representation1D(p2).bin_count(), 8);
  EXPECT_EQ(Representation2D(PpsParams{}).modality(), Modality::D2);
  PpsParams bad;
  bad.d_bins = 0;
  EXPECT_THROW(Representation1D{bad}, Error);
}

}  // namespace
}  // namespace periskin
