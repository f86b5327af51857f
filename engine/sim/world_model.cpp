#include "sim/world_model.h"

#include "core/error.h"
#include "sim/scene_check.h"

namespace periskin {

WorldModel::WorldModel(RobotModel r, SkinModel s) : robot(std::move(r)) {
  set_skin(std::move(s));
}

void WorldModel::set_skin(SkinModel next) {
  std::vector<int> links;
  for (const SkinPart& part : next.parts()) {
    const auto link = robot.link_index(part.link);
    if (!link)
      throw Error("skin part " + part.name + " is mounted on unknown link '" + part.link + "'");
    links.push_back(*link);
  }
  skin = std::move(next);
  part_links = std::move(links);
}

std::optional<std::size_t> WorldModel::part_index(SkinPartId id) const {
  for (std::size_t i = 0; i < skin.parts().size(); ++i)
    if (skin.parts()[i].id == id) return i;
  return std::nullopt;
}

WorldModel model_from_scene(const RobotModel& robot, const SceneDescription& scene) {
  WorldModel model(robot, scene_skin(robot, scene));
  model.errors = scene.belief;
  model.cameras = scene_cameras(scene);
  model.learning = scene.learning;
  return model;
}

}  // namespace periskin
