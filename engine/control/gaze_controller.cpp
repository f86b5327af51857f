#include "control/gaze_controller.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

#include "core/error.h"

namespace periskin {
namespace {

void require(bool ok, const char* field, const std::string& what) {
  if (!ok) throw Error(what, SourceLocation({}, 0, 0, field));
}

bool in_range(double v, double lo, double hi) {
  return std::isfinite(v) && v >= lo && v <= hi;
}

// Links of the eye chains: 0-5 (torso pitch, roll, yaw, neck pitch, roll, yaw) are the
// same on both; 6 is the tilt (its d differs), 7 the pan.
constexpr int kHeadFrame = 5, kTiltLink = 6, kPanLink = 7;

const JointInfo& info(const RobotModel& robot, int joint) {
  return robot.joints()[static_cast<std::size_t>(joint)];
}

double clamp_joint(const RobotModel& robot, int joint, double value) {
  const JointInfo& j = info(robot, joint);
  return std::clamp(value, j.min, j.max);
}

// The head frame (frame 5 of the eye chains) at q.
Iso3 head_frame(const RobotModel& robot, const JointVector& q) {
  const DhChain& chain = robot.chain(ChainId::LeftEye);
  const std::vector<int>& map = robot.chain_joints(ChainId::LeftEye);
  Iso3 f = chain.base();
  for (int i = 0; i <= kHeadFrame; ++i)
    f = f * dh_transform(chain.links()[static_cast<std::size_t>(i)],
                         q[map[static_cast<std::size_t>(i)]]);
  return f;
}

// An eye frame from the head frame, the tilt and that eye's pan.
Iso3 eye_frame(const RobotModel& robot, const Iso3& head, Side side, double tilt, double pan) {
  const DhChain& chain = robot.chain(side == Side::Left ? ChainId::LeftEye : ChainId::RightEye);
  return head * dh_transform(chain.links()[kTiltLink], tilt) *
         dh_transform(chain.links()[kPanLink], pan);
}

double pan_of(Side side, double version, double vergence) {
  return side == Side::Left ? version + 0.5 * vergence : version - 0.5 * vergence;
}

// Angular error of `target` off the +z axis of `frame`: (atan2(x, z), atan2(y, z)) of
// the target in that frame; zero when the axis passes through it.
Vec2 axis_error(const Iso3& frame, const Vec3& target) {
  const Vec3 d = frame.linear().transpose() * (target - frame.translation());
  return Vec2(std::atan2(d.x(), d.z()), std::atan2(d.y(), d.z()));
}

// The cyclopean axis error: from the midpoint of the eyes along their common axis at
// zero tilt and pan.
Vec2 cyclopean_error(const RobotModel& robot, const JointVector& q, const Vec3& target) {
  const Iso3 head = head_frame(robot, q);
  Iso3 c = eye_frame(robot, head, Side::Left, 0, 0);
  c.translation() =
      0.5 * (c.translation() + eye_frame(robot, head, Side::Right, 0, 0).translation());
  return axis_error(c, target);
}

double ray_distance(const Iso3& eye, const Vec3& point) {
  const Vec3 d = point - eye.translation();
  const Vec3 z = eye.linear().col(2);
  const double along = d.dot(z);
  if (along <= 0) return d.norm();
  return (d - along * z).norm();
}

constexpr double kStep = 1e-6;  // rad, central differences

}  // namespace

void GazeParams::validate() const {
  require(in_range(reach_radius, 0.05, 5), "control.gaze.reach_radius",
          "reach_radius must be in [0.05, 5] m");
  require(in_range(switch_margin, 0, 1), "control.gaze.switch_margin",
          "switch_margin must be in [0, 1] m");
  require(in_range(neck_time, 0.005, 10), "control.gaze.neck_time",
          "neck_time must be in [0.005, 10] s");
  require(in_range(eye_time, 0.005, 10), "control.gaze.eye_time",
          "eye_time must be in [0.005, 10] s");
  require(in_range(speed_fraction, 0.01, 1), "control.gaze.speed_fraction",
          "speed_fraction must be in [0.01, 1]");
  require(in_range(neck_acceleration, 0.1, 1e4), "control.gaze.neck_acceleration",
          "neck_acceleration must be in [0.1, 1e4] rad/s^2");
  require(in_range(eye_acceleration, 0.1, 1e5), "control.gaze.eye_acceleration",
          "eye_acceleration must be in [0.1, 1e5] rad/s^2");
}

double optical_axis_distance(const RobotModel& robot, const JointVector& q, Side eye,
                             const Vec3& point) {
  const Iso3 f = eye_frame(robot, head_frame(robot, q), eye, q[kEyesTilt],
                           pan_of(eye, q[kEyesVersion], q[kEyesVergence]));
  return ray_distance(f, point);
}

Fixation solve_fixation(const RobotModel& robot, const JointVector& q, const Vec3& target) {
  Fixation out;
  JointVector g = q;
  g[kNeckRoll] = 0;
  g[kNeckPitch] = clamp_joint(robot, kNeckPitch, g[kNeckPitch]);
  g[kNeckYaw] = clamp_joint(robot, kNeckYaw, g[kNeckYaw]);

  // ---- the neck: point the cyclopean axis at the target (Gauss-Newton, 2 x 2, in the limits)
  constexpr std::array<int, 2> neck = {kNeckPitch, kNeckYaw};
  for (int it = 0; it < 30; ++it) {
    const Vec2 r = cyclopean_error(robot, g, target);
    if (r.squaredNorm() < 1e-20) break;
    Eigen::Matrix2d jac;
    for (int k = 0; k < 2; ++k) {
      JointVector a = g, b = g;
      a[neck[static_cast<std::size_t>(k)]] += kStep;
      b[neck[static_cast<std::size_t>(k)]] -= kStep;
      jac.col(k) =
          (cyclopean_error(robot, a, target) - cyclopean_error(robot, b, target)) / (2 * kStep);
    }
    const Vec2 dx = -(jac.transpose() * jac + 1e-9 * Eigen::Matrix2d::Identity())
                         .ldlt()
                         .solve(jac.transpose() * r);
    const double pitch = clamp_joint(robot, kNeckPitch, g[kNeckPitch] + dx[0]);
    const double yaw = clamp_joint(robot, kNeckYaw, g[kNeckYaw] + dx[1]);
    const bool stuck = pitch == g[kNeckPitch] && yaw == g[kNeckYaw];
    g[kNeckPitch] = pitch;
    g[kNeckYaw] = yaw;
    if (stuck || dx.squaredNorm() < 1e-24) break;
  }

  // ---- the eyes: tilt, version, vergence put both optical axes through the target
  const Iso3 head = head_frame(robot, g);
  const Vec3 mid = 0.5 * (eye_frame(robot, head, Side::Left, 0, 0).translation() +
                          eye_frame(robot, head, Side::Right, 0, 0).translation());
  const double half_baseline = 0.5 * (eye_frame(robot, head, Side::Left, 0, 0).translation() -
                                      eye_frame(robot, head, Side::Right, 0, 0).translation())
                                         .norm();
  Vec3 x(0, 0, 2 * std::atan2(half_baseline, std::max((target - mid).norm(), 1e-3)));
  constexpr std::array<int, 3> eyes = {kEyesTilt, kEyesVersion, kEyesVergence};
  auto clamp_eyes = [&](Vec3 v) {
    for (int k = 0; k < 3; ++k) v[k] = clamp_joint(robot, eyes[static_cast<std::size_t>(k)], v[k]);
    return v;
  };
  auto residual = [&](const Vec3& v) {
    Vec4 r;
    r.head<2>() = axis_error(
        eye_frame(robot, head, Side::Left, v[0], pan_of(Side::Left, v[1], v[2])), target);
    r.tail<2>() = axis_error(
        eye_frame(robot, head, Side::Right, v[0], pan_of(Side::Right, v[1], v[2])), target);
    return r;
  };
  x = clamp_eyes(x);
  for (int it = 0; it < 30; ++it) {
    const Vec4 r = residual(x);
    if (r.squaredNorm() < 1e-20) break;
    Eigen::Matrix<double, 4, 3> jac;
    for (int k = 0; k < 3; ++k) {
      Vec3 a = x, b = x;
      a[k] += kStep;
      b[k] -= kStep;
      jac.col(k) = (residual(a) - residual(b)) / (2 * kStep);
    }
    const Vec3 dx =
        -(jac.transpose() * jac + 1e-9 * Mat3::Identity()).ldlt().solve(jac.transpose() * r);
    const Vec3 next = clamp_eyes(x + dx);
    const bool stuck = next == x;
    x = next;
    if (stuck || dx.squaredNorm() < 1e-24) break;
  }
  g[kEyesTilt] = x[0];
  g[kEyesVersion] = x[1];
  g[kEyesVergence] = x[2];
  out.q = g;
  out.left_error = optical_axis_distance(robot, g, Side::Left, target);
  out.right_error = optical_axis_distance(robot, g, Side::Right, target);
  return out;
}

GazeController::GazeController(const GazeParams& params) {
  params.validate();
  params_ = params;
}

void GazeController::set_params(const GazeParams& params) {
  params.validate();
  params_ = params;
}

const JointVector& GazeController::update(const RobotModel& robot, const JointVector& q,
                                          std::span<const GazeObject> objects, double dt) {
  require(std::isfinite(dt) && dt > 0, "control.dt", "the time step must be positive");
  command_.setZero();
  GazeStatus& s = status_;
  s.ignored_objects = 0;
  if (!all_finite(q) || !params_.enabled) {
    s.tracking = false;
    s.target_id = -1;
    s.fixation_error = 0;
    previous_.setZero();
    return command_;
  }

  // The nearest object in reach; the current target keeps the gaze unless another
  // is switch_margin nearer (no flicker between two objects at similar distances).
  int best = -1;
  double best_distance = std::numeric_limits<double>::infinity();
  double current_distance = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < objects.size(); ++i) {
    if (!all_finite(objects[i].position)) {
      ++s.ignored_objects;
      continue;
    }
    const double d = objects[i].position.norm();
    if (d > params_.reach_radius) continue;
    if (s.tracking && objects[i].id == s.target_id) current_distance = d;
    if (d < best_distance) {
      best_distance = d;
      best = static_cast<int>(i);
    }
  }
  s.ignored_total += static_cast<std::uint64_t>(s.ignored_objects);
  if (best >= 0 && std::isfinite(current_distance) &&
      best_distance > current_distance - params_.switch_margin) {
    for (std::size_t i = 0; i < objects.size(); ++i)
      if (objects[i].id == s.target_id && all_finite(objects[i].position))
        best = static_cast<int>(i);
  }

  JointVector goal = q;
  if (best >= 0) {
    const GazeObject& o = objects[static_cast<std::size_t>(best)];
    const Fixation f = solve_fixation(robot, q, o.position);
    goal = f.q;
    s.tracking = true;
    s.target_id = o.id;
    s.target = o.position;
    s.goal_exact = std::max(f.left_error, f.right_error) < 1e-3;
    s.fixation_error = std::max(optical_axis_distance(robot, q, Side::Left, o.position),
                                optical_axis_distance(robot, q, Side::Right, o.position));
  } else {
    for (int j = kNeckPitch; j <= kEyesVergence; ++j) goal[j] = clamp_joint(robot, j, 0.0);
    s.tracking = false;
    s.target_id = -1;
    s.goal_exact = false;
    s.fixation_error = 0;
  }
  s.goal.setZero();
  for (int j = kNeckPitch; j <= kEyesVergence; ++j) {
    s.goal[j] = goal[j];
    const bool eye = j >= kEyesTilt;
    const JointInfo& ji = info(robot, j);
    const double time = eye ? params_.eye_time : params_.neck_time;
    const double accel = eye ? params_.eye_acceleration : params_.neck_acceleration;
    const double vmax = params_.speed_fraction * ji.max_velocity;
    const double e = goal[j] - q[j];
    // Fastest of: the speed limit, first order near the goal, braking in time to stop on it.
    const double speed = std::min({vmax, std::abs(e) / time, std::sqrt(2 * accel * std::abs(e))});
    const double wanted = std::copysign(speed, e);
    double v = previous_[j] + std::clamp(wanted - previous_[j], -accel * dt, accel * dt);
    v = std::clamp(v, -vmax, vmax);
    v = std::clamp(v, std::min(0.0, (ji.min - q[j]) / dt), std::max(0.0, (ji.max - q[j]) / dt));
    command_[j] = v;
  }
  previous_ = command_;
  return command_;
}

}  // namespace periskin
