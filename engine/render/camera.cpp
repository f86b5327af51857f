#include "render/camera.h"

#include <algorithm>
#include <cmath>

namespace periskin {

namespace {
constexpr double kMaxElevation =
    kPi / 2 - 1e-3;  // straight up/down is allowed in effect, never past
constexpr double kMinDistance = 0.05, kMaxDistance = 20.0;
constexpr double kRadiansPerPixel = 0.006;

// Unit vector from the target towards the eye.
Vec3 eye_direction(double azimuth, double elevation) {
  return {-std::cos(elevation) * std::cos(azimuth), -std::cos(elevation) * std::sin(azimuth),
          std::sin(elevation)};
}

// The camera basis: right, up, forward (forward = viewing direction). Right is
// taken from the azimuth alone, so looking straight down stays well defined.
void basis(const Camera& c, Vec3& right, Vec3& up, Vec3& forward) {
  forward = -eye_direction(c.azimuth, c.elevation);
  right = Vec3(std::sin(c.azimuth), -std::cos(c.azimuth), 0.0);
  up = right.cross(forward).normalized();
}
}  // namespace

Vec3 Camera::eye() const {
  return target + distance * eye_direction(azimuth, elevation);
}

Mat4 Camera::view() const {
  Vec3 r, u, f;
  basis(*this, r, u, f);
  const Vec3 e = eye();
  Mat4 m = Mat4::Identity();
  m.block<1, 3>(0, 0) = r.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -r.dot(e);
  m(1, 3) = -u.dot(e);
  m(2, 3) = f.dot(e);
  return m;
}

Mat4 Camera::projection(double aspect) const {
  const double t = 1.0 / std::tan(fovy / 2);
  const double n = near_clip, fa = far_clip;
  Mat4 p = Mat4::Zero();
  p(0, 0) = t / aspect;
  p(1, 1) = t;
  p(2, 2) = -(fa + n) / (fa - n);
  p(2, 3) = -2 * fa * n / (fa - n);
  p(3, 2) = -1;
  return p;
}

Ray Camera::ray(double px, double py, int width, int height) const {
  Vec3 r, u, f;
  basis(*this, r, u, f);
  const double w = std::max(width, 1), h = std::max(height, 1);
  const double ndc_x = 2.0 * px / w - 1.0;
  const double ndc_y = 1.0 - 2.0 * py / h;
  const double half_h = std::tan(fovy / 2);
  const Vec3 d = f + r * (ndc_x * half_h * (w / h)) + u * (ndc_y * half_h);
  return {eye(), d.normalized()};
}

void Camera::rotate(double dx, double dy) {
  // Dragging right turns the robot to the right (the eye moves left around
  // it); dragging down raises the eye, as if the scene were grabbed.
  azimuth = std::remainder(azimuth - dx * kRadiansPerPixel, 2 * kPi);
  elevation = std::clamp(elevation + dy * kRadiansPerPixel, -kMaxElevation, kMaxElevation);
}

void Camera::pan(double dx, double dy, int h) {
  // The point under the cursor (at the target's depth) follows the cursor.
  Vec3 r, u, f;
  basis(*this, r, u, f);
  const double metres_per_pixel = 2.0 * distance * std::tan(fovy / 2) / std::max(h, 1);
  target += (-r * dx + u * dy) * metres_per_pixel;
}

void Camera::zoom(double steps) {
  distance = std::clamp(distance * std::pow(0.9, steps), kMinDistance, kMaxDistance);
}

const std::vector<std::string>& camera_preset_names() {
  static const std::vector<std::string> names = {
      "front", "left", "right", "back", "top", "three_quarter", "left_arm", "right_arm", "torso"};
  return names;
}

std::optional<Camera> camera_preset(std::string_view name) {
  // Framing: the upper body spans z in [-0.1, 0.45], the arms y in
  // [-0.35, 0.35], the hands reach x = -0.3 (in front, the robot faces -x).
  Camera c;
  c.fovy = 0.7;
  if (name == "front") {
    c.target = Vec3(-0.08, 0, 0.15);
    c.distance = 1.2;
    c.azimuth = 0;
    c.elevation = 0.22;
  } else if (name == "left") {  // looking at the robot's left side (from -y)
    c.target = Vec3(-0.08, 0, 0.15);
    c.distance = 1.2;
    c.azimuth = kPi / 2;
    c.elevation = 0.18;
  } else if (name == "right") {  // the robot's right side (from +y)
    c.target = Vec3(-0.08, 0, 0.15);
    c.distance = 1.2;
    c.azimuth = -kPi / 2;
    c.elevation = 0.18;
  } else if (name == "back") {
    c.target = Vec3(-0.05, 0, 0.15);
    c.distance = 1.25;
    c.azimuth = kPi;
    c.elevation = 0.25;
  } else if (name == "top") {
    c.target = Vec3(-0.08, 0, 0.1);
    c.distance = 1.45;
    c.azimuth = 0;
    c.elevation = 1.45;
  } else if (name == "three_quarter") {  // front-left, from above: the default look at the skin
    c.target = Vec3(-0.08, 0, 0.15);
    c.distance = 1.4;
    c.azimuth = 0.65;
    c.elevation = 0.38;
  } else if (name == "left_arm") {  // the left forearm and hand at home, from outside
    c.target = Vec3(-0.19, -0.19, 0.05);
    c.distance = 0.5;
    c.azimuth = 1.1;
    c.elevation = 0.45;
  } else if (name == "right_arm") {
    c.target = Vec3(-0.19, 0.19, 0.05);
    c.distance = 0.5;
    c.azimuth = -1.1;
    c.elevation = 0.45;
  } else if (name == "torso") {  // the chest skin
    c.target = Vec3(-0.04, 0, 0.14);
    c.distance = 0.8;
    c.azimuth = 0.2;
    c.elevation = 0.15;
  } else {
    return std::nullopt;
  }
  return c;
}

}  // namespace periskin
