#include "physics/contact_patch.h"

#include <algorithm>
#include <cmath>

namespace periskin {

double contact_patch_radius(const PhysicsParams& params, double curvature_radius,
                            double penetration) {
  const double depth = params.skin_compliance + std::max(0.0, penetration);
  const double a = std::sqrt(2.0 * std::max(0.0, curvature_radius) * depth);
  return std::clamp(a, params.min_patch_radius, params.max_patch_radius);
}

double patch_centre_pressure(const PhysicsParams& params, double force) {
  return std::clamp(255.0 * force / params.full_scale_force, 0.0, 255.0);
}

double taxel_pressure(double centre, double r, double a) {
  if (!(r <= a) || a <= 0) return 0.0;
  const double u = r / a;
  const double v = std::round(centre * std::sqrt(std::max(0.0, 1.0 - u * u)));
  return std::clamp(v, 1.0, 255.0);
}

PartTaxels::PartTaxels(const SkinPart& part) : id_(part.id), num_slots_(part.num_slots) {
  positions_.reserve(part.taxels.size());
  for (const Taxel& t : part.taxels) {
    positions_.push_back(t.position);
    normals_.push_back(t.normal);
    slots_.push_back(t.slot);
  }
  if (!positions_.empty()) {
    Vec3 lo = positions_.front(), hi = lo;
    for (const Vec3& p : positions_) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    centre_ = 0.5 * (lo + hi);
    for (const Vec3& p : positions_) radius_ = std::max(radius_, (p - centre_).norm());
  }
}

void PartTaxels::press(std::span<const PatchPoint> points, double radius, double centre_pressure,
                       std::vector<TaxelPress>& out) const {
  const std::size_t first = out.size();
  const double radius2 = radius * radius;
  for (const PatchPoint& pt : points) {
    if ((pt.position - centre_).norm() > radius_ + radius) continue;
    for (std::size_t i = 0; i < positions_.size(); ++i) {
      const double r2 = (positions_[i] - pt.position).squaredNorm();
      if (r2 > radius2 || normals_[i].dot(pt.normal) <= 0) continue;
      const double v = taxel_pressure(centre_pressure, std::sqrt(r2), radius);
      if (v > 0) out.push_back({slots_[i], v});
    }
  }
  // One entry per slot with its highest value, ascending slots.
  std::sort(out.begin() + static_cast<std::ptrdiff_t>(first), out.end(),
            [](const TaxelPress& a, const TaxelPress& b) {
              return a.slot != b.slot ? a.slot < b.slot : a.pressure > b.pressure;
            });
  const auto last =
      std::unique(out.begin() + static_cast<std::ptrdiff_t>(first), out.end(),
                  [](const TaxelPress& a, const TaxelPress& b) { return a.slot == b.slot; });
  out.erase(last, out.end());
}

}  // namespace periskin
