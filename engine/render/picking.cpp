#include "render/picking.h"

#include <algorithm>
#include <cmath>

#include "render/draw_order.h"

namespace periskin {

namespace {

// Height of a drawn taxel above the skin point it stands for (the renderer
// uses the same value, so a pick lands where the disc is seen).
constexpr double kTaxelLift = 0.0008;

// Smallest root of a t^2 + b t + c = 0 that is >= 0, if any, accepted by `ok`.
template <typename Accept>
std::optional<double> smallest_root(double a, double b, double c, Accept ok) {
  double roots[2];
  int n = 0;
  if (std::abs(a) < 1e-14) {
    if (std::abs(b) < 1e-14) return std::nullopt;
    roots[n++] = -c / b;
  } else {
    const double disc = b * b - 4 * a * c;
    if (disc < 0) return std::nullopt;
    const double s = std::sqrt(disc);
    roots[n++] = (-b - s) / (2 * a);
    roots[n++] = (-b + s) / (2 * a);
    if (roots[0] > roots[1]) std::swap(roots[0], roots[1]);
  }
  for (int i = 0; i < n; ++i)
    if (roots[i] >= 0 && ok(roots[i])) return roots[i];
  return std::nullopt;
}

std::optional<double> nearer(std::optional<double> a, std::optional<double> b) {
  if (!a) return b;
  if (!b) return a;
  return std::min(*a, *b);
}

std::optional<double> sphere_hit(const Vec3& o, const Vec3& d, const Vec3& centre, double r) {
  const Vec3 oc = o - centre;
  return smallest_root(d.dot(d), 2 * oc.dot(d), oc.dot(oc) - r * r, [](double) { return true; });
}

std::optional<double> box_hit(const Vec3& o, const Vec3& d, const Vec3& half) {
  double t_near = -1e300, t_far = 1e300;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d[i]) < 1e-15) {
      if (std::abs(o[i]) > half[i]) return std::nullopt;
      continue;
    }
    double t1 = (-half[i] - o[i]) / d[i], t2 = (half[i] - o[i]) / d[i];
    if (t1 > t2) std::swap(t1, t2);
    t_near = std::max(t_near, t1);
    t_far = std::min(t_far, t2);
  }
  if (t_near > t_far || t_far < 0) return std::nullopt;
  return t_near >= 0 ? t_near : t_far;
}

// Cap disc of radius r in the plane z = z0.
std::optional<double> cap_hit(const Vec3& o, const Vec3& d, double z0, double r) {
  if (std::abs(d.z()) < 1e-15) return std::nullopt;
  const double t = (z0 - o.z()) / d.z();
  if (t < 0) return std::nullopt;
  const Vec3 p = o + t * d;
  if (p.x() * p.x() + p.y() * p.y() > r * r) return std::nullopt;
  return t;
}

std::optional<double> tapered_cylinder_hit(const Vec3& o, const Vec3& d, double r0, double r1,
                                           double length) {
  const double h = length / 2;
  const double k = length > 0 ? (r1 - r0) / length : 0;
  const double c = r0 + k * h;  // radius at z = 0
  const double rz = c + k * o.z();
  const double a = d.x() * d.x() + d.y() * d.y() - k * k * d.z() * d.z();
  const double b = 2 * (o.x() * d.x() + o.y() * d.y() - k * d.z() * rz);
  const double cc = o.x() * o.x() + o.y() * o.y() - rz * rz;
  auto on_wall = [&](double t) {
    const double z = o.z() + t * d.z();
    return z >= -h && z <= h && c + k * z >= 0;
  };
  auto wall = smallest_root(a, b, cc, on_wall);
  return nearer(wall, nearer(cap_hit(o, d, h, r1), cap_hit(o, d, -h, r0)));
}

std::optional<double> capsule_hit(const Vec3& o, const Vec3& d, double r, double length) {
  const double h = length / 2;
  auto on_wall = [&](double t) { return std::abs(o.z() + t * d.z()) <= h; };
  auto wall = smallest_root(d.x() * d.x() + d.y() * d.y(), 2 * (o.x() * d.x() + o.y() * d.y()),
                            o.x() * o.x() + o.y() * o.y() - r * r, on_wall);
  return nearer(wall,
                nearer(sphere_hit(o, d, Vec3(0, 0, h), r), sphere_hit(o, d, Vec3(0, 0, -h), r)));
}

}  // namespace

std::optional<double> intersect(const Ray& ray, const ViewShape& shape) {
  if (!all_finite(shape.size) || !all_finite(shape.pose.matrix())) return std::nullopt;
  // Into the shape's frame; poses are rigid, so distances along the ray are kept.
  const Mat3 rt = shape.pose.linear().transpose();
  const Vec3 o = rt * (ray.origin - shape.pose.translation());
  const Vec3 d = rt * ray.direction;
  const Vec3& s = shape.size;
  switch (shape.kind) {
    case ViewShape::Kind::Box:
      return box_hit(o, d, s.cwiseAbs() / 2);
    case ViewShape::Kind::Sphere:
      return sphere_hit(o, d, Vec3::Zero(), std::abs(s.x()));
    case ViewShape::Kind::Ellipsoid: {
      const Vec3 axes = s.cwiseAbs();
      if (axes.minCoeff() <= 0) return std::nullopt;
      // In the frame scaled to a unit sphere the parameter t is unchanged.
      return sphere_hit(o.cwiseQuotient(axes), d.cwiseQuotient(axes), Vec3::Zero(), 1.0);
    }
    case ViewShape::Kind::Capsule:
      return capsule_hit(o, d, std::abs(s.x()), std::abs(s.z()));
    case ViewShape::Kind::Cylinder:
      return tapered_cylinder_hit(o, d, std::abs(s.x()), std::abs(s.y()), std::abs(s.z()));
  }
  return std::nullopt;
}

std::optional<PickHit> pick(const SceneView& scene, const Ray& ray, const PickOptions& options) {
  std::optional<PickHit> best;
  bool best_is_occluder = false;
  auto consider = [&](const PickHit& hit, bool occluder) {
    if (!best || hit.distance < best->distance) {
      best = hit;
      best_is_occluder = occluder;
    }
  };
  for (std::size_t i = 0; i < scene.shapes.size(); ++i) {
    const ViewShape& shape = scene.shapes[i];
    const bool pickable = shape.pick_id >= 0;
    if (!pickable && is_translucent(shape.color)) continue;
    if (auto t = intersect(ray, shape)) {
      PickHit hit{PickHit::Kind::Shape, int(i), shape.pick_id, *t, ray.origin + *t * ray.direction};
      consider(hit, !pickable);
    }
  }
  for (std::size_t i = 0; i < scene.taxels.size(); ++i) {
    const ViewTaxel& taxel = scene.taxels[i];
    const Vec3 n = taxel.normal.cast<double>().normalized();
    const double facing = ray.direction.dot(n);
    if (!(facing < -1e-6)) continue;  // seen from behind (or NaN)
    const Vec3 centre = taxel.position.cast<double>() + kTaxelLift * n;
    const double t = (centre - ray.origin).dot(n) / facing;
    if (!(t >= 0)) continue;
    const Vec3 p = ray.origin + t * ray.direction;
    const double reach = options.taxel_radius_scale * taxel.radius;
    if ((p - centre).squaredNorm() > reach * reach) continue;
    consider({PickHit::Kind::Taxel, int(i), -1, t, p}, false);
  }
  if (best && best_is_occluder) return std::nullopt;
  return best;
}

}  // namespace periskin
