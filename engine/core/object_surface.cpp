#include "core/object_surface.h"

#include <algorithm>
#include <cmath>

namespace periskin {

ObjectSurface ObjectSurface::sphere(double radius) {
  ObjectSurface s;
  s.kind = Kind::Sphere;
  s.size = Vec3(radius, 0, 0);
  return s;
}

ObjectSurface ObjectSurface::box(const Vec3& half_extents, const Mat3& rotation) {
  ObjectSurface s;
  s.kind = Kind::Box;
  s.size = half_extents;
  s.rotation = rotation;
  return s;
}

ObjectSurface ObjectSurface::dumbbell(double ball_radius, double ball_offset, double bar_radius,
                                      const Mat3& rotation) {
  ObjectSurface s;
  s.kind = Kind::Dumbbell;
  s.size = Vec3(ball_radius, ball_offset, bar_radius);
  s.rotation = rotation;
  return s;
}

bool ObjectSurface::finite() const {
  return size.allFinite() && rotation.allFinite() && (size.array() >= 0.0).all();
}

namespace {

SurfaceQuery sphere_query(const Vec3& p, double r) {
  SurfaceQuery q;
  const double n = p.norm();
  // At the very centre any direction is as near: take the local z (deterministic).
  const Vec3 dir = n > 0 ? Vec3(p / n) : Vec3::UnitZ();
  q.nearest = dir * r;
  q.inside = n < r;
  q.depth = q.inside ? r - n : 0.0;
  return q;
}

// p in the box's own axes.
SurfaceQuery box_query(const Vec3& p, const Vec3& h) {
  SurfaceQuery q;
  const Vec3 clamped = p.cwiseMax(-h).cwiseMin(h);
  if (clamped != p) {
    q.nearest = clamped;
    return q;
  }
  // Inside: push out through the nearest face.
  int axis = 0;
  double depth = h.x() - std::abs(p.x());
  for (int i = 1; i < 3; ++i)
    if (h[i] - std::abs(p[i]) < depth) {
      depth = h[i] - std::abs(p[i]);
      axis = i;
    }
  q.nearest = p;
  q.nearest[axis] = p[axis] < 0 ? -h[axis] : h[axis];
  q.inside = depth > 0;
  q.depth = std::max(depth, 0.0);
  return q;
}

// A flat-capped cylinder along x (p in its axes), radius r, half length l.
SurfaceQuery bar_query(const Vec3& p, double r, double l) {
  SurfaceQuery q;
  const double radial = std::hypot(p.y(), p.z());
  const double axial = std::abs(p.x());
  const Vec3 ring = radial > 0 ? Vec3(0, p.y() / radial, p.z() / radial) : Vec3(0, 0, 1);
  if (radial > r || axial > l) {
    q.nearest = Vec3(std::clamp(p.x(), -l, l), 0, 0) + ring * std::min(radial, r);
    return q;
  }
  const double to_side = r - radial, to_cap = l - axial;
  q.inside = true;
  if (to_side <= to_cap) {
    q.nearest = Vec3(p.x(), 0, 0) + ring * r;
    q.depth = to_side;
  } else {
    q.nearest = Vec3(p.x() < 0 ? -l : l, p.y(), p.z());
    q.depth = to_cap;
  }
  return q;
}

}  // namespace

SurfaceQuery ObjectSurface::query(const Vec3& p) const {
  switch (kind) {
    case Kind::Point:
      return {};
    case Kind::Sphere:
      return sphere_query(p, size.x());
    case Kind::Box: {
      SurfaceQuery q = box_query(rotation.transpose() * p, size);
      q.nearest = rotation * q.nearest;
      return q;
    }
    case Kind::Dumbbell: {
      const Vec3 local = rotation.transpose() * p;
      const double rb = size.x(), off = size.y(), rbar = size.z();
      SurfaceQuery parts[3];
      for (int k = 0; k < 2; ++k) {
        const Vec3 c(k == 0 ? -off : off, 0, 0);
        parts[k] = sphere_query(local - c, rb);
        parts[k].nearest += c;
      }
      parts[2] = bar_query(local, rbar, off);
      // Outside every part: the nearest of the parts' surface points. Inside one:
      // the deepest containment (exact but where the bar meets a ball).
      const SurfaceQuery* best = nullptr;
      for (const SurfaceQuery& q : parts) {
        if (!best) {
          best = &q;
          continue;
        }
        if (q.inside != best->inside) {
          if (q.inside) best = &q;
          continue;
        }
        if (q.inside ? q.depth > best->depth
                     : (q.nearest - local).squaredNorm() < (best->nearest - local).squaredNorm())
          best = &q;
      }
      SurfaceQuery out = *best;
      out.nearest = rotation * out.nearest;
      return out;
    }
  }
  return {};
}

double ObjectSurface::extent_along(const Vec3& u) const {
  switch (kind) {
    case Kind::Point:
      return 0.0;
    case Kind::Sphere:
      return size.x();
    case Kind::Box: {
      const Vec3 local = rotation.transpose() * u;
      return local.cwiseAbs().dot(size);
    }
    case Kind::Dumbbell: {
      const double ux = std::abs((rotation.transpose() * u).x());
      const double balls = size.y() * ux + size.x();
      const double bar = size.y() * ux + size.z() * std::sqrt(std::max(0.0, 1.0 - ux * ux));
      return std::max(balls, bar);
    }
  }
  return 0.0;
}

double ObjectSurface::bounding_radius() const {
  switch (kind) {
    case Kind::Point:
      return 0.0;
    case Kind::Sphere:
      return size.x();
    case Kind::Box:
      return size.norm();
    case Kind::Dumbbell:
      return size.y() + std::max(size.x(), size.z());
  }
  return 0.0;
}

}  // namespace periskin
