// Math vocabulary of the engine: Eigen types, units, small geometric helpers.
//
// SI units everywhere inside (m, s, rad). Degrees only appear at the edges
// (scene files, UI, YARP joint ports) and are converted with deg2rad/rad2deg.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

namespace periskin {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Vec4 = Eigen::Vector4d;
using Mat3 = Eigen::Matrix3d;
using Mat4 = Eigen::Matrix4d;
using Iso3 = Eigen::Isometry3d;
using VecX = Eigen::VectorXd;
using MatX = Eigen::MatrixXd;
using Vec3f = Eigen::Vector3f;
using Vec4f = Eigen::Vector4f;
using Mat4f = Eigen::Matrix4f;

inline constexpr double kPi = std::numbers::pi;

constexpr double deg2rad(double deg) { return deg * (kPi / 180.0); }
constexpr double rad2deg(double rad) { return rad * (180.0 / kPi); }

// True when every component is finite (no NaN, no Inf).
template <typename Derived>
bool all_finite(const Eigen::MatrixBase<Derived>& m) {
  return m.allFinite();
}

// A unit vector orthogonal to n (n need not be normalised, must be non-zero).
inline Vec3 any_orthogonal(const Vec3& n) {
  const Vec3 helper = std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  return n.cross(helper).normalized();
}

// Rotation whose z axis is `z` (normalised inside); x and y are chosen deterministically.
inline Mat3 frame_from_z(const Vec3& z) {
  Mat3 r;
  const Vec3 zz = z.normalized();
  const Vec3 x = any_orthogonal(zz);
  r.col(0) = x;
  r.col(1) = zz.cross(x);
  r.col(2) = zz;
  return r;
}

}  // namespace periskin
