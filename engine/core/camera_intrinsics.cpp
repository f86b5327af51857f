#include "core/camera_intrinsics.h"

#include <cmath>

#include "core/limits.h"
#include "core/validation.h"

namespace periskin {

void CameraIntrinsics::validate(const std::string& prefix) const {
  const FieldCheck check(prefix);
  check.count("width", width, limits::kMinImageSide, limits::kMaxImageSide);
  check.count("height", height, limits::kMinImageSide, limits::kMaxImageSide);
  check.in_range("fx", fx, Interval::closed(1, 1e5), "px");
  check.in_range("fy", fy, Interval::closed(1, 1e5), "px");
  // The principal point inside the image.
  check.in_range("cx", cx, Interval::closed(0, width - 1), "px");
  check.in_range("cy", cy, Interval::closed(0, height - 1), "px");
  const Interval distortion = Interval::closed(-10, 10);
  check.in_range("k1", k1, distortion);
  check.in_range("k2", k2, distortion);
  check.in_range("p1", p1, distortion);
  check.in_range("p2", p2, distortion);
}

Vec2 CameraIntrinsics::distort(const Vec2& n) const {
  const double x = n.x(), y = n.y();
  const double r2 = x * x + y * y;
  const double radial = 1 + k1 * r2 + k2 * r2 * r2;
  return {x * radial + 2 * p1 * x * y + p2 * (r2 + 2 * x * x),
          y * radial + p1 * (r2 + 2 * y * y) + 2 * p2 * x * y};
}

Vec2 CameraIntrinsics::undistort(const Vec2& d) const {
  if (!has_distortion()) return d;
  // Fixed-point iteration x <- (d - tangential(x)) / radial(x), as OpenCV's
  // undistortPoints does; converges for the moderate distortion of real lenses.
  Vec2 x = d;
  for (int i = 0; i < 20; ++i) {
    const double r2 = x.squaredNorm();
    const double radial = 1 + k1 * r2 + k2 * r2 * r2;
    const Vec2 tangential(2 * p1 * x.x() * x.y() + p2 * (r2 + 2 * x.x() * x.x()),
                          p1 * (r2 + 2 * x.y() * x.y()) + 2 * p2 * x.x() * x.y());
    if (!(std::abs(radial) > 1e-9)) break;
    x = (d - tangential) / radial;
  }
  return x;
}

std::optional<Vec2> CameraIntrinsics::project(const Vec3& p) const {
  if (!p.allFinite() || p.z() <= 0) return std::nullopt;
  const Vec2 d = distort(Vec2(p.x() / p.z(), p.y() / p.z()));
  return Vec2(fx * d.x() + cx, fy * d.y() + cy);
}

bool CameraIntrinsics::in_image(const Vec2& px, double margin) const {
  return px.allFinite() && px.x() >= -0.5 + margin && px.y() >= -0.5 + margin &&
         px.x() <= width - 0.5 - margin && px.y() <= height - 0.5 - margin;
}

}  // namespace periskin
