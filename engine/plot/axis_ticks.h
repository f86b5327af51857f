// Axis arithmetic for plots: "nice" tick steps, padded ranges, tick labels.
//
// Pure functions with no drawing, so that the PNG figure plotter and the GUI's
// ImGui plot widget place ticks the same way. A nice step is 1, 2, 2.5 or 5 times
// a power of ten; ticks are the multiples of the step inside the range.
#pragma once

#include <string>
#include <vector>

namespace periskin::plot {

struct Range {
  double min = 0.0;
  double max = 1.0;
  double span() const { return max - min; }
};

// The nice step that cuts `span` into about `target` intervals (never fewer than
// target / 2 nor more than 2 * target). 1 for a span that is not positive and finite.
double nice_step(double span, int target = 5);

// Pads [data_min, data_max] by `fraction` of its span on both sides. A degenerate
// range (min == max) becomes value +- 0.5 (or +- 10% of |value| when larger); NaN or
// infinite bounds give [0, 1]; min > max is swapped.
Range padded_range(double data_min, double data_max, double fraction = 0.05);

// Extends [min, max] outwards to the nearest multiples of nice_step(span, target).
Range snapped_range(Range r, int target = 5);

struct AxisTicks {
  double step = 1.0;
  std::vector<double> values;  // multiples of step inside [min, max] (end points included)
  int decimals = 0;            // digits after the point that show every tick exactly
};

AxisTicks axis_ticks(Range r, int target = 5);

// The ticks of an axis `length_px` long whose labels need `label_px` each (their
// height on a y axis, their widest width plus a gap on an x axis): axis_ticks(r,
// target), then, while neighbouring labels would overlap, the next larger nice step;
// when even two labels cannot stand apart, the lowest tick alone. `min_step` keeps
// steps at or above it (1 for counts: no ticks between whole numbers). Empty and
// constant data give degenerate ranges: their ticks stay as legible as any.
AxisTicks fitted_axis_ticks(Range r, int target, double length_px, double label_px,
                            double min_step = 0);

// Decimals needed to print multiples of `step` (0.25 -> 2, 5 -> 0, 0.1 -> 1).
int decimals_for_step(double step);
// "0.05", "-1.5", "20"; never "-0".
std::string format_tick(double value, int decimals);

}  // namespace periskin::plot
