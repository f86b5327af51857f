#include "control/avoid_reach_controller.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"
#include "core/validation.h"

namespace periskin {
namespace {

const FieldCheck kControl("control");

// Feedback gain of the return on the error to the reference trajectory (1/s): a
// joint that lags (e.g. clamped by the simulation) catches up in ~0.1 s.
constexpr double kReturnGain = 10.0;
// Home is reached when every returned joint is this close (rad).
constexpr double kHomeTolerance = 1e-3;
// Peak of the quintic's speed profile: max ds/dtau of 10t^3 - 15t^4 + 6t^5.
constexpr double kQuinticPeak = 1.875;

bool is_torso_or_arm(int joint) {
  return joint < kNeckPitch;
}

}  // namespace

std::string_view to_string(ControlMode m) {
  switch (m) {
    case ControlMode::Off:
      return "off";
    case ControlMode::Avoid:
      return "avoid";
    case ControlMode::Reach:
      return "reach";
  }
  return "off";
}

std::string_view to_string(ControlPhase p) {
  switch (p) {
    case ControlPhase::Idle:
      return "idle";
    case ControlPhase::Moving:
      return "moving";
    case ControlPhase::Holding:
      return "holding";
    case ControlPhase::Returning:
      return "returning";
  }
  return "idle";
}

std::optional<ControlMode> control_mode_from(std::string_view name) {
  if (name == "off") return ControlMode::Off;
  if (name == "avoid") return ControlMode::Avoid;
  if (name == "reach") return ControlMode::Reach;
  return std::nullopt;
}

std::string_view to_string(ControlOrientation o) {
  return o == ControlOrientation::Free ? "free" : "hold";
}

std::optional<ControlOrientation> control_orientation_from(std::string_view name) {
  if (name == "hold") return ControlOrientation::Hold;
  if (name == "free") return ControlOrientation::Free;
  return std::nullopt;
}

void validate_vote_threshold(double threshold) {
  kControl.in_range("threshold", threshold, Interval::closed(0, 0.999));
}

void AvoidReachParams::validate() const {
  kControl.in_range("speed", speed, Interval::closed(1e-4, 1.0), "m/s");
  kControl.require(weighting == VoteWeighting::WeightedMean || weighting == VoteWeighting::Paper,
                   "weighting", "unknown weighting");
  kControl.require(
      orientation == ControlOrientation::Hold || orientation == ControlOrientation::Free,
      "orientation", "unknown orientation");
  kControl.in_range("hold_time", hold_time, Interval::closed(0, 10), "s");
  kControl.in_range("return_delay", return_delay, Interval::closed(0, 60), "s");
  kControl.in_range("return_time", return_time, Interval::closed(0.01, 60), "s");
  kControl.in_range("max_distance", max_distance, Interval::closed(1e-3, 1.0), "m");
  dls.validate();
}

AvoidReachController::AvoidReachController(const AvoidReachParams& params) {
  params.validate();
  params_ = params;
}

void AvoidReachController::set_params(const AvoidReachParams& params) {
  params.validate();
  params_ = params;
}

void AvoidReachController::set_mode(ControlMode mode) {
  if (mode == mode_) return;
  const ControlMode before = mode_;
  mode_ = mode;
  if (mode == ControlMode::Off) {
    go_idle();
    if (!home_from_user_) home_.reset();  // captured again when switched back on
    moved_.fill(false);
  } else if (before == ControlMode::Off && !home_from_user_) {
    home_.reset();  // the next update's joint vector
  }
}

void AvoidReachController::set_home(const JointVector& q) {
  kControl.require(all_finite(q), "home", "the home joint vector is not finite");
  home_ = q;
  home_from_user_ = true;
}

void AvoidReachController::go_idle() {
  phase_ = ControlPhase::Idle;
  since_trigger_ = std::numeric_limits<double>::infinity();
  direction_.setZero();
}

const JointVector& AvoidReachController::update(const RobotModel& robot, const JointVector& q,
                                                std::span<const ControlPart> parts,
                                                double threshold, double dt) {
  kControl.require(std::isfinite(dt) && dt > 0, "dt", "the time step must be positive");
  validate_vote_threshold(threshold);
  command_.setZero();
  AvoidReachStatus& s = status_;
  s.mode = mode_;
  s.triggered = false;
  s.state_rejected = false;
  s.ignored_taxels = 0;
  s.cartesian_velocity.setZero();
  s.predicted_velocity.setZero();
  s.speed_scale = 1;
  s.frozen_joints = 0;
  s.at_max_distance = false;
  s.voting_taxels.clear();
  s.voting_ids.clear();

  // The vote runs in every mode, so the GUI shows P and N even when the controller is off.
  if (voters_.size() < parts.size()) voters_.resize(parts.size());
  s.votes.resize(parts.size());
  for (std::size_t i = 0; i < parts.size(); ++i) {
    s.votes[i] = vote_part(parts[i].taxels, threshold, params_.weighting, &voters_[i]);
    s.ignored_taxels += s.votes[i].ignored;
  }
  s.ignored_total += static_cast<std::uint64_t>(s.ignored_taxels);
  const std::optional<int> best = most_activated(s.votes);

  // What the leading part voted (shown in every mode, Off included).
  s.voters = 0;
  s.max_activation = 0;
  if (best) {
    const auto b = static_cast<std::size_t>(*best);
    const ControlPart& part = parts[b];
    const PartVote& vote = s.votes[b];
    s.active_part = *best;
    if (s.active_part_name != part.name) s.active_part_name = part.name;
    s.point = vote.point;
    s.normal = vote.normal;
    s.voters = vote.voters;
    s.max_activation = vote.max_activation;
    for (int i : voters_[b]) {
      s.voting_taxels.push_back(i);
      s.voting_ids.push_back(part.taxels[static_cast<std::size_t>(i)].id);
    }
  } else if (phase_ != ControlPhase::Moving && phase_ != ControlPhase::Holding) {
    s.active_part = -1;  // while the motion persists, the last part stays the active one
    s.active_part_name.clear();
  }

  if (!all_finite(q)) {
    s.state_rejected = true;
    go_idle();
    s.phase = phase_;
    return command_;
  }
  if (mode_ == ControlMode::Off) {
    go_idle();
    s.phase = phase_;
    s.time_since_trigger = since_trigger_;
    return command_;
  }
  if (!home_) home_ = q;

  if (best) {
    const auto b = static_cast<std::size_t>(*best);
    const ControlPart& part = parts[b];
    // Validates the chain and frame (a programming error throws here).
    const Iso3 frame = chain_frame(robot, q, part.chain, part.frame);
    chain_ = part.chain;
    frame_ = part.frame;
    local_point_ = frame.inverse() * s.votes[b].point;
    direction_ = mode_ == ControlMode::Avoid ? Vec3(-s.votes[b].direction) : s.votes[b].direction;
    since_trigger_ = 0;
    phase_ = ControlPhase::Moving;
    s.triggered = true;
  } else if (phase_ == ControlPhase::Moving || phase_ == ControlPhase::Holding) {
    since_trigger_ += dt;
    if (phase_ == ControlPhase::Moving && since_trigger_ > params_.hold_time)
      phase_ = ControlPhase::Holding;
    if (phase_ == ControlPhase::Holding &&
        since_trigger_ > params_.hold_time + params_.return_delay)
      start_return(robot, q);
  }

  switch (phase_) {
    case ControlPhase::Moving:
      tick_moving(robot, q, dt);
      break;
    case ControlPhase::Holding: {
      const Vec3 p = chain_point(robot, q, chain_, frame_, local_point_);
      s.point = p;
      s.distance_from_home = (p - chain_point(robot, *home_, chain_, frame_, local_point_)).norm();
      break;
    }
    case ControlPhase::Returning:
      tick_returning(robot, q, dt);
      break;
    case ControlPhase::Idle:
      break;
  }
  s.phase = phase_;
  s.time_since_trigger = since_trigger_;
  return command_;
}

void AvoidReachController::tick_moving(const RobotModel& robot, const JointVector& q, double dt) {
  AvoidReachStatus& s = status_;
  const Vec3 p = chain_point(robot, q, chain_, frame_, local_point_);
  const Vec3 from_home = p - chain_point(robot, *home_, chain_, frame_, local_point_);
  s.point = p;
  s.distance_from_home = from_home.norm();
  Vec3 v = params_.speed * direction_;
  if (s.distance_from_home >= params_.max_distance && v.dot(from_home) > 0) {
    v.setZero();  // far enough: no further motion away from home (motion back is allowed)
    s.at_max_distance = true;
  }
  s.cartesian_velocity = v;
  if (v.squaredNorm() == 0) return;
  PointVelocityTask task{
      chain_, frame_, p, v, params_.use_torso, params_.orientation == ControlOrientation::Hold};
  const PointVelocitySolution sol = solve_point_velocity(robot, q, task, params_.dls, dt);
  command_ = sol.qdot;
  s.predicted_velocity = sol.predicted_velocity;
  s.speed_scale = sol.speed_scale;
  s.max_speed = sol.max_speed;
  s.frozen_joints = sol.frozen_joints;
  for (int j = 0; j < kNumJoints; ++j)
    if (command_[j] != 0) moved_[static_cast<std::size_t>(j)] = true;
}

void AvoidReachController::start_return(const RobotModel& robot, const JointVector& q) {
  return_start_ = q;
  return_elapsed_ = 0;
  // Long enough that the quintic's peak speed stays within every joint's limit.
  double duration = params_.return_time;
  bool any = false;
  for (int j = 0; j < kNumJoints; ++j) {
    if (!moved_[static_cast<std::size_t>(j)] || !is_torso_or_arm(j)) continue;
    const double delta = std::abs((*home_)[j] - q[j]);
    if (delta > kHomeTolerance) any = true;
    const double vmax = robot.joints()[static_cast<std::size_t>(j)].max_velocity;
    duration = std::max(duration, kQuinticPeak * delta / vmax);
  }
  return_duration_ = duration;
  if (any) {
    phase_ = ControlPhase::Returning;
  } else {
    moved_.fill(false);
    go_idle();
  }
}

void AvoidReachController::tick_returning(const RobotModel& robot, const JointVector& q,
                                          double dt) {
  AvoidReachStatus& s = status_;
  const JointVector& home = *home_;
  // The reference at the middle of this step, so that integrating over dt follows it.
  const double tau = std::min((return_elapsed_ + 0.5 * dt) / return_duration_, 1.0);
  const double tau2 = tau * tau;
  const double pos = tau2 * tau * (10 - 15 * tau + 6 * tau2);
  const double vel = tau >= 1 ? 0 : 30 * tau2 * (1 - 2 * tau + tau2) / return_duration_;
  return_elapsed_ += dt;

  double worst = 0, ratio = 0;
  for (int j = 0; j < kNumJoints; ++j) {
    const auto js = static_cast<std::size_t>(j);
    if (!moved_[js] || !is_torso_or_arm(j)) continue;
    const double delta = home[j] - return_start_[j];
    const double reference = return_start_[j] + pos * delta;
    const JointInfo& info = robot.joints()[js];
    double qd = vel * delta + kReturnGain * (reference - q[j]);
    // Never past a limit over this step (home is inside them).
    qd = std::clamp(qd, std::min(0.0, (info.min - q[j]) / dt),
                    std::max(0.0, (info.max - q[j]) / dt));
    command_[j] = qd;
    ratio = std::max(ratio, std::abs(qd) / info.max_velocity);
    worst = std::max(worst, std::abs(home[j] - q[j]));
  }
  if (ratio > 1) command_ /= ratio;
  s.speed_scale = ratio > 1 ? 1 / ratio : 1;
  if (direction_.squaredNorm() > 0) {
    const Vec3 p = chain_point(robot, q, chain_, frame_, local_point_);
    s.point = p;
    s.distance_from_home = (p - chain_point(robot, home, chain_, frame_, local_point_)).norm();
  }
  if (tau >= 1 && worst < kHomeTolerance) {
    command_.setZero();
    moved_.fill(false);
    go_idle();
  }
}

}  // namespace periskin
