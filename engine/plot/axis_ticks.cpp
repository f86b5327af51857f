#include "plot/axis_ticks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace periskin::plot {

double nice_step(double span, int target) {
  if (!(span > 0.0) || !std::isfinite(span)) return 1.0;
  target = std::max(target, 1);
  const double raw = span / target;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double best = magnitude;
  double best_err = 1e300;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    const double step = m * magnitude;
    const double err = std::abs(std::log(span / step / target));
    if (err < best_err) {
      best_err = err;
      best = step;
    }
  }
  return best;
}

Range padded_range(double data_min, double data_max, double fraction) {
  if (!std::isfinite(data_min) || !std::isfinite(data_max)) return {0.0, 1.0};
  if (data_min > data_max) std::swap(data_min, data_max);
  if (data_min == data_max) {
    const double half = std::max(0.5, 0.1 * std::abs(data_min));
    return {data_min - half, data_max + half};
  }
  const double pad = (data_max - data_min) * std::max(0.0, fraction);
  return {data_min - pad, data_max + pad};
}

Range snapped_range(Range r, int target) {
  const double step = nice_step(r.span(), target);
  // A small tolerance keeps a bound that already sits on a multiple where it is.
  const double eps = 1e-9 * step;
  return {std::floor((r.min + eps) / step) * step, std::ceil((r.max - eps) / step) * step};
}

int decimals_for_step(double step) {
  if (!(step > 0.0) || !std::isfinite(step)) return 0;
  for (int d = 0; d <= 12; ++d) {
    const double scaled = step * std::pow(10.0, d);
    if (std::abs(scaled - std::round(scaled)) < 1e-6 * std::max(1.0, scaled)) return d;
  }
  return 12;
}

namespace {
// The multiples of `step` inside r.
AxisTicks ticks_with_step(Range r, double step) {
  AxisTicks t;
  t.step = step;
  t.decimals = decimals_for_step(t.step);
  if (!(r.span() > 0.0) || !std::isfinite(r.span())) return t;
  const double eps = 1e-9 * t.step;
  const long long first = static_cast<long long>(std::ceil((r.min - eps) / t.step));
  const long long last = static_cast<long long>(std::floor((r.max + eps) / t.step));
  for (long long k = first; k <= last && t.values.size() < 1000; ++k) {
    double v = static_cast<double>(k) * t.step;
    if (std::abs(v) < eps) v = 0.0;
    t.values.push_back(v);
  }
  return t;
}

// The nice step (1, 2, 2.5 or 5 times a power of ten) next above `step`.
double next_nice_step(double step) {
  const double magnitude = std::pow(10.0, std::floor(std::log10(step) + 1e-9));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * magnitude > step * (1 + 1e-9)) return m * magnitude;
  return 10.0 * magnitude;
}
}  // namespace

AxisTicks axis_ticks(Range r, int target) {
  return ticks_with_step(r, nice_step(r.span(), target));
}

AxisTicks fitted_axis_ticks(Range r, int target, double length_px, double label_px,
                            double min_step) {
  AxisTicks t = axis_ticks(r, target);
  if (!(r.span() > 0.0) || !std::isfinite(r.span()) || !(length_px > 0.0) ||
      !std::isfinite(length_px) || !std::isfinite(label_px))
    return t;
  const double px_per_unit = length_px / r.span();
  double step = t.step;
  if (min_step > 0 && std::isfinite(min_step))
    while (step < min_step * (1 - 1e-9)) step = next_nice_step(step);
  // Each step at least doubles the spacing; 60 of them is far beyond any axis.
  for (int i = 0; i < 60 && step * px_per_unit < label_px && step < r.span(); ++i)
    step = next_nice_step(step);
  if (step != t.step) t = ticks_with_step(r, step);
  if (t.values.size() >= 2 && t.step * px_per_unit < label_px)
    t.values.erase(t.values.begin() + 1, t.values.end());
  return t;
}

std::string format_tick(double value, int decimals) {
  decimals = std::clamp(decimals, 0, 12);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  std::string s(buf);
  // "-0", "-0.00" -> "0", "0.00"
  if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

}  // namespace periskin::plot
