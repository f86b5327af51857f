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

// ---- [SECTION] Joints -----------------------------------------------------------------------------
// Index into the robot's flat joint vector. The torso is stored in chain order
// (pitch, roll, yaw), the reverse of the YARP torso port order.
enum Joint : int {
  kTorsoPitch = 0, kTorsoRoll, kTorsoYaw,
  kLeftShoulderPitch, kLeftShoulderRoll, kLeftShoulderYaw, kLeftElbow,
  kLeftWristProsup, kLeftWristPitch, kLeftWristYaw,
  kRightShoulderPitch, kRightShoulderRoll, kRightShoulderYaw, kRightElbow,
  kRightWristProsup, kRightWristPitch, kRightWristYaw,
  kNeckPitch, kNeckRoll, kNeckYaw, kEyesTilt, kEyesVersion, kEyesVergence,
  kNumJoints
};

using JointVector = Eigen::Matrix<double, kNumJoints, 1>;  // rad

struct JointInfo {
  std::string name;          // "torso_pitch", "l_shoulder_pitch", ..., "eyes_vergence"
  double min = 0, max = 0;   // rad
  double max_velocity = 0;   // rad/s
};

// ---- [SECTION] Chains -----------------------------------------------------------------------------
enum class ChainId { Torso, LeftArm, RightArm, LeftEye, RightEye };
inline constexpr int kNumChains = 5;

// ---- [SECTION] Links ------------------------------------------------------------------------------
// A named frame of the body: frame `frame` of chain `chain` (frame -1 = the root frame).
// Names: "root", "chest", "neck_pitch", "neck_roll", "head", "l_eye", "r_eye",
// "<s>_shoulder_pitch", "<s>_shoulder_roll", "<s>_upper_arm" (frame 5), "<s>_elbow" (6),
// "<s>_forearm" (7, the skin file frame), "<s>_wrist_pitch" (8), "<s>_hand" (9), s = l | r.
struct LinkInfo {
  std::string name;
  ChainId chain = ChainId::Torso;
  int frame = -1;
};

// ---- [SECTION] Geometry ---------------------------------------------------------------------------
// A primitive attached to a link. Its own axis is local z; it is centred on `local`'s origin.
struct BodyShape {
  enum class Kind { Box, Cylinder, Sphere, Capsule, Ellipsoid };
  std::string name;   // "l_forearm_cover", "chest_upper", ...
  int link = 0;       // index into RobotModel::links()
  Iso3 local = Iso3::Identity();  // shape frame in the link frame
  Kind kind = Kind::Box;
  // Box: full extents x, y, z. Cylinder: radius at -z end, radius at +z end, length
  // (a tapered cylinder when the radii differ). Sphere: radius in x. Capsule: radius in
  // x, length of the straight part in z. Ellipsoid: semi-axes x, y, z.
  Vec3 size = Vec3::Zero();
  Vec4f color = Vec4f(0.8f, 0.8f, 0.8f, 1.0f);
  bool skin_cover = false;  // the outer surface that carries skin (collision shape too)
};

// ---- The model ------------------------------------------------------------------------------------
class RobotModel {
 public:
  // The iCub v2 of ../shared/reference/icub.md.
  static RobotModel icub_v2();

  // Joints
  const std::vector<JointInfo>& joints() const { return joints_; }
  std::optional<int> joint_index(std::string_view name) const;
  JointVector clamp(const JointVector& q) const;  // into the joint limits

  // Chains and their joint angles taken from the flat vector (eye pans are
  // version +- vergence/2: left = version + vergence/2, right = version - vergence/2).
  const DhChain& chain(ChainId id) const;
  VecX chain_angles(ChainId id, const JointVector& q) const;

  // Links
  const std::vector<LinkInfo>& links() const { return links_; }
  std::optional<int> link_index(std::string_view name) const;
  // Pose of every link in the root frame, indexed like links().
  std::vector<Iso3> link_poses(const JointVector& q) const;

  // Geometry
  const std::vector<BodyShape>& shapes() const { return shapes_; }

  // Postures: "home" (reference home), "zero", and a few demo postures.
  const std::map<std::string, JointVector>& postures() const { return postures_; }
  const JointVector& posture(const std::string& name) const;  // throws Error if unknown
  const JointVector& home() const { return posture("home"); }

  // Height of the root frame above the floor (soles), m.
  double root_height() const { return root_height_; }

 private:
  std::vector<JointInfo> joints_;
  std::vector<DhChain> chains_;
  std::vector<LinkInfo> links_;
  std::vector<BodyShape> shapes_;
  std::map<std::string, JointVector> postures_;
  double root_height_ = 0.6;
};

}  // namespace periskin
