#include "control/gaze_controller.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

#include "core/error.h"
#include "core/validation.h"

namespace periskin {
namespace {

const FieldCheck kControl("control");
const FieldCheck kGaze = kControl.nested("gaze");

// Links of the eye chains: 0-5 (torso pitch, roll, yaw, neck pitch, roll, yaw) are the
// same on both; 6 is the tilt (its d differs), 7 the pan.
constexpr int kTiltLink = 6, kPanLink = 7;

const JointInfo& info(const RobotModel& robot, int joint) {
  return robot.joints()[static_cast<std::size_t>(joint)];
}

double clamp_joint(const RobotModel& robot, int joint, double value) {
  const JointInfo& j = info(robot, joint);
  return std::clamp(value, j.min, j.max);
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

// The eye chains for one torso posture: the torso part (links 0-2) is computed once,
// so the solver's many evaluations only redo the neck (3 links) or the eyes (2 each).
class HeadKinematics {
 public:
  HeadKinematics(const RobotModel& robot, const JointVector& q)
      : left_(robot.chain(ChainId::LeftEye)), right_(robot.chain(ChainId::RightEye)) {
    const std::vector<int>& map = robot.chain_joints(ChainId::LeftEye);
    torso_ = left_.base();
    for (std::size_t i = 0; i < 3; ++i) torso_ = torso_ * dh_transform(left_.links()[i], q[map[i]]);
    // The cyclopean frame in the head frame: the eyes' midpoint, their common axis at
    // zero tilt and pan.
    const Iso3 l0 =
        dh_transform(left_.links()[kTiltLink], 0) * dh_transform(left_.links()[kPanLink], 0);
    const Iso3 r0 =
        dh_transform(right_.links()[kTiltLink], 0) * dh_transform(right_.links()[kPanLink], 0);
    cyclopean_ = l0;
    cyclopean_.translation() = 0.5 * (l0.translation() + r0.translation());
  }

  Iso3 head(double pitch, double roll, double yaw) const {
    return torso_ * dh_transform(left_.links()[3], pitch) * dh_transform(left_.links()[4], roll) *
           dh_transform(left_.links()[5], yaw);
  }
  Iso3 head(const JointVector& q) const { return head(q[kNeckPitch], q[kNeckRoll], q[kNeckYaw]); }
  Iso3 cyclopean(const Iso3& head) const { return head * cyclopean_; }
  Iso3 eye(const Iso3& head, Side side, double tilt, double pan) const {
    const DhChain& c = side == Side::Left ? left_ : right_;
    return head * dh_transform(c.links()[kTiltLink], tilt) * dh_transform(c.links()[kPanLink], pan);
  }
  Iso3 eye(const JointVector& q, Side side) const {
    return eye(head(q), side, q[kEyesTilt], pan_of(side, q[kEyesVersion], q[kEyesVergence]));
  }

 private:
  const DhChain& left_;
  const DhChain& right_;
  Iso3 torso_ = Iso3::Identity();
  Iso3 cyclopean_ = Iso3::Identity();
};

double ray_distance(const Iso3& eye, const Vec3& point) {
  const Vec3 d = point - eye.translation();
  const Vec3 z = eye.linear().col(2);
  const double along = d.dot(z);
  if (along <= 0) return d.norm();
  return (d - along * z).norm();
}

constexpr double kStep = 1e-6;  // rad, central differences
// Converged when the angular errors are below ~1e-7 rad (0.05 um at 0.5 m).
constexpr double kConverged = 1e-14;
constexpr int kIterations = 30;

// Gauss-Newton on N angles within [lo, hi] (numeric Jacobian, central differences).
// An angle at a bound whose step points outward is held there and the others are
// solved without it (an active set), so a target beyond a limit converges as fast as
// one within: the free angles reach their best values instead of creeping.
template <int N, typename Residual>
Eigen::Matrix<double, N, 1> bounded_gauss_newton(const Residual& residual,
                                                 Eigen::Matrix<double, N, 1> x,
                                                 const Eigen::Matrix<double, N, 1>& lo,
                                                 const Eigen::Matrix<double, N, 1>& hi) {
  using VecN = Eigen::Matrix<double, N, 1>;
  using MatN = Eigen::Matrix<double, N, N>;
  x = x.cwiseMax(lo).cwiseMin(hi);
  for (int it = 0; it < kIterations; ++it) {
    const auto r = residual(x);
    if (r.squaredNorm() < kConverged) break;
    Eigen::Matrix<double, decltype(r)::RowsAtCompileTime, N> jac;
    for (int k = 0; k < N; ++k) {
      VecN a = x, b = x;
      a[k] += kStep;
      b[k] -= kStep;
      jac.col(k) = (residual(a) - residual(b)) / (2 * kStep);
    }
    const MatN normal = jac.transpose() * jac + 1e-9 * MatN::Identity();
    const VecN gradient = jac.transpose() * r;
    std::array<bool, N> held{};
    VecN dx = VecN::Zero();
    for (int pass = 0; pass <= N; ++pass) {
      MatN a = normal;
      VecN g = gradient;
      for (int k = 0; k < N; ++k)
        if (held[static_cast<std::size_t>(k)]) {
          a.row(k).setZero();
          a.col(k).setZero();
          a(k, k) = 1;
          g[k] = 0;
        }
      dx = -a.ldlt().solve(g);
      bool changed = false;
      for (int k = 0; k < N; ++k) {
        const auto ks = static_cast<std::size_t>(k);
        if (!held[ks] && ((x[k] <= lo[k] && dx[k] < 0) || (x[k] >= hi[k] && dx[k] > 0))) {
          held[ks] = true;
          changed = true;
        }
      }
      if (!changed) break;
    }
    const VecN next = (x + dx).cwiseMax(lo).cwiseMin(hi);
    const bool stalled = (next - x).squaredNorm() < 1e-20;  // at a limit: as good as it gets
    x = next;
    if (stalled) break;
  }
  return x;
}

// Tilt, version and vergence that put both optical axes through `target` with the
// head at `head` (Gauss-Newton on the 4 angular errors, within the limits).
Vec3 solve_eyes(const RobotModel& robot, const HeadKinematics& kin, const Iso3& head,
                const Vec3& target, const Vec3& seed) {
  Vec3 lo, hi;
  int k = 0;
  for (int j : {kEyesTilt, kEyesVersion, kEyesVergence}) {
    lo[k] = info(robot, j).min;
    hi[k] = info(robot, j).max;
    ++k;
  }
  auto residual = [&](const Vec3& v) {
    Vec4 r;
    r.head<2>() =
        axis_error(kin.eye(head, Side::Left, v[0], pan_of(Side::Left, v[1], v[2])), target);
    r.tail<2>() =
        axis_error(kin.eye(head, Side::Right, v[0], pan_of(Side::Right, v[1], v[2])), target);
    return r;
  };
  return bounded_gauss_newton<3>(residual, seed, lo, hi);
}

}  // namespace

void GazeParams::validate() const {
  kGaze.in_range("reach_radius", reach_radius, Interval::closed(0.05, 5), "m");
  kGaze.in_range("switch_margin", switch_margin, Interval::closed(0, 1), "m");
  kGaze.in_range("neck_time", neck_time, Interval::closed(0.005, 10), "s");
  kGaze.in_range("eye_time", eye_time, Interval::closed(0.005, 10), "s");
  kGaze.in_range("speed_fraction", speed_fraction, Interval::closed(0.01, 1));
  kGaze.in_range("neck_acceleration", neck_acceleration, Interval::closed(0.1, 1e4), "rad/s^2");
  kGaze.in_range("eye_acceleration", eye_acceleration, Interval::closed(0.1, 1e5), "rad/s^2");
}

double optical_axis_distance(const RobotModel& robot, const JointVector& q, Side eye,
                             const Vec3& point) {
  return ray_distance(HeadKinematics(robot, q).eye(q, eye), point);
}

Fixation solve_fixation(const RobotModel& robot, const JointVector& q, const Vec3& target) {
  const HeadKinematics kin(robot, q);
  Fixation out;
  JointVector g = q;
  g[kNeckRoll] = 0;

  // ---- the neck: point the cyclopean axis at the target (Gauss-Newton, 2 x 2, in the limits)
  auto neck_error = [&](const Vec2& v) {
    return axis_error(kin.cyclopean(kin.head(v[0], 0, v[1])), target);
  };
  const Vec2 x =
      bounded_gauss_newton<2>(neck_error, Vec2(q[kNeckPitch], q[kNeckYaw]),
                              Vec2(info(robot, kNeckPitch).min, info(robot, kNeckYaw).min),
                              Vec2(info(robot, kNeckPitch).max, info(robot, kNeckYaw).max));
  g[kNeckPitch] = x[0];
  g[kNeckYaw] = x[1];

  // ---- the eyes: tilt, version, vergence put both optical axes through the target
  const Vec3 e = solve_eyes(robot, kin, kin.head(g), target,
                            Vec3(q[kEyesTilt], q[kEyesVersion], q[kEyesVergence]));
  g[kEyesTilt] = e[0];
  g[kEyesVersion] = e[1];
  g[kEyesVergence] = e[2];
  out.q = g;
  out.left_error = ray_distance(kin.eye(g, Side::Left), target);
  out.right_error = ray_distance(kin.eye(g, Side::Right), target);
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
  kControl.require(std::isfinite(dt) && dt > 0, "dt", "the time step must be positive");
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
  const bool same_target =
      best >= 0 && s.tracking && objects[static_cast<std::size_t>(best)].id == s.target_id;
  if (best >= 0) {
    const GazeObject& o = objects[static_cast<std::size_t>(best)];
    // Warm start from the previous goal: the solve then takes one or two iterations.
    JointVector seed = q;
    if (s.tracking) seed.segment(kNeckPitch, 6) = s.goal.segment(kNeckPitch, 6);
    // The final fixation depends on the target and the torso only: perception reports
    // at camera rate, so most ticks reuse the last solve.
    if (!(cached_ && cached_target_ == o.position && cached_torso_ == q.segment(kTorsoPitch, 3))) {
      final_ = solve_fixation(robot, seed, o.position);
      cached_ = true;
      cached_target_ = o.position;
      cached_torso_ = q.segment(kTorsoPitch, 3);
    }
    const Fixation& f = final_;
    // The neck heads for its final angles; the eyes fixate from where the head is now
    // (a quick saccade, then they counter-rotate while the neck turns), so the target is
    // in view long before the neck arrives. Both end on the final fixation.
    goal.segment(kNeckPitch, 3) = f.q.segment(kNeckPitch, 3);
    const HeadKinematics kin(robot, q);
    const Vec3 eyes = solve_eyes(robot, kin, kin.head(q), o.position,
                                 Vec3(seed[kEyesTilt], seed[kEyesVersion], seed[kEyesVergence]));
    goal[kEyesTilt] = eyes[0];
    goal[kEyesVersion] = eyes[1];
    goal[kEyesVergence] = eyes[2];
    s.tracking = true;
    s.target_id = o.id;
    s.target = o.position;
    s.goal_exact = std::max(f.left_error, f.right_error) < 1e-3;
    s.fixation_error = std::max(ray_distance(kin.eye(q, Side::Left), o.position),
                                ray_distance(kin.eye(q, Side::Right), o.position));
  } else {
    for (int j = kNeckPitch; j <= kEyesVergence; ++j) goal[j] = clamp_joint(robot, j, 0.0);
    s.tracking = false;
    s.target_id = -1;
    s.goal_exact = false;
    s.fixation_error = 0;
  }
  for (int j = kNeckPitch; j <= kEyesVergence; ++j) {
    const bool eye = j >= kEyesTilt;
    const JointInfo& ji = info(robot, j);
    const double time = eye ? params_.eye_time : params_.neck_time;
    const double accel = eye ? params_.eye_acceleration : params_.neck_acceleration;
    const double vmax = params_.speed_fraction * ji.max_velocity;
    // Feed-forward of a goal that moves smoothly (a moving target, the eyes' counter-
    // rotation); a jump (a new target) is left to the feedback.
    double feed_forward = 0;
    if (same_target) {
      const double goal_speed = (goal[j] - s.goal[j]) / dt;
      if (std::abs(goal_speed) <= vmax) feed_forward = goal_speed;
    }
    const double e = goal[j] - q[j];
    // Fastest of: the speed limit, first order near the goal, braking in time to stop on it.
    const double speed = std::min({vmax, std::abs(e) / time, std::sqrt(2 * accel * std::abs(e))});
    const double wanted = std::clamp(feed_forward + std::copysign(speed, e), -vmax, vmax);
    double v = previous_[j] + std::clamp(wanted - previous_[j], -accel * dt, accel * dt);
    v = std::clamp(v, std::min(0.0, (ji.min - q[j]) / dt), std::max(0.0, (ji.max - q[j]) / dt));
    command_[j] = v;
  }
  s.goal.setZero();
  s.goal.segment(kNeckPitch, 6) = goal.segment(kNeckPitch, 6);
  previous_ = command_;
  return command_;
}

}  // namespace periskin
