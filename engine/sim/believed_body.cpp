#include "sim/believed_body.h"

#include <string>

#include "core/error.h"

namespace periskin {

void BodyErrors::validate() const {
  if (!joint_offsets.allFinite()) throw Error("belief joint offsets must be finite");
  for (const auto& [id, e] : part_errors)
    if (!e.matrix().allFinite())
      throw Error("belief error of " + std::string(skin_part_name(id)) + " must be finite");
}

void BelievedBody::update(const RobotModel& robot, const SkinModel& skin,
                          std::span<const int> part_links, const BodyErrors& errors,
                          const JointVector& true_joints, std::span<const Iso3> true_link_poses) {
  joints_ = true_joints + errors.joint_offsets;
  if (errors.joint_offsets.isZero())
    link_poses_.assign(true_link_poses.begin(), true_link_poses.end());
  else
    link_poses_ = robot.link_poses(joints_);
  part_poses_.resize(part_links.size());
  for (std::size_t p = 0; p < part_links.size(); ++p) {
    Iso3 pose = link_poses_[static_cast<std::size_t>(part_links[p])];
    if (auto it = errors.part_errors.find(skin.parts()[p].id); it != errors.part_errors.end())
      pose = pose * it->second;
    part_poses_[p] = pose;
  }
}

}  // namespace periskin
