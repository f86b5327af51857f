#include "sim/world.h"

#include "core/error.h"
#include "skin/position_file.h"
#include "skin/procedural_skin.h"

namespace periskin {

namespace {
SkinModel skin_for_scene(const RobotModel& robot, const SceneDescription& scene) {
  SkinModel skin = make_procedural_skin(robot);
  for (const auto& [id, file] : scene.skin.calibration) {
    const auto path = scene.resolve(file);
    skin.replace(read_skin_position_file(path, id));
  }
  return skin;
}
}  // namespace

World::World(const SceneDescription& scene) : World(RobotModel::icub_v2(), scene) {}

World::World(const RobotModel& robot, const SceneDescription& scene)
    : World(robot, skin_for_scene(robot, scene), scene.seed) {
  JointVector q = robot_.posture(scene.robot.posture);
  for (const auto& [joint, value] : scene.robot.joints) q[joint] = value;
  set_joints(q);
}

World::World(RobotModel robot, SkinModel skin, std::uint64_t seed)
    : robot_(std::move(robot)), skin_(std::move(skin)), rng_(seed) {
  index_skin();
  set_joints(robot_.home());
}

void World::index_skin() {
  part_links_.clear();
  skin_state_.clear();
  for (const auto& part : skin_.parts()) {
    const auto link = robot_.link_index(part.link);
    if (!link) throw Error("skin part " + part.name + " is mounted on unknown link '" + part.link + "'");
    part_links_.push_back(*link);
    const auto n = static_cast<std::size_t>(part.num_slots);
    skin_state_.push_back({std::vector<double>(n, 0.0), std::vector<double>(n, 0.0)});
  }
}

void World::replace_skin_part(SkinPart part) {
  if (!robot_.link_index(part.link))
    throw Error("skin part " + part.name + " is mounted on unknown link '" + part.link + "'");
  skin_.replace(std::move(part));
  index_skin();
}

void World::set_joints(const JointVector& q) {
  q_ = robot_.clamp(q);
  update_link_poses();
}

void World::set_posture(const std::string& name) { set_joints(robot_.posture(name)); }

void World::update_link_poses() { link_poses_ = robot_.link_poses(q_); }

const Iso3& World::part_pose(const SkinPart& part) const {
  const auto idx = static_cast<std::size_t>(&part - skin_.parts().data());
  if (idx < part_links_.size()) return link_poses_[static_cast<std::size_t>(part_links_[idx])];
  // A part that is not ours (e.g. a copy): look its link up by name.
  const auto link = robot_.link_index(part.link);
  if (!link) throw Error("unknown link '" + part.link + "'");
  return link_poses_[static_cast<std::size_t>(*link)];
}

Vec3 World::taxel_position(const SkinPart& part, const Taxel& taxel) const {
  return part_pose(part) * taxel.position;
}

Vec3 World::taxel_normal(const SkinPart& part, const Taxel& taxel) const {
  return (part_pose(part).linear() * taxel.normal).normalized();
}

const Taxel* World::find_taxel(const TaxelRef& ref) const {
  const SkinPart* part = skin_.find(ref.part);
  return part ? part->taxel_at_slot(ref.slot) : nullptr;
}

void World::step() {
  time_ += kTimeStep;
  ++ticks_;
}

}  // namespace periskin
