// Gaze: the head and the eyes follow the nearest object within reach, and look
// straight ahead when nothing is in reach. The basis of the vision work: the eye
// cameras render what the eyes fixate, so the fixation is exact (both optical
// axes through the target) whenever the target lies within the joints' limits.
//
// Joints: neck pitch and yaw (neck roll is held at 0), eye tilt, version and
// vergence (the pans are version +- vergence / 2, robot_model.h). The eye frame's
// z axis is the optical axis (RobotModel's eye chains).
//
// How the goal is found (solve_fixation): the neck points the "cyclopean" axis
// (from the midpoint of the eyes, along their common optical axis at zero tilt and
// pan) at the target; then tilt, version and vergence put both optical axes
// through it (Gauss-Newton on the two eyes' angular errors). Both steps stay in
// the joint limits; when the neck cannot turn far enough the eyes make up the rest.
//
// How the head gets there (GazeController::update): the neck heads for the final
// angles; the eyes fixate from the head's CURRENT pose (a quick saccade, then they
// counter-rotate while the neck turns, as the iCub's gaze controller does), so the
// target is in view long before the neck arrives. Every joint moves toward its goal
// with a velocity that is limited (speed_fraction of JointInfo::max_velocity),
// acceleration-limited (smooth start), braked so as to stop on the goal, first-order
// near it (time constants neck_time, eye_time), plus the goal's own velocity while
// it moves smoothly.
//
//   GazeController gaze;                                  // reach 0.7 m, ...
//   std::vector<GazeObject> seen = {{id, position_in_root_frame}, ...};
//   const JointVector& qdot = gaze.update(robot, q, seen, dt);  // head and eye entries only
//   gaze.status().fixation_error;                                // m, at q
#pragma once

#include <cstdint>
#include <span>

#include "core/math.h"
#include "robot/robot_model.h"

namespace periskin {

struct GazeParams {
  bool enabled = true;
  // Objects nearer than this to the root origin can be looked at (an arm's reach:
  // shoulder to fingertip is about 0.4 m, the shoulders are 0.2 m from the root).
  double reach_radius = 0.7;    // m ("control.gaze.reach_radius")
  double switch_margin = 0.02;  // m: another object must be this much nearer to take the gaze
  double neck_time = 0.3;       // s: time constant of the neck near its goal
  double eye_time = 0.08;       // s: time constant of the eyes near their goal
  double speed_fraction = 0.6;  // of each joint's max_velocity
  double neck_acceleration = deg2rad(600);  // rad/s^2
  double eye_acceleration = deg2rad(3000);  // rad/s^2

  // Throws Error naming the field: "control.gaze.reach_radius", ...
  void validate() const;
};

struct GazeObject {
  int id = -1;
  Vec3 position = Vec3::Zero();  // root frame (believed), m
};

struct GazeStatus {
  bool tracking = false;  // an object in reach is being looked at
  int target_id = -1;
  Vec3 target = Vec3::Zero();  // root frame
  // Head and eye entries: where they are going (the neck: its final angles; the eyes: the
  // fixation from the head's current pose, which becomes the final one as the neck arrives).
  JointVector goal = JointVector::Zero();
  // Largest distance of the target from the two optical axes at the CURRENT joints (m);
  // 0 when not tracking.
  double fixation_error = 0;
  // The goal fixates the target exactly (within 1 mm): false when the limits forbid it.
  bool goal_exact = false;
  int ignored_objects = 0;  // non-finite positions this tick
  std::uint64_t ignored_total = 0;
};

// The head and eye angles (in a copy of q; torso and arms untouched) that fixate
// `target`, within the joint limits, and how far the target lies from each optical
// axis with them (m). The head and eye angles in q only seed the solve (the
// controller passes its previous goal, so a moving target costs an iteration or
// two): the goal depends on the torso angles and the target alone.
struct Fixation {
  JointVector q = JointVector::Zero();
  double left_error = 0, right_error = 0;  // m
};
Fixation solve_fixation(const RobotModel& robot, const JointVector& q, const Vec3& target);

// Distance (m) from `point` to the optical axis (the ray along the eye frame's +z)
// of one eye at q; the distance to the eye itself when the point is behind it.
double optical_axis_distance(const RobotModel& robot, const JointVector& q, Side eye,
                             const Vec3& point);

class GazeController {
 public:
  explicit GazeController(const GazeParams& params = {});
  void set_params(const GazeParams& params);  // validates (throws Error, old ones kept)
  const GazeParams& params() const { return params_; }

  // One tick: velocities of the neck and eye joints (rad/s; every other entry 0).
  // A non-finite q gives a zero command. Throws Error when dt <= 0.
  const JointVector& update(const RobotModel& robot, const JointVector& q,
                            std::span<const GazeObject> objects, double dt);
  const GazeStatus& status() const { return status_; }

 private:
  GazeParams params_;
  GazeStatus status_;
  JointVector command_ = JointVector::Zero();
  JointVector previous_ = JointVector::Zero();  // last command, for the acceleration limit
  // The last final fixation, for the target and torso angles it was solved for.
  bool cached_ = false;
  Vec3 cached_target_ = Vec3::Zero();
  Vec3 cached_torso_ = Vec3::Zero();
  Fixation final_;
};

}  // namespace periskin
