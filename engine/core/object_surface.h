// The surface of an object as the robot knows it: a sphere, a box or a dumbbell
// (two balls joined by a bar), oriented in the common frame, so that the
// peripersonal space can measure the distance D to the real surface of a cube or a
// toy rather than to its bounding sphere. Physics describes its objects with it,
// perception passes it on (or only a radius, or nothing), pps reads it; none of
// them needs to know the others (nor Bullet).
//
// Points are given relative to the object's centre, with the axes of the common
// frame; `rotation` turns the object's own axes into the common frame.
#pragma once

#include "core/math.h"

namespace periskin {

// Where a point is relative to a surface: the nearest surface point and whether the
// point is inside the solid (then `depth` is its distance to the surface, else 0).
struct SurfaceQuery {
  Vec3 nearest = Vec3::Zero();  // relative to the object's centre, common axes
  bool inside = false;
  double depth = 0;  // m, > 0 only inside
};

struct ObjectSurface {
  // Point: nothing known but the centre (the original code's events without a radius).
  enum class Kind { Point, Sphere, Box, Dumbbell };
  Kind kind = Kind::Point;
  // Sphere: (radius, -, -); Box: half extents along its axes; Dumbbell: (ball radius,
  // ball centre offset along its x axis, bar radius); the bar joins the ball centres.
  Vec3 size = Vec3::Zero();
  Mat3 rotation = Mat3::Identity();  // object axes -> common frame

  static ObjectSurface point() { return {}; }
  static ObjectSurface sphere(double radius);
  static ObjectSurface box(const Vec3& half_extents, const Mat3& rotation);
  static ObjectSurface dumbbell(double ball_radius, double ball_offset, double bar_radius,
                                const Mat3& rotation);

  bool known() const { return kind != Kind::Point; }
  // Finite sizes and rotation (non-negative sizes).
  bool finite() const;

  // The surface point nearest to `p` (relative to the centre); for a point inside,
  // the nearest point on the surface and the depth.
  SurfaceQuery query(const Vec3& p) const;
  // How far the solid reaches from its centre along the unit direction u (its support
  // function): the radius for a sphere, the half edge along a face normal of a box.
  double extent_along(const Vec3& u) const;
  // Radius of the smallest sphere about the centre that holds the solid.
  double bounding_radius() const;
};

}  // namespace periskin
