#include "sim/object_movers.h"

namespace periskin {

std::string_view to_string(ApproachPhase p) {
  switch (p) {
    case ApproachPhase::Approaching:
      return "approaching";
    case ApproachPhase::Pressing:
      return "pressing";
    case ApproachPhase::Withdrawing:
      return "withdrawing";
  }
  return "?";
}

Vec3 throw_velocity(const Vec3& from, const Vec3& target, double speed, const Vec3& gravity) {
  const Vec3 delta = target - from;
  const double distance = delta.norm();
  if (distance < 1e-9 || speed <= 0) return Vec3::Zero();
  // Flight time of the straight-line speed, then the velocity whose parabola
  // passes through the target at that time: from + v T + g T^2 / 2 = target.
  const double t = distance / speed;
  return delta / t - 0.5 * gravity * t;
}

}  // namespace periskin
