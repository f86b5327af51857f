// Bullet collision shapes for the primitives of BodyShape and ObjectPrimitive, and
// the Eigen <-> Bullet conversions. PRIVATE to engine/physics: it is the only header
// that includes Bullet, and no public header includes it (the physics layer links
// Bullet privately, double precision: BT_USE_DOUBLE_PRECISION comes with the target).
#pragma once

#include <btBulletCollisionCommon.h>

#include <memory>

#include "core/math.h"
#include "robot/robot_model.h"

namespace periskin {

static_assert(sizeof(btScalar) == sizeof(double),
              "engine/physics needs the double-precision Bullet (bullet-float64)");

inline btVector3 to_bt(const Vec3& v) {
  return btVector3(v.x(), v.y(), v.z());
}
inline Vec3 to_eigen(const btVector3& v) {
  return Vec3(v.x(), v.y(), v.z());
}
btTransform to_bt(const Iso3& pose);
Iso3 to_eigen(const btTransform& t);

// Segments round a cylinder hull.
inline constexpr int kHullSegments = 24;

// A collision shape with BodyShape's conventions (centred on its frame, axis local z):
//   Box -> btBoxShape; Cylinder -> btCylinderShapeZ, or a convex hull of two rings when
//   tapered; Sphere -> btSphereShape; Capsule -> btCapsuleShapeZ; Ellipsoid -> a convex
//   hull of points on the ellipsoid (a sphere when the semi-axes are equal).
// `margin` is Bullet's collision margin; the shape's outer surface stays at the nominal
// size (hull points are pulled in by the margin that Bullet adds around them).
std::unique_ptr<btCollisionShape> make_primitive_shape(BodyShape::Kind kind, const Vec3& size,
                                                       double margin);

}  // namespace periskin
