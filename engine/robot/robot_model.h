// The iCub v2 upper body: joints, DH chains, named link frames, limits,
// postures and procedural body geometry (a Model in MuJoCo's sense: it never
// changes while the simulation runs).
//
// [SECTION] Joints      a flat vector of the 23 joints the simulation moves
// [SECTION] Chains      torso, arms (10 links, torso included), eyes (8 links)
// [SECTION] Links       named frames: what body shapes and skin parts attach to
// [SECTION] Geometry    primitive shapes with the reference dimensions
// [SECTION] Postures    named joint vectors ("home", "zero", ...)
#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/math.h"
#include "robot/dh_chain.h"

namespace periskin {

enum class Side { Left, Right };

// ---- [SECTION] Joints ---------------------------------------------------------------------------
// Index into the robot's flat joint vector. The torso is stored in chain order
// (pitch, roll, yaw), the reverse of the YARP torso port order.
// clang-format off
enum Joint : int {
  kTorsoPitch = 0, kTorsoRoll, kTorsoYaw,
  kLeftShoulderPitch, kLeftShoulderRoll, kLeftShoulderYaw, kLeftElbow,
  kLeftWristProsup, kLeftWristPitch, kLeftWristYaw,
  kRightShoulderPitch, kRightShoulderRoll, kRightShoulderYaw, kRightElbow,
  kRightWristProsup, kRightWristPitch, kRightWristYaw,
  kNeckPitch, kNeckRoll, kNeckYaw, kEyesTilt, kEyesVersion, kEyesVergence,
  kNumJoints
};
// clang-format on

using JointVector = Eigen::Matrix<double, kNumJoints, 1>;  // rad

struct JointInfo {
  std::string name;         // "torso_pitch", "l_shoulder_pitch", ..., "eyes_vergence"
  double min = 0, max = 0;  // rad
  double max_velocity = 0;  // rad/s
};
// Maximum velocities (the iCub's velocity-control limits are of this order; the
// simulation integrates joint velocities within them): torso 50 deg/s, arm joints
// (shoulder, elbow, wrist) 100 deg/s, neck 100 deg/s, eyes (tilt, version,
// vergence) 200 deg/s.

// ---- [SECTION] Chains ---------------------------------------------------------------------------
enum class ChainId { Torso, LeftArm, RightArm, LeftEye, RightEye };
inline constexpr int kNumChains = 5;

// ---- [SECTION] Links ----------------------------------------------------------------------------
// A named frame of the body: frame `frame` of chain `chain` (frame -1 = the root frame).
// Names: "root", "torso_pitch" (torso frame 0), "torso_roll" (1), "chest" (2, the end of
// the torso chain), "neck_pitch", "neck_roll", "head" (frames 3, 4, 5 of the eye chains;
// the head frame's origin lies between the eyes), "l_eye", "r_eye" (frame 7),
// "<s>_shoulder_pitch", "<s>_shoulder_roll", "<s>_upper_arm" (frame 5), "<s>_elbow" (6),
// "<s>_forearm" (7, the skin file frame), "<s>_wrist_pitch" (8), "<s>_hand" (9), s = l | r.
struct LinkInfo {
  std::string name;
  ChainId chain = ChainId::Torso;
  int frame = -1;
};

// ---- [SECTION] Geometry -------------------------------------------------------------------------
// A primitive attached to a link. Its own axis is local z; it is centred on `local`'s origin.
struct BodyShape {
  enum class Kind { Box, Cylinder, Sphere, Capsule, Ellipsoid };
  std::string name;               // "l_forearm_cover", "chest_upper", ...
  int link = 0;                   // index into RobotModel::links()
  Iso3 local = Iso3::Identity();  // shape frame in the link frame
  Kind kind = Kind::Box;
  // Box: full extents x, y, z. Cylinder: radius at -z end, radius at +z end, length
  // (a tapered cylinder when the radii differ). Sphere: radius in x. Capsule: radius in
  // x, length of the straight part in z. Ellipsoid: semi-axes x, y, z.
  Vec3 size = Vec3::Zero();
  Vec4f color = Vec4f(0.8f, 0.8f, 0.8f, 1.0f);
  bool skin_cover = false;  // the outer surface that carries skin (collision shape too)
};

// ---- The model ----------------------------------------------------------------------------------
class RobotModel {
 public:
  // The iCub v2 of ../shared/reference/icub.md.
  static RobotModel icub_v2();

  // Joints
  const std::vector<JointInfo>& joints() const { return joints_; }
  std::optional<int> joint_index(std::string_view name) const;
  // Into the joint limits. Throws Error naming the joint when a value is NaN or
  // infinite (a NaN in the joint state is a bug upstream, never silently hidden).
  JointVector clamp(const JointVector& q) const;
  // True when every joint is within its limits (+- tolerance, rad).
  bool within_limits(const JointVector& q, double tolerance = 1e-9) const;

  // Chains and their joint angles taken from the flat vector (eye pans are
  // version +- vergence/2: left = version + vergence/2, right = version - vergence/2).
  const DhChain& chain(ChainId id) const;
  VecX chain_angles(ChainId id, const JointVector& q) const;
  // The flat joint that drives each link of a chain (size = chain size). For the
  // eye chains the pan link maps to kEyesVersion: d pan / d version = 1 and
  // d pan / d vergence = +1/2 (left eye) or -1/2 (right eye).
  const std::vector<int>& chain_joints(ChainId id) const;

  // Links
  const std::vector<LinkInfo>& links() const { return links_; }
  std::optional<int> link_index(std::string_view name) const;
  // Pose of every link in the root frame, indexed like links().
  std::vector<Iso3> link_poses(const JointVector& q) const;
  // Same into a caller-owned array of links().size() poses (no allocation: hot loops).
  void link_poses(const JointVector& q, Iso3* out) const;

  // Geometry (robot/icub_body.h lists the shapes, their names and the skin covers)
  const std::vector<BodyShape>& shapes() const { return shapes_; }
  std::optional<int> shape_index(std::string_view name) const;

  // Postures: "home" (reference home: arms (-30, 30, 0, 45, 0, 0, 0) deg, torso
  // and head 0), "zero" (the DH zero pose brought into the limits: every joint 0
  // except the elbows at their 5.5 deg minimum; the sanity figures of the
  // reference use the exact zero vector), and the demo postures "arms_forward",
  // "hands_up" and "look_at_hand". All are within the joint limits.
  const std::map<std::string, JointVector>& postures() const { return postures_; }
  const JointVector& posture(const std::string& name) const;  // throws Error if unknown
  const JointVector& home() const { return posture("home"); }

  // Height of the root frame above the floor (soles), m.
  double root_height() const { return root_height_; }

 private:
  std::vector<JointInfo> joints_;
  std::vector<DhChain> chains_;
  std::vector<std::vector<int>> chain_joints_;
  std::vector<LinkInfo> links_;
  std::vector<BodyShape> shapes_;
  std::map<std::string, JointVector> postures_;
  double root_height_ = 0.6;
};

}  // namespace periskin
