#include "sim/world_state.h"

#include "sim/tick.h"

namespace periskin {

WorldState::WorldState(const WorldModel& model, const PpsParams& params, std::uint64_t seed)
    : pps(model.skin, params), rng(seed) {
  joints = model.robot.home();
  link_poses = model.robot.link_poses(joints);
  index_skin(model);
}

void WorldState::index_skin(const WorldModel& model) {
  skin.clear();
  control_parts.clear();
  for (const SkinPart& part : model.skin.parts()) {
    control_parts.push_back(make_control_part(model.robot, part.name, part.link));
    const auto n = static_cast<std::size_t>(part.num_slots);
    skin.push_back({std::vector<double>(n, 0.0), std::vector<double>(n, 0.0)});
  }
  update_believed_body(model, *this);
}

}  // namespace periskin
