// Cartesian velocity control of one point of the body by damped least squares
// (DLS) on the DH chain that carries it, within the joint limits and the joint
// speed limits.
//
// The point P is rigidly attached to frame `frame` of chain `chain` (the frame the
// skin part is mounted on). With J the 3 x m position Jacobian of P over the
// joints that move (the 7 arm joints, plus the 3 torso joints when `use_torso`; the
// 3 torso joints for chest skin), the joint velocities are
//
//   qdot = J^T (J J^T + U diag(lambda_i^2) U^T)^-1 v,    J J^T = U diag(s_i^2) U^T
//
// Selective damping (the Maciejewski & Klein / Chiaverini rule applied per singular
// direction): lambda_i^2 = damping^2 (1 - (s_i / damping_region)^2) when the singular
// value s_i < damping_region, else 0 (plus 1e-6^2 so the solve is always defined).
// Only the weak directions are slowed; along the others the solution is exact
// (J qdot = v). This matters on the iCub: a point on the upper arm (3 shoulder joints)
// or on the chest (3 torso joints) has a rank-2 Jacobian, since the joint axes meet
// at one point and nothing can move the point straight away from it; isotropic
// damping would slow every direction there, selective damping only that one.
//
// Joint limits: a joint that would leave [min + margin, max - margin] during this
// step (q + qdot dt), or that is already in the margin and would move outward, is
// frozen at the velocity that takes it exactly to the bound (0 when it is there),
// its contribution is removed from v and the rest is solved again (at most once
// per joint). So no joint is ever driven past its limit, and the others make up
// for the frozen one as far as they can.
//
// Orientation (PointVelocityTask::hold_orientation): the frame P is attached to keeps its
// orientation as far as the joints left over by P's motion allow: with N = I - J^+ J the
// null space of the position task and Jw the 3 x m angular Jacobian of the frame,
//
//   qdot = qdot_P + N Jw_N^T (Jw_N Jw_N^T + mu^2 I)^-1 (0 - Jw qdot_P),   Jw_N = Jw N,
//
// so P's velocity is untouched (J N = 0) and the frame's angular velocity is the smallest
// the remaining joints reach (zero with the 7 arm joints on the hand, away from
// singularities). This is what a velocity command to the iCub's Cartesian controller does
// with a zero angular velocity (setTaskVelocities(v, 0): the 2015 group's demo), where the
// position is the constraint and the orientation the cost. Without it only P is
// controlled and the minimum-norm solution lets the part turn (the palm tilts 10-16
// degrees over a 10 cm reach of the demo). With `use_torso` the torso helps P's motion
// but not the orientation (N and Jw over the arm's joints): bending the torso to turn a
// forearm back swings the head into the object's path (2 of 20 approaches of the 2D
// forearm demo struck the eyes).
//
// Joint speed limits (JointInfo::max_velocity): when a joint would exceed its
// limit the WHOLE qdot is scaled down by one factor, so the direction of P's
// motion is kept and only its speed drops (reported in speed_scale).
//
//   PointVelocityTask task{ChainId::LeftArm, 7, P, -0.10 * N.normalized()};
//   const PointVelocitySolution s = solve_point_velocity(robot, q, task, DlsParams{}, 0.001);
//   q += s.qdot * 0.001;   // P moves by ~ task.velocity * dt
#pragma once

#include "core/math.h"
#include "robot/robot_model.h"

namespace periskin {

struct PointVelocityTask {
  ChainId chain = ChainId::LeftArm;  // LeftArm, RightArm or Torso
  int frame = 9;                     // the frame P is attached to (0 .. chain size - 1)
  Vec3 point = Vec3::Zero();         // P, root frame, m
  Vec3 velocity = Vec3::Zero();      // desired velocity of P, root frame, m/s
  bool use_torso = false;            // arm chains: let the 3 torso joints help
  bool hold_orientation = false;     // the frame keeps its orientation (see above)
};

struct DlsParams {
  double damping = 0.03;               // m: lambda at a singularity ("control.damping")
  double damping_region = 0.03;        // m: a singular value below this is damped
  double limit_margin = deg2rad(2.0);  // rad kept from every joint limit ("control.limit_margin")

  // Throws Error naming the field ("control.damping", ...) on NaN or absurd values.
  void validate() const;
};

struct PointVelocitySolution {
  JointVector qdot = JointVector::Zero();          // rad/s; zero outside the task's joints
  Vec3 predicted_velocity = Vec3::Zero();          // J qdot: the velocity P gets, m/s
  Vec3 predicted_angular_velocity = Vec3::Zero();  // Jw qdot: the frame's, rad/s
  double speed_scale = 1;  // < 1 when the joint speed limits slowed the whole motion
  // The fastest P could move in the solved direction with all joints within their
  // speed limits (m/s): how much headroom the command has.
  double max_speed = 0;
  double smallest_singular_value = 0;   // of J (all free joints), m
  Vec3 singular_values = Vec3::Zero();  // of J (all free joints), ascending, m
  double lambda = 0;                    // damping used, m
  int frozen_joints = 0;                // joints stopped at (or short of) a limit this step
};

// One DLS step (see the header comment). `dt` (s) is the step the caller will
// integrate qdot over; it sizes the joint-limit bounds. Throws Error on an eye
// chain, a frame outside the chain, a non-finite q, point or velocity, or dt <= 0.
PointVelocitySolution solve_point_velocity(const RobotModel& robot, const JointVector& q,
                                           const PointVelocityTask& task, const DlsParams& params,
                                           double dt);

// Position of the point attached to `frame` of `chain` whose coordinates in that
// frame are `local`, at joint angles q (root frame). Arm and torso chains.
Vec3 chain_point(const RobotModel& robot, const JointVector& q, ChainId chain, int frame,
                 const Vec3& local);
// The pose of `frame` of `chain` at q (root frame). Arm and torso chains.
Iso3 chain_frame(const RobotModel& robot, const JointVector& q, ChainId chain, int frame);

}  // namespace periskin
