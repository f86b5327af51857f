// One touch on the body, as every body source reports it: the simulated body
// (physics_world.h, from Bullet's contact points), and later a real robot's skin
// ports or a replayed log. No Bullet here.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "core/math.h"
#include "skin/skin_model.h"

namespace periskin {

// One object touching one link during one tick (all Bullet contact points of the pair
// merged). When the link carries a skin part, `part` is set and `slots`/`pressures`
// list the touched taxels (possibly none: a touch off the skin covers, e.g. on a
// finger's middle phalanx, is a contact without taxels).
struct SkinContact {
  int object = -1;                 // object id
  int link = -1;                   // index into RobotModel::links()
  std::optional<SkinPartId> part;  // the skin part on that link, if any
  std::uint64_t tick = 0;          // PhysicsWorld::ticks() numbering, 1 = first tick
  Vec3 point = Vec3::Zero();       // world frame, on the body surface (impulse-weighted)
  Vec3 normal = Vec3::UnitZ();     // world frame, unit, out of the body
  double impulse = 0;              // N s, normal impulse of the tick (sum over points)
  double force = 0;                // N, impulse / tick
  double penetration = 0;          // m, deepest point (>= 0)
  double patch_radius = 0;         // m, see contact_patch.h
  std::vector<int> slots;          // touched slots, ascending
  std::vector<double> pressures;   // their values 1..255, parallel to slots
};

}  // namespace periskin
