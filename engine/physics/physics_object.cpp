#include "physics/physics_object.h"

#include <cmath>
#include <limits>
#include <string>

#include "core/error.h"
#include "core/validation.h"

namespace periskin {

// ---- [SECTION] Shapes ---------------------------------------------------------------------------
namespace {

// Toy proportions, in units of its size (half length).
constexpr double kToyBall = 0.4;    // radius of each end ball
constexpr double kToyOffset = 0.6;  // centre of each end ball on x
constexpr double kToyBar = 0.15;    // radius of the bar

}  // namespace

std::string_view object_shape_name(ObjectShape shape) {
  switch (shape) {
    case ObjectShape::Sphere:
      return "sphere";
    case ObjectShape::Cube:
      return "cube";
    case ObjectShape::Toy:
      return "toy";
  }
  return "unknown";
}

std::optional<ObjectShape> object_shape_from_name(std::string_view name) {
  for (const ObjectShape s : {ObjectShape::Sphere, ObjectShape::Cube, ObjectShape::Toy})
    if (object_shape_name(s) == name) return s;
  return std::nullopt;
}

std::vector<ObjectPrimitive> object_primitives(ObjectShape shape, double size) {
  using Kind = BodyShape::Kind;
  switch (shape) {
    case ObjectShape::Sphere:
      return {{Kind::Sphere, Iso3::Identity(), Vec3(size, 0, 0)}};
    case ObjectShape::Cube:
      return {{Kind::Box, Iso3::Identity(), Vec3(size, size, size)}};
    case ObjectShape::Toy: {
      std::vector<ObjectPrimitive> p;
      for (const double sign : {-1.0, 1.0}) {
        Iso3 at = Iso3::Identity();
        at.translation() = Vec3(sign * kToyOffset * size, 0, 0);
        p.push_back({Kind::Sphere, at, Vec3(kToyBall * size, 0, 0)});
      }
      // The bar's axis (local z) along the object's x.
      Iso3 bar = Iso3::Identity();
      bar.linear() = frame_from_z(Vec3::UnitX());
      const double r = kToyBar * size;
      p.push_back({Kind::Cylinder, bar, Vec3(r, r, 2 * kToyOffset * size)});
      return p;
    }
  }
  return {};
}

ObjectSurface object_surface(ObjectShape shape, double size, const Mat3& rotation) {
  switch (shape) {
    case ObjectShape::Sphere:
      return ObjectSurface::sphere(size);
    case ObjectShape::Cube:
      return ObjectSurface::box(Vec3::Constant(0.5 * size), rotation);
    case ObjectShape::Toy:
      return ObjectSurface::dumbbell(kToyBall * size, kToyOffset * size, kToyBar * size, rotation);
  }
  return ObjectSurface::point();
}

double object_surface_distance(ObjectShape shape, double size, const Iso3& pose, const Vec3& point) {
  const Vec3 p = point - pose.translation();
  const SurfaceQuery q = object_surface(shape, size, pose.linear()).query(p);
  return q.inside ? 0.0 : (q.nearest - p).norm();
}

double object_bounding_radius(ObjectShape shape, double size) {
  switch (shape) {
    case ObjectShape::Sphere:
      return size;
    case ObjectShape::Cube:
      return 0.5 * std::sqrt(3.0) * size;
    case ObjectShape::Toy:
      return (kToyOffset + kToyBall) * size;
  }
  return size;
}

double object_inner_radius(ObjectShape shape, double size) {
  switch (shape) {
    case ObjectShape::Sphere:
      return size;
    case ObjectShape::Cube:
      return 0.5 * size;
    case ObjectShape::Toy:
      return kToyBar * size;
  }
  return size;
}

double object_curvature_radius(ObjectShape shape, double size) {
  switch (shape) {
    case ObjectShape::Sphere:
      return size;
    case ObjectShape::Cube:
      return 0.5 * size;
    case ObjectShape::Toy:
      return kToyBall * size;
  }
  return size;
}

// ---- [SECTION] Spec -----------------------------------------------------------------------------
void validate_pose(const Iso3& pose, const std::string& field) {
  const FieldCheck check;
  check.require(all_finite(pose.matrix()), field, "must be finite (NaN or Inf in the pose)");
  const Mat3 r = pose.linear();
  const double off = ((r.transpose() * r) - Mat3::Identity()).cwiseAbs().maxCoeff();
  check.require(off < 1e-6 && r.determinant() >= 0, field,
                "the rotation is not a rotation (not orthonormal or a reflection)");
  check.require(pose.translation().norm() <= 1e5, field, "is absurdly far away (more than 100 km)");
}

void validate_velocity(const Vec3& v, double max_norm, const std::string& field) {
  const FieldCheck check;
  check.finite(field, v);
  check.require(v.norm() <= max_norm, field,
                "|v| = " + format_number(v.norm()) + " exceeds " + format_number(max_norm));
}

void validate_object_spec(const ObjectSpec& spec) {
  const FieldCheck check("object");
  check.require(object_shape_name(spec.shape) != "unknown", "shape", "unknown shape");
  check.in_range("size", spec.size, Interval::closed(kMinObjectSize, kMaxObjectSize), "m");
  check.in_range("mass", spec.mass, Interval::closed(kMinObjectMass, kMaxObjectMass), "kg");
  for (int i = 0; i < 4; ++i) check.in_range("color", spec.color[i], Interval::closed(0.0, 1.0));
  validate_pose(spec.pose, "object.pose");
  validate_velocity(spec.linear_velocity, kMaxObjectSpeed, "object.linear_velocity");
  validate_velocity(spec.angular_velocity, kMaxObjectSpin, "object.angular_velocity");
  check.in_range("friction", spec.friction, Interval::closed(0.0, 10.0));
  check.in_range("restitution", spec.restitution, Interval::closed(0.0, 1.0));
  check.in_range("rolling_friction", spec.rolling_friction, Interval::closed(0.0, 0.1));
}

}  // namespace periskin
