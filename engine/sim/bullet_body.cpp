#include "sim/bullet_body.h"

namespace periskin {

BulletBody::BulletBody(const RobotModel& robot, const SkinModel& skin, const PhysicsParams& params,
                       std::span<const Iso3> link_poses)
    : physics_(robot, skin, params, link_poses) {}

void BulletBody::command(const JointVector&, std::span<const Iso3> link_poses,
                         BodyMotion motion) {
  if (motion == BodyMotion::Teleport)
    physics_.place_robot(link_poses);
  else
    physics_.set_robot_pose(link_poses);
}

void BulletBody::advance(double dt) {
  physics_.step(dt);
}

const std::vector<std::vector<double>>& BulletBody::tactile() const {
  return physics_.pressures();
}

std::span<const SkinContact> BulletBody::contacts() const {
  return physics_.contacts();
}

void BulletBody::set_skin(const SkinModel& skin) {
  physics_.set_skin(skin);
}

}  // namespace periskin
