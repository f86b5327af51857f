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

TEST(Representation, SmoothingMatchesHandComputedProbability) {
  Representation1D r(unit_params());
  r.set_counts({5, 0, 0}, {0, 0, 0});  // f = (1, 0, 0), kernel centres 0.5, 1.5, 2.5, sigma 1
  const double e05 = std::exp(-0.5), e2 = std::exp(-2.0);
  EXPECT_NEAR(r.smoothed(0.5), 1.0 / (1.0 + e05 + e2), 1e-12);
  EXPECT_NEAR(r.smoothed(1.5), e05 / (e05 + 1.0 + e05), 1e-12);
  const double e1125 = std::exp(-1.125), e3125 = std::exp(-3.125);  // x = 0: u = 0.5, 1.5, 2.5
  EXPECT_NEAR(r.smoothed(0.0), std::exp(-0.125) / (std::exp(-0.125) + e1125 + e3125), 1e-12);
  // The table interpolates the same curve.
  for (double x : {0.0, 0.5, 1.0, 1.5, 2.2, 3.0})
    EXPECT_NEAR(r.activation(x), r.smoothed(x), 2e-3) << x;
}

TEST(Representation, SmoothingMatchesHandComputedPeakOne) {
  Representation1D r(unit_params(Normalisation::PeakOne));
  r.set_counts({1, 1, 0}, {0, 3, 0});  // f = (1, 0.25, 0)
  // Raw curve g(x) = exp(-(x-0.5)^2/2) + 0.25 exp(-(x-1.5)^2/2): its maximum over the table
  // grid (8 points per bin) is found by brute force on the same grid.
  const auto g = [](double x) {
    return std::exp(-0.5 * (x - 0.5) * (x - 0.5)) + 0.25 * std::exp(-0.5 * (x - 1.5) * (x - 1.5));
  };
  double peak = 0;
  for (int k = 0; k <= 24; ++k) peak = std::max(peak, g(k / 8.0));
  for (double x : {0.0, 0.5, 1.5, 2.9}) {
    EXPECT_NEAR(r.smoothed(x), g(x) / peak, 1e-12) << x;
    EXPECT_NEAR(r.activation(x), g(x) / peak, 2e-3) << x;
  }
  double table_max = 0;
  for (float v : r.table().values) table_max = std::max(table_max, static_cast<double>(v));
  EXPECT_FLOAT_EQ(table_max, 1.0f);  // the original normalisation: peaks at 1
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
