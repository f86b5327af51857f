#include "plot/panel.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>

namespace periskin::plot {

namespace {

struct Extent {
  double min = std::numeric_limits<double>::infinity();
  double max = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    min = std::min(min, v);
    max = std::max(max, v);
  }
  void add(const std::vector<double>& v) {
    for (double x : v) add(x);
  }
  bool empty() const { return !(min <= max); }
};

Range shown(const std::optional<Range>& fixed, const Extent& e) {
  if (fixed) return *fixed;
  if (e.empty()) return {0.0, 1.0};
  // Snap to nice ticks when that costs little room; otherwise keep a small margin.
  const Range padded = padded_range(e.min, e.max, 0.03);
  const Range snapped = snapped_range(padded_range(e.min, e.max, 0.0));
  const double span = padded_range(e.min, e.max, 0.0).span();
  const bool cheap = snapped.min >= e.min - 0.08 * span && snapped.max <= e.max + 0.08 * span;
  return cheap ? snapped : padded;
}

}  // namespace

namespace {
// The extent of what every series puts on one axis: `add(extent, series)` for each.
template <class Add>
Extent extent_of(const std::vector<Series>& series, Add add) {
  Extent e;
  for (const Series& s : series) std::visit([&](const auto& v) { add(e, v); }, s);
  return e;
}
}  // namespace

Range Panel::shown_x_range() const {
  return shown(x_range, extent_of(series, [](Extent& e, const auto& v) {
                 using T = std::decay_t<decltype(v)>;
                 if constexpr (std::is_same_v<T, Bars>) {
                   e.add(v.left);
                   e.add(v.right);
                 } else if constexpr (std::is_same_v<T, XSpan>) {
                   e.add(v.from);
                   e.add(v.to);
                 } else if constexpr (std::is_same_v<T, Heatmap>) {
                   e.add(v.x.min);
                   e.add(v.x.max);
                 } else if constexpr (std::is_same_v<T, Line> || std::is_same_v<T, Band> ||
                                      std::is_same_v<T, VLine> || std::is_same_v<T, Text> ||
                                      std::is_same_v<T, XMarker> ||
                                      std::is_same_v<T, PointMarker>) {
                   e.add(v.x);
                 }
               }));
}

Range Panel::shown_y_range() const {
  return shown(y_range, extent_of(series, [](Extent& e, const auto& v) {
                 using T = std::decay_t<decltype(v)>;
                 if constexpr (std::is_same_v<T, Bars>) {
                   e.add(0.0);
                   e.add(v.height);
                 } else if constexpr (std::is_same_v<T, Band>) {
                   e.add(v.lower);
                   e.add(v.upper);
                 } else if constexpr (std::is_same_v<T, YSpan>) {
                   e.add(v.from);
                   e.add(v.to);
                 } else if constexpr (std::is_same_v<T, Heatmap>) {
                   e.add(v.y.min);
                   e.add(v.y.max);
                 } else if constexpr (std::is_same_v<T, Line> || std::is_same_v<T, HLine> ||
                                      std::is_same_v<T, Text> || std::is_same_v<T, PointMarker>) {
                   e.add(v.y);
                 }
               }));
}

Bars centred_bars(std::span<const double> x, std::span<const double> height, double width,
                  Color fill, std::string label, double offset) {
  Bars b;
  const std::size_t n = std::min(x.size(), height.size());
  for (std::size_t i = 0; i < n; ++i) {
    const double c = x[i] + offset;
    b.left.push_back(c - width / 2);
    b.right.push_back(c + width / 2);
    b.height.push_back(height[i]);
  }
  b.fill = fill;
  b.edge = fill.with_alpha(0);
  b.label = std::move(label);
  return b;
}

Color activation_colour(double value) {
  if (!std::isfinite(value)) value = 0;
  value = std::clamp(value, 0.0, 1.0);
  struct Stop {
    double at;
    float r, g, b;
  };
  // Dark at 0, a clear green at the threshold range (0.3-0.5), pale at 1.
  static constexpr Stop kStops[] = {{0.00, 0.16f, 0.18f, 0.22f},
                                    {0.20, 0.12f, 0.36f, 0.22f},
                                    {0.45, 0.16f, 0.62f, 0.30f},
                                    {0.75, 0.38f, 0.86f, 0.40f},
                                    {1.00, 0.85f, 0.98f, 0.60f}};
  // Rounded as ImGui rounds colours, so both backends give the same bytes.
  auto to_byte = [](float c) {
    return static_cast<std::uint8_t>(static_cast<int>(std::clamp(c, 0.0f, 1.0f) * 255.0f + 0.5f));
  };
  for (std::size_t i = 1; i < std::size(kStops); ++i) {
    if (value <= kStops[i].at) {
      const Stop& a = kStops[i - 1];
      const Stop& b = kStops[i];
      const float u = static_cast<float>((value - a.at) / (b.at - a.at));
      return {to_byte(a.r + u * (b.r - a.r)), to_byte(a.g + u * (b.g - a.g)),
              to_byte(a.b + u * (b.b - a.b)), 255};
    }
  }
  const Stop& l = kStops[std::size(kStops) - 1];
  return {to_byte(l.r), to_byte(l.g), to_byte(l.b), 255};
}

}  // namespace periskin::plot
