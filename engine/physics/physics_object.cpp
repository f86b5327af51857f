#include "physics/physics_object.h"

#include <cmath>
#include <limits>
#include <string>

#include "core/error.h"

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
namespace {

[[noreturn]] void fail(const std::string& field, const std::string& what) {
  throw Error(what, SourceLocation("", 0, 0, field));
}

void check_range(const std::string& field, double v, double lo, double hi) {
  if (!std::isfinite(v)) fail(field, "must be a finite number");
  if (v < lo || v > hi)
    fail(field, std::to_string(v) + " is outside [" + std::to_string(lo) + ", " +
                    std::to_string(hi) + "]");
}

}  // namespace

void validate_pose(const Iso3& pose, const std::string& field) {
  if (!all_finite(pose.matrix())) fail(field, "must be finite (NaN or Inf in the pose)");
  const Mat3 r = pose.linear();
  const double off = ((r.transpose() * r) - Mat3::Identity()).cwiseAbs().maxCoeff();
  if (!(off < 1e-6) || r.determinant() < 0)
    fail(field, "the rotation is not a rotation (not orthonormal or a reflection)");
  if (pose.translation().norm() > 1e5) fail(field, "is absurdly far away (more than 100 km)");
}

void validate_velocity(const Vec3& v, double max_norm, const std::string& field) {
  if (!all_finite(v)) fail(field, "must be finite (NaN or Inf)");
  if (v.norm() > max_norm)
    fail(field, "|v| = " + std::to_string(v.norm()) + " exceeds " + std::to_string(max_norm));
}

void validate_object_spec(const ObjectSpec& spec) {
  if (object_shape_name(spec.shape) == "unknown") fail("object.shape", "unknown shape");
  check_range("object.size", spec.size, kMinObjectSize, kMaxObjectSize);
  check_range("object.mass", spec.mass, kMinObjectMass, kMaxObjectMass);
  for (int i = 0; i < 4; ++i) check_range("object.color", spec.color[i], 0.0, 1.0);
  validate_pose(spec.pose, "object.pose");
  validate_velocity(spec.linear_velocity, kMaxObjectSpeed, "object.linear_velocity");
  validate_velocity(spec.angular_velocity, kMaxObjectSpin, "object.angular_velocity");
  check_range("object.friction", spec.friction, 0.0, 10.0);
  check_range("object.restitution", spec.restitution, 0.0, 1.0);
  check_range("object.rolling_friction", spec.rolling_friction, 0.0, 0.1);
}

}  // namespace periskin
