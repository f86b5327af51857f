#include "physics/bullet_shapes.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"

namespace periskin {

btTransform to_bt(const Iso3& pose) {
  const Mat3 r = pose.linear();
  const btMatrix3x3 m(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0), r(2, 1),
                      r(2, 2));
  return btTransform(m, to_bt(pose.translation()));
}

Iso3 to_eigen(const btTransform& t) {
  Iso3 out = Iso3::Identity();
  const btMatrix3x3& m = t.getBasis();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out.linear()(i, j) = m[i][j];
  out.translation() = to_eigen(t.getOrigin());
  return out;
}

namespace {

std::unique_ptr<btCollisionShape> hull(const std::vector<btVector3>& points, double margin) {
  auto shape = std::make_unique<btConvexHullShape>();
  for (const btVector3& p : points) shape->addPoint(p, false);
  shape->recalcLocalAabb();
  shape->setMargin(margin);
  return shape;
}

std::unique_ptr<btCollisionShape> tapered_cylinder(double r0, double r1, double length,
                                                   double margin) {
  // Pull the rings in by the margin so that margin + hull = the nominal surface.
  const double h = std::max(0.5 * length - margin, 0.25 * length);
  const double a = std::max(r0 - margin, 0.5 * r0), b = std::max(r1 - margin, 0.5 * r1);
  std::vector<btVector3> points;
  for (int i = 0; i < kHullSegments; ++i) {
    const double t = 2.0 * kPi * i / kHullSegments;
    points.emplace_back(a * std::cos(t), a * std::sin(t), -h);
    points.emplace_back(b * std::cos(t), b * std::sin(t), h);
  }
  return hull(points, margin);
}

std::unique_ptr<btCollisionShape> ellipsoid(const Vec3& semi, double margin) {
  const Vec3 s = (semi.array() - margin).max(0.5 * semi.array()).matrix();
  constexpr int kRings = 8, kSegments = 16;
  std::vector<btVector3> points{btVector3(0, 0, s.z()), btVector3(0, 0, -s.z())};
  for (int i = 1; i < kRings; ++i) {
    const double phi = kPi * i / kRings;
    for (int j = 0; j < kSegments; ++j) {
      const double t = 2.0 * kPi * j / kSegments;
      points.emplace_back(s.x() * std::sin(phi) * std::cos(t), s.y() * std::sin(phi) * std::sin(t),
                          s.z() * std::cos(phi));
    }
  }
  return hull(points, margin);
}

void require_positive(const Vec3& size, int n, const char* kind) {
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(size[i]) || size[i] <= 0)
      throw Error(std::string(kind) + " needs positive finite sizes",
                  SourceLocation("", 0, 0, "shape.size"));
}

}  // namespace

std::unique_ptr<btCollisionShape> make_primitive_shape(BodyShape::Kind kind, const Vec3& size,
                                                       double margin) {
  using Kind = BodyShape::Kind;
  switch (kind) {
    case Kind::Box: {
      require_positive(size, 3, "a box");
      auto box = std::make_unique<btBoxShape>(to_bt(0.5 * size));
      box->setMargin(std::min(margin, 0.25 * size.minCoeff()));  // keeps the outer extents
      return box;
    }
    case Kind::Cylinder: {
      require_positive(size, 3, "a cylinder");
      if (std::abs(size.x() - size.y()) > 1e-9)
        return tapered_cylinder(size.x(), size.y(), size.z(), margin);
      auto cyl = std::make_unique<btCylinderShapeZ>(btVector3(size.x(), size.x(), 0.5 * size.z()));
      cyl->setMargin(std::min(margin, 0.25 * std::min(size.x(), 0.5 * size.z())));
      return cyl;
    }
    case Kind::Sphere:
      require_positive(size, 1, "a sphere");
      return std::make_unique<btSphereShape>(size.x());
    case Kind::Capsule:
      require_positive(size, 1, "a capsule");
      if (!std::isfinite(size.z()) || size.z() < 0)
        throw Error("a capsule needs a finite straight length >= 0",
                    SourceLocation("", 0, 0, "shape.size"));
      return std::make_unique<btCapsuleShapeZ>(size.x(), size.z());
    case Kind::Ellipsoid:
      require_positive(size, 3, "an ellipsoid");
      if (std::abs(size.x() - size.y()) < 1e-12 && std::abs(size.x() - size.z()) < 1e-12)
        return std::make_unique<btSphereShape>(size.x());
      return ellipsoid(size, std::min(margin, 0.25 * size.minCoeff()));
  }
  throw Error("unknown primitive kind", SourceLocation("", 0, 0, "shape.kind"));
}

}  // namespace periskin
