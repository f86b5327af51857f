// Procedural body geometry of the iCub v2 (the reference's dimensions), each
// primitive attached to the link frame it moves with.
//
// The shapes are designed with the arms hanging at the DH zero pose, in the root
// frame (x backward, y to the robot's right, z up) or in their link frame, for the
// left side; the right side is their mirror image through the sagittal plane
// (equal joint angles give mirror-symmetric arms on the iCub).
//
// Names (s = l | r):
//   legs and pelvis (root): pelvis, torso_pitch_axle, <s>_hip, <s>_thigh, <s>_knee,
//     <s>_shank, <s>_ankle, <s>_foot (its sole is at z = -root_height())
//   waist (torso_roll), chest_cover, chest_yoke, chest_back, neck_base (chest)
//   neck_pitch_axle (neck_pitch), neck (neck_roll), head_shell, face_plate (head)
//   <s>_eyeball, <s>_pupil (<s>_eye; the pupil sits on the eye frame's +z, the optical axis)
//   <s>_shoulder_pitch_housing, <s>_shoulder_roll_housing (<s>_shoulder_pitch),
//   <s>_shoulder_ball (<s>_shoulder_roll), <s>_upper_arm_bone, <s>_upper_arm_cover,
//   <s>_elbow_joint (<s>_upper_arm), <s>_forearm_cover, <s>_wrist (<s>_forearm),
//   <s>_palm_cover, <s>_hand_back, <s>_thumb_base, and for
//   f = thumb | index | middle | ring | little: <s>_<f> and <s>_<f>_tip (<s>_hand).
//
// Skin covers (skin_cover = true: the surfaces the procedural skin lies on, and the
// collision shapes of the skin): <s>_upper_arm_cover (tapered cylinder around the
// upper arm), <s>_forearm_cover (tapered shell, r 4.2 cm at the elbow end to 3.3 cm
// at the wrist), <s>_palm_cover (the palm box; the palm face is its local -z face
// on the left hand, +z on the right), <s>_<f>_tip (capsules), chest_cover (a box;
// the skin is on its front face).
#pragma once

#include <array>
#include <string_view>
#include <vector>

#include "core/math.h"
#include "robot/robot_model.h"

namespace periskin {

std::vector<BodyShape> make_icub_v2_body(const RobotModel& robot);

// Reflection through the robot's sagittal plane (root y -> -y), applied to a
// point, a direction, or a pose whose shape is symmetric in its local y (every
// BodyShape kind is): the rotation becomes M R M with M = diag(1, -1, 1).
Vec3 mirror_sagittal(const Vec3& p);
Iso3 mirror_sagittal(const Iso3& pose);

// "l_" or "r_".
std::string_view side_prefix(Side side);

// Finger names in the iCub fingertip port order (slots 0-11 index, ..., 48-59 thumb).
inline constexpr std::array<std::string_view, 5> kFingerNames = {"index", "middle", "ring",
                                                                 "little", "thumb"};

}  // namespace periskin
