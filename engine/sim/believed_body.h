// The believed body: the robot's kinematic model plus what it gets wrong about
// itself (paper Figs. 7 and 9). The true body (physics, touch, what the view draws)
// is where the joints really are; the peripersonal space, the learning, the
// controllers and the receptive fields the view draws use the believed one. The
// gap between the two is what the learned representation compensates.
//
// [SECTION] Errors   what the scene declares ([belief]); part of the WorldModel
// [SECTION] Body     the believed joints and poses at the current joints; part of
//                    the WorldState, recomputed whenever the true joints change
#pragma once

#include <cstddef>
#include <map>
#include <span>
#include <vector>

#include "core/math.h"
#include "robot/robot_model.h"
#include "skin/skin_model.h"

namespace periskin {

// ---- [SECTION] Errors --------------------------------------------------------------------------
// [belief] in a scene. Room for more: camera extrinsics and an eye-encoder offset
// join here when the eyes see.
struct BodyErrors {
  JointVector joint_offsets = JointVector::Zero();  // rad, believed = true + offset
                                                    // ([belief.joints] name = degrees)
  std::map<SkinPartId, Iso3> part_errors;           // believed taxel = link * error * taxel
                                           // ([belief.parts] part = [dx, dy, dz], m, link frame)

  // Throws Error naming what is not finite.
  void validate() const;
};

// ---- [SECTION] Body ----------------------------------------------------------------------------
class BelievedBody {
 public:
  // The believed joints (true + offsets), their link poses (the true ones when there is
  // no offset) and the believed pose of every part of `skin` (its link's believed pose
  // times the part's error). `part_links[p]` is the link of skin part p.
  void update(const RobotModel& robot, const SkinModel& skin, std::span<const int> part_links,
              const BodyErrors& errors, const JointVector& true_joints,
              std::span<const Iso3> true_link_poses);

  const JointVector& joints() const { return joints_; }
  const std::vector<Iso3>& link_poses() const { return link_poses_; }
  // Indexed like SkinModel::parts().
  const std::vector<Iso3>& part_poses() const { return part_poses_; }
  const Iso3& part_pose(std::size_t part) const { return part_poses_[part]; }

 private:
  JointVector joints_ = JointVector::Zero();
  std::vector<Iso3> link_poses_;
  std::vector<Iso3> part_poses_;
};

}  // namespace periskin
