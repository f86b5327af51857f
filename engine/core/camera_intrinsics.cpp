#include "core/camera_intrinsics.h"

#include <cmath>

#include "core/error.h"

namespace periskin {

void CameraIntrinsics::validate(const std::string& prefix) const {
  auto check = [&](bool ok, const char* field, const std::string& what) {
    if (!ok) throw Error(what, {"", 0, 0, prefix + "." + field});
  };
  check(width >= 16 && width <= 4096, "width", "must be in [16, 4096] px");
  check(height >= 16 && height <= 4096, "height", "must be in [16, 4096] px");
  check(std::isfinite(fx) && fx >= 1 && fx <= 1e5, "fx", "must be in [1, 100000] px");
  check(std::isfinite(fy) && fy >= 1 && fy <= 1e5, "fy", "must be in [1, 100000] px");
  check(std::isfinite(cx) && cx >= 0 && cx <= width - 1, "cx",
        "must lie inside the image (0 .. width - 1)");
  check(std::isfinite(cy) && cy >= 0 && cy <= height - 1, "cy",
        "must lie inside the image (0 .. height - 1)");
  const double limit = 10;
  check(std::isfinite(k1) && std::abs(k1) <= limit, "k1", "must be finite and within +-10");
  check(std::isfinite(k2) && std::abs(k2) <= limit, "k2", "must be finite and within +-10");
  check(std::isfinite(p1) && std::abs(p1) <= limit, "p1", "must be finite and within +-10");
  check(std::isfinite(p2) && std::abs(p2) <= limit, "p2", "must be finite and within +-10");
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
