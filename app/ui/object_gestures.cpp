#include "app/ui/object_gestures.h"

#include <cmath>
#include <limits>

namespace periskin::app {

Vec3 throw_target(const World& world, const ViewOptions& view, const Ray& ray) {
  if (const auto hit = pick_taxel(world, view, ray.origin, ray.direction)) {
    const SkinPart* part = world.skin().find(hit->part);
    const Taxel* taxel = world.find_taxel(*hit);
    if (part && taxel) return world.taxel_position(*part, *taxel);
  }
  const Vec3 d = ray.direction.normalized();
  double best = std::numeric_limits<double>::infinity();
  Vec3 best_point = ray.origin + d;  // no links at all: a metre ahead
  for (const Iso3& link : world.link_poses()) {
    const Vec3 c = link.translation();
    const double t = std::max(0.0, (c - ray.origin).dot(d));
    const Vec3 p = ray.origin + t * d;
    const double dist = (p - c).norm();
    if (dist < best) {
      best = dist;
      best_point = p;
    }
  }
  return best_point;
}

ThrowRequest throw_from_camera(const Camera& camera, const ObjectKind& kind, double speed,
                               const Vec3& target) {
  ThrowRequest r;
  r.object = kind;
  const Vec3 eye = camera.eye();
  const Vec3 to_target = target - eye;
  const double dist = to_target.norm();
  // A quarter of the way, at most 0.4 m: visible at once, still well before the robot.
  const double ahead = dist > 1e-9 ? std::min(0.4, 0.25 * dist) : 0.0;
  r.from = dist > 1e-9 ? Vec3(eye + to_target / dist * ahead) : eye;
  r.target = target;
  r.speed = speed;
  return r;
}

DragPlane drag_plane(const Camera& camera, const Vec3& point) {
  DragPlane p;
  p.point = point;
  const Vec3 n = camera.eye() - point;
  p.normal = n.norm() > 1e-12 ? Vec3(n.normalized()) : Vec3::UnitX();
  return p;
}

std::optional<Vec3> intersect(const DragPlane& plane, const Ray& ray) {
  const double denom = plane.normal.dot(ray.direction);
  if (std::abs(denom) < 1e-9) return std::nullopt;
  const double t = plane.normal.dot(plane.point - ray.origin) / denom;
  if (!(t > 0) || !std::isfinite(t)) return std::nullopt;
  return Vec3(ray.origin + t * ray.direction);
}

}  // namespace periskin::app
