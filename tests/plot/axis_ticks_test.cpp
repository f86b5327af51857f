#include "plot/axis_ticks.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace periskin::plot {
namespace {

bool is_nice(double step) {
  const double m = step / std::pow(10.0, std::floor(std::log10(step)));
  for (double n : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (std::abs(m - n) < 1e-9) return true;
  return false;
}

TEST(NiceStep, IsOneTwoTwoAndAHalfOrFiveTimesAPowerOfTen) {
  for (double span : {0.3, 1.0, 7.0, 12.0, 0.0042, 250.0, 1e6, 3.3e-5})
    for (int target : {3, 5, 8}) {
      const double s = nice_step(span, target);
      EXPECT_TRUE(is_nice(s)) << span << " " << target << " -> " << s;
      const double intervals = span / s;
      EXPECT_GE(intervals, target / 2.0 - 1e-9) << span << " " << target;
      EXPECT_LE(intervals, 2.0 * target + 1e-9) << span << " " << target;
    }
  EXPECT_DOUBLE_EQ(nice_step(1.0, 5), 0.2);
  EXPECT_DOUBLE_EQ(nice_step(0.3, 6), 0.05);
  EXPECT_DOUBLE_EQ(nice_step(10.0, 4), 2.5);
  EXPECT_EQ(nice_step(0.0, 5), 1.0);
  EXPECT_EQ(nice_step(std::numeric_limits<double>::quiet_NaN(), 5), 1.0);
}

TEST(AxisTicks, MultiplesOfTheStepInsideTheRangeIncludingEnds) {
  const AxisTicks t = axis_ticks({-0.1, 0.2}, 6);
  EXPECT_DOUBLE_EQ(t.step, 0.05);
  ASSERT_EQ(t.values.size(), 7u);
  EXPECT_NEAR(t.values.front(), -0.1, 1e-12);
  EXPECT_NEAR(t.values.back(), 0.2, 1e-12);
  EXPECT_EQ(t.values[2], 0.0);  // exactly zero, so it prints as "0.00"
  EXPECT_EQ(t.decimals, 2);
  const AxisTicks u = axis_ticks({0.13, 0.91}, 4);
  for (double v : u.values) {
    EXPECT_GE(v, 0.13 - 1e-12);
    EXPECT_LE(v, 0.91 + 1e-12);
    EXPECT_NEAR(std::remainder(v, u.step), 0.0, 1e-9);
  }
  EXPECT_TRUE(axis_ticks({1.0, 1.0}, 5).values.empty());
}

TEST(Ranges, PaddingSnappingAndDegenerateInput) {
  const Range p = padded_range(0.0, 10.0, 0.1);
  EXPECT_DOUBLE_EQ(p.min, -1.0);
  EXPECT_DOUBLE_EQ(p.max, 11.0);
  const Range swapped = padded_range(10.0, 0.0, 0.0);
  EXPECT_DOUBLE_EQ(swapped.min, 0.0);
  EXPECT_DOUBLE_EQ(swapped.max, 10.0);
  const Range flat = padded_range(3.0, 3.0);
  EXPECT_LT(flat.min, 3.0);
  EXPECT_GT(flat.max, 3.0);
  const Range nan = padded_range(std::nan(""), 1.0);
  EXPECT_EQ(nan.min, 0.0);
  EXPECT_EQ(nan.max, 1.0);
  const Range s = snapped_range({0.013, 0.87}, 5);
  EXPECT_LE(s.min, 0.013);
  EXPECT_GE(s.max, 0.87);
  const double step = nice_step(0.87 - 0.013, 5);
  EXPECT_NEAR(std::remainder(s.min, step), 0.0, 1e-12);
  EXPECT_NEAR(std::remainder(s.max, step), 0.0, 1e-12);
  const Range exact = snapped_range({0.0, 1.0}, 5);  // already on ticks: unchanged
  EXPECT_DOUBLE_EQ(exact.min, 0.0);
  EXPECT_DOUBLE_EQ(exact.max, 1.0);
}

// Ticks on an axis of some pixels: neighbouring labels never closer than they need.
void expect_apart(const AxisTicks& t, Range r, double length_px, double label_px) {
  for (std::size_t i = 1; i < t.values.size(); ++i)
    EXPECT_GE((t.values[i] - t.values[i - 1]) / r.span() * length_px, label_px - 1e-9)
        << t.values[i - 1] << " and " << t.values[i];
}

TEST(FittedTicks, LabelsStandApartOnAnyLength) {
  const Range r{0.0, 1.0};
  // Room enough: the same ticks as axis_ticks.
  EXPECT_EQ(fitted_axis_ticks(r, 4, 400, 15).values, axis_ticks(r, 4).values);
  // Short axes: a larger nice step, down to the lowest tick alone.
  for (double length : {80.0, 50.0, 30.0, 16.0, 10.0, 1.0}) {
    const AxisTicks t = fitted_axis_ticks(r, 4, length, 15);
    ASSERT_FALSE(t.values.empty()) << length;
    expect_apart(t, r, length, 15);
    EXPECT_DOUBLE_EQ(t.values.front(), 0.0);
  }
  EXPECT_EQ(fitted_axis_ticks(r, 4, 50, 15).values, (std::vector<double>{0.0, 0.5, 1.0}));
  EXPECT_EQ(fitted_axis_ticks(r, 4, 10, 15).values.size(), 1u);
  // Whole numbers only (counts): no 0.25 samples.
  const AxisTicks counts = fitted_axis_ticks({0, 3}, 3, 200, 15, 1.0);
  EXPECT_EQ(counts.values, (std::vector<double>{0, 1, 2, 3}));
  EXPECT_EQ(counts.decimals, 0);
  EXPECT_EQ(fitted_axis_ticks({0, 1}, 3, 200, 15, 1.0).values, (std::vector<double>{0, 1}));
  // Empty and constant data give degenerate ranges; their ticks are as legible.
  for (const Range& degenerate : {padded_range(0.0, 0.0), padded_range(0.4, 0.4),
                                  padded_range(1234.5, 1234.5), padded_range(1e-9, 1e-9)}) {
    const AxisTicks t = fitted_axis_ticks(degenerate, 5, 60, 15);
    ASSERT_FALSE(t.values.empty());
    expect_apart(t, degenerate, 60, 15);
  }
  // Garbage lengths leave axis_ticks as it is (never a loop, never a crash).
  EXPECT_EQ(fitted_axis_ticks(r, 4, std::nan(""), 15).values, axis_ticks(r, 4).values);
  EXPECT_EQ(fitted_axis_ticks(r, 4, 100, std::nan("")).values, axis_ticks(r, 4).values);
  EXPECT_EQ(fitted_axis_ticks({0, 0}, 4, 100, 15).values, axis_ticks({0, 0}, 4).values);
}

TEST(TickLabels, DecimalsAndNoNegativeZero) {
  EXPECT_EQ(decimals_for_step(5.0), 0);
  EXPECT_EQ(decimals_for_step(0.5), 1);
  EXPECT_EQ(decimals_for_step(0.25), 2);
  EXPECT_EQ(decimals_for_step(0.05), 2);
  EXPECT_EQ(decimals_for_step(2e-4), 4);
  EXPECT_EQ(format_tick(-0.0000001, 2), "0.00");
  EXPECT_EQ(format_tick(-0.05, 2), "-0.05");
  EXPECT_EQ(format_tick(20.0, 0), "20");
  EXPECT_EQ(format_tick(1.5, 1), "1.5");
}

}  // namespace
}  // namespace periskin::plot
