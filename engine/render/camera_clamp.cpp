#include "render/camera_clamp.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace periskin {

namespace {

double box_distance(const Vec3& q, const Vec3& half) {
  const Vec3 d = q.cwiseAbs() - half;
  return d.cwiseMax(0.0).norm() + std::min(d.maxCoeff(), 0.0);
}

// A cylinder of radius r and half length h along z.
double cylinder_distance(const Vec3& q, double r, double h) {
  const Eigen::Vector2d d(q.head<2>().norm() - r, std::abs(q.z()) - h);
  return d.cwiseMax(0.0).norm() + std::min(d.maxCoeff(), 0.0);
}

double shape_distance(const ViewShape& s, const Vec3& p) {
  const Vec3 q = s.pose.inverse() * p;
  const Vec3 a = s.size.cwiseAbs();
  switch (s.kind) {
    case ViewShape::Kind::Box:
      return box_distance(q, a / 2);
    case ViewShape::Kind::Sphere:
      return q.norm() - a.x();
    case ViewShape::Kind::Ellipsoid: {
      const double k = (q.array() / a.array().max(1e-9)).matrix().norm();
      return (k - 1.0) * a.minCoeff();
    }
    case ViewShape::Kind::Cylinder:
      return cylinder_distance(q, std::max(a.x(), a.y()), a.z() / 2);
    case ViewShape::Kind::Capsule: {
      const double h = a.z() / 2;
      const Vec3 nearest(0, 0, std::clamp(q.z(), -h, h));
      return (q - nearest).norm() - a.x();
    }
  }
  return std::numeric_limits<double>::infinity();
}

}  // namespace

double clearance(const Vec3& p, std::span<const ViewShape> shapes) {
  double best = std::numeric_limits<double>::infinity();
  for (const ViewShape& s : shapes) {
    if (!all_finite(s.size) || !all_finite(s.pose.matrix())) continue;
    best = std::min(best, shape_distance(s, p));
  }
  return best;
}

double near_corner_factor(const Camera& camera, double aspect) {
  const double t = std::tan(camera.fovy / 2);
  return std::sqrt(1 + t * t * (1 + aspect * aspect));
}

Camera keep_clear(const Camera& camera, std::span<const ViewShape> shapes, double aspect) {
  Camera c = camera;
  if (!all_finite(c.target) || !std::isfinite(c.distance) || c.distance <= 0) return c;
  const Vec3 towards_eye = (c.eye() - c.target) / c.distance;
  if (clearance(c.eye(), shapes) < kEyeClearance) {
    // The clear distance nearest to the one asked for, along the line of sight: nearer
    // the target (zoomed out into the body) or farther (zoomed into it), nearer first.
    constexpr double kStep = 0.005, kClosest = 0.05, kFarthest = 20.0;  // as Camera::zoom's
    for (int k = 1; k * kStep < kFarthest; ++k) {
      const double nearer = c.distance - k * kStep, farther = c.distance + k * kStep;
      if (nearer >= kClosest &&
          clearance(c.target + towards_eye * nearer, shapes) >= kEyeClearance) {
        c.distance = nearer;
        break;
      }
      if (farther <= kFarthest &&
          clearance(c.target + towards_eye * farther, shapes) >= kEyeClearance) {
        c.distance = farther;
        break;
      }
    }
  }
  // The near plane's corners stay in the clear space around the eye.
  const double room = clearance(c.eye(), shapes);
  const double corner = near_corner_factor(c, aspect);
  if (std::isfinite(room) && c.near_clip * corner > 0.8 * room)
    c.near_clip = std::clamp(0.8 * room / corner, 0.001, c.near_clip);
  return c;
}

}  // namespace periskin
