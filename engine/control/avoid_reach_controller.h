// The margin of safety and the "magnet" (paper II-D): the activated taxels of
// the most activated skin part move that part away from the object (Avoid) or
// toward it (Reach), by Cartesian velocity control of the voted point P along
// -N or +N; then the arm holds and returns home.
//
// [SECTION] Modes and phases
// [SECTION] Parameters   defaults and where they come from
// [SECTION] Status       what the GUI and the figures show
// [SECTION] Controller   one update per simulation tick
//
// Behaviour over time (the phases):
//   Idle       nothing to do; zero command.
//   Moving     a part voted this tick (status.triggered), or did so less than hold_time
//              ago: P moves at `speed` along -N (Avoid) / +N (Reach), the part keeping
//              its orientation unless `orientation` frees it. Between triggers
//              the last motion persists (P fixed on its part, direction fixed in the
//              root frame), as the authors' demo did, so that an activation flickering
//              around the threshold does not make the arm stutter. The motion stops
//              (no further motion away from home) once P is more than max_distance
//              from where it is at the home posture.
//   Holding    no trigger for hold_time: the arm stays still for return_delay.
//   Returning  joint-space, smooth (quintic: zero velocity and acceleration at both
//              ends), velocity-limited motion back to home of the joints the
//              controller moved, over max(return_time, what the speed limits allow).
//              A new trigger interrupts it (back to Moving).
// "Home" is the joint vector at the first update after the controller was switched
// on (Off -> Avoid/Reach), or the one given to set_home().
//
// Use from the simulation (every tick, after the peripersonal-space activations;
// everything in the root frame of the BELIEVED body):
//
//   // once: one ControlPart per skin part, on the link the part is mounted on
//   std::vector<ControlPart> parts;
//   for (const SkinPart& p : skin.parts())
//     parts.push_back(make_control_part(robot, p.name, p.link));   // "l_forearm" -> arm frame 7
//   AvoidReachController controller;             // defaults: threshold 0.4, 10 cm/s, ...
//   controller.set_mode(ControlMode::Avoid);
//
//   // every tick
//   for (std::size_t i = 0; i < parts.size(); ++i) {
//     parts[i].taxels.clear();                   // keeps its capacity: no allocation
//     for (int slot : skin.parts()[i].virtual_taxels)
//       parts[i].taxels.push_back({believed_position(i, slot), believed_normal(i, slot),
//                                  activation(i, slot), slot});
//   }
//   JointVector qdot = controller.update(robot, believed_q, parts, pps_params.threshold, dt);
//   qdot += gaze.update(robot, believed_q, objects, dt);     // disjoint joints (gaze_controller.h)
//   world.set_joints(q + qdot * dt);
//   const AvoidReachStatus& s = controller.status();         // P, N, voters, phase, ...
//
// The command is a velocity for the torso and arm entries of the flat joint
// vector only (the head and eyes are the gaze's); it never drives a joint past its
// limit (with DlsParams::limit_margin) when integrated over the same dt, never
// exceeds a joint speed limit, and is never NaN (bad taxels are ignored and
// counted; a non-finite joint vector gives a zero command and state_rejected).
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "control/point_velocity_ik.h"
#include "control/taxel_vote.h"
#include "core/math.h"
#include "robot/robot_model.h"

namespace periskin {

// ---- [SECTION] Modes and phases ----------------------------------------------------------------
enum class ControlMode { Off, Avoid, Reach };
enum class ControlPhase { Idle, Moving, Holding, Returning };
std::string_view to_string(ControlMode m);   // "off", "avoid", "reach"
std::string_view to_string(ControlPhase p);  // "idle", "moving", "holding", "returning"
std::optional<ControlMode> control_mode_from(std::string_view name);

// What the moving part's frame does while P moves along N (point_velocity_ik.h):
// Hold keeps its orientation as the joints left over allow (the iCub Cartesian
// controller given a zero angular velocity, as the 2015 group's demo commanded it);
// Free controls P only and lets the part turn as the minimum-norm motion does.
enum class ControlOrientation { Hold, Free };
std::string_view to_string(ControlOrientation o);  // "hold", "free"
std::optional<ControlOrientation> control_orientation_from(std::string_view name);

// ---- [SECTION] Parameters ----------------------------------------------------------------------
// The threshold is not here: taxels whose activation is above the peripersonal
// space's threshold vote (PpsParams::threshold; paper: 0.4, "a 40% chance of
// contact"; the later code used 0.2). It is passed to every update, so it can change
// every tick and has one owner.
struct AvoidReachParams {
  double speed = 0.10;  // m/s of P (paper: the Cartesian controller's reference speed)
  VoteWeighting weighting = VoteWeighting::WeightedMean;  // see taxel_vote.h for why
  bool use_torso = false;  // arm parts: the torso joints help (the demo moved the arm only)
  // The part's orientation while it moves (the Cartesian controller's: held).
  ControlOrientation orientation = ControlOrientation::Hold;
  double hold_time = 0.3;     // s the motion persists after the last trigger (demo)
  double return_delay = 1.0;  // s still before going home (demo's timeout)
  double return_time = 1.0;   // s for the return, at least (demo: 0.9 s trajectory time)
  double max_distance = 0.2;  // m of P from its home position (demo's radius)
  DlsParams dls;

  // Throws Error naming the field: "control.speed",
  // "control.hold_time", "control.return_delay", "control.return_time",
  // "control.max_distance", "control.damping", ...
  void validate() const;
};

// Throws Error ("control.threshold") unless 0 <= threshold < 1: a threshold of 1 would
// never let a taxel vote.
void validate_vote_threshold(double threshold);

// ---- [SECTION] Status --------------------------------------------------------------------------
struct AvoidReachStatus {
  ControlMode mode = ControlMode::Off;
  ControlPhase phase = ControlPhase::Idle;
  bool triggered = false;  // a part voted this tick
  // The leading part: this tick's most activated part (in every mode, Off included, so
  // the GUI can draw P and N), or the last one while the motion persists without a vote.
  int active_part = -1;          // index into the parts given to update(); -1 when none
  std::string active_part_name;  // its name
  // P, root frame: this tick's vote; while moving, holding or returning without a vote,
  // where the last voted point (fixed on its part) is now.
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::Zero();              // N of the last vote (weighting as set; not unit)
  int voters = 0;                          // k this tick (0 when nothing voted)
  double max_activation = 0;               // of this tick's voters
  std::vector<int> voting_taxels;          // indices into the active part's taxels (this tick)
  std::vector<int> voting_ids;             // their ControlTaxel::id
  Vec3 cartesian_velocity = Vec3::Zero();  // commanded velocity of P, m/s (0 when stopped)
  Vec3 predicted_velocity = Vec3::Zero();  // J qdot: what P does with the command
  double distance_from_home = 0;           // m, of P from its home position
  bool at_max_distance = false;            // the motion was stopped by max_distance
  double speed_scale = 1;                  // < 1 when the joint speed limits slowed the motion
  double max_speed = 0;   // m/s P could reach along the command within the speed limits
  int frozen_joints = 0;  // joints held at a limit this tick
  double time_since_trigger = std::numeric_limits<double>::infinity();  // s
  int ignored_taxels = 0;  // non-finite taxels this tick
  std::uint64_t ignored_total = 0;
  bool state_rejected = false;  // the joint vector given was not finite (zero command)
  std::vector<PartVote> votes;  // every part's vote this tick (indexed like the parts)
};

// ---- [SECTION] Controller ----------------------------------------------------------------------
class AvoidReachController {
 public:
  explicit AvoidReachController(const AvoidReachParams& params = {});

  // Validates first (throws Error naming the field; the old parameters are kept).
  void set_params(const AvoidReachParams& params);
  const AvoidReachParams& params() const { return params_; }

  // Off stops at once (zero command, phase Idle). Off -> Avoid/Reach captures home at
  // the next update unless set_home() gave one; Avoid <-> Reach keeps home.
  void set_mode(ControlMode mode);
  ControlMode mode() const { return mode_; }
  void set_home(const JointVector& q);  // throws Error when q is not finite
  const std::optional<JointVector>& home() const { return home_; }

  // One tick of `dt` seconds (> 0): returns the joint velocity command (rad/s). Taxels
  // with an activation above `threshold` vote. Throws Error only on a programming
  // error (dt <= 0, a threshold validate_vote_threshold refuses, a part on a bad frame).
  const JointVector& update(const RobotModel& robot, const JointVector& q,
                            std::span<const ControlPart> parts, double threshold, double dt);
  const AvoidReachStatus& status() const { return status_; }

 private:
  void start_return(const RobotModel& robot, const JointVector& q);
  void tick_moving(const RobotModel& robot, const JointVector& q, double dt);
  void tick_returning(const RobotModel& robot, const JointVector& q, double dt);
  void go_idle();

  AvoidReachParams params_;
  ControlMode mode_ = ControlMode::Off;
  std::optional<JointVector> home_;
  bool home_from_user_ = false;
  ControlPhase phase_ = ControlPhase::Idle;
  JointVector command_ = JointVector::Zero();
  AvoidReachStatus status_;
  std::vector<std::vector<int>> voters_;  // per part, reused

  // The motion under way (valid in Moving/Holding).
  ChainId chain_ = ChainId::LeftArm;
  int frame_ = 0;
  Vec3 local_point_ = Vec3::Zero();  // P in the frame it is attached to
  Vec3 direction_ = Vec3::Zero();    // unit, root frame, sign included
  double since_trigger_ = std::numeric_limits<double>::infinity();

  // Joints the controller moved since it was last at home, and the return.
  std::array<bool, kNumJoints> moved_{};
  JointVector return_start_ = JointVector::Zero();
  double return_duration_ = 0, return_elapsed_ = 0;
};

}  // namespace periskin
