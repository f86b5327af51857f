// The eyes' tests' object: a ball of 3 cm radius half a metre ahead of the eyes, 12
// degrees below their axis, 6 cm to the left, floating to the right at 5 cm/s (no
// gravity): in both eyes' view for the whole of a test, and moving, so that the optical
// flow finds it.
#pragma once

#include <cmath>

#include "sim/world.h"

namespace periskin::testing {

inline ObjectSpec ball_in_sight(const World& world) {
  const EyePoses e = world.true_eye_poses();
  const Vec3 centre = 0.5 * (e.left.translation() + e.right.translation());
  const Mat3& axes = e.left.linear();  // x right, y down, z ahead
  const double tilt = deg2rad(12);
  ObjectSpec ball;
  ball.gravity = false;
  ball.size = 0.03;
  ball.pose = Iso3(Eigen::Translation3d(
      centre + 0.5 * (std::cos(tilt) * axes.col(2) + std::sin(tilt) * axes.col(1)) -
      0.06 * axes.col(0)));
  ball.linear_velocity = 0.05 * axes.col(0);
  return ball;
}

}  // namespace periskin::testing
