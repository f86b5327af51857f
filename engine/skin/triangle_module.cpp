#include "skin/triangle_module.h"

#include <cmath>

namespace periskin {

std::array<ModuleTaxel, kTaxelsPerTriangle> triangle_module_layout(double corner_angle,
                                                                   double pitch) {
  // (slot, angle from the slot-1 corner in degrees, distance in pitches)
  struct Site {
    int slot;
    double deg;
    double pitches;
  };
  static constexpr double kCorner = 1.7320508075688772;  // sqrt(3)
  static constexpr Site kSites[kTaxelsPerTriangle] = {
      {3, 0, 0},   {1, 0, kCorner}, {2, 30, 1},        {4, 90, 1},   {5, 120, kCorner},
      {7, 150, 1}, {8, 210, 1},     {9, 240, kCorner}, {11, 270, 1}, {0, 330, 1}};
  std::array<ModuleTaxel, kTaxelsPerTriangle> out;
  for (int i = 0; i < kTaxelsPerTriangle; ++i) {
    const Site& s = kSites[i];
    const double a = corner_angle + deg2rad(s.deg);
    out[static_cast<std::size_t>(i)] = {s.slot, s.pitches * pitch * Vec2(std::cos(a), std::sin(a))};
  }
  return out;
}

std::vector<ModulePlacement> tile_module_strips(const std::vector<ModuleStrip>& strips,
                                                double side) {
  const double width = side * std::sqrt(3.0) / 2;
  const double n = static_cast<double>(strips.size());
  std::vector<ModulePlacement> out;
  for (std::size_t j = 0; j < strips.size(); ++j) {
    const double u = (static_cast<double>(j) - (n - 1) / 2) * width;
    for (int r = strips[j].first_row; r < strips[j].first_row + strips[j].rows; ++r) {
      const bool to_plus_u = ((static_cast<int>(j) + r) % 2 + 2) % 2 == 0;
      ModulePlacement p;
      p.strip = static_cast<int>(j);
      p.row = r;
      // The centroid is a third of the strip width from the base edge.
      p.centroid = Vec2(u + (to_plus_u ? -width / 6 : width / 6), r * side / 2);
      p.corner_angle = to_plus_u ? 0.0 : kPi;
      out.push_back(p);
    }
  }
  return out;
}

}  // namespace periskin
