// What a World holds, laid open for the tests of the tick's stages and the movers:
// a model of the procedural iCub, its state at home, the simulated body and the oracle.
#pragma once

#include "perception/oracle_perception.h"
#include "sim/bullet_body.h"
#include "sim/tick.h"
#include "support/icub.h"

namespace periskin::testing {

struct TickRig {
  WorldModel model{icub(), icub_skin()};
  WorldState state{model, PpsParams{}, 7};
  BulletBody body{model.robot, model.skin, PhysicsParams{}, state.link_poses};
  OraclePerception oracle;

  std::size_t part(SkinPartId id) const { return *model.part_index(id); }
  PhysicsWorld& physics() { return *body.physics(); }
  MoverContext movers() { return mover_context(model, state, physics()); }
  // A tick's clock without the rest of the tick.
  void advance_clock() {
    state.time += WorldModel::kTimeStep;
    ++state.ticks;
  }
  // The physics alone for one tick, with the clock (around the movers, as the tick does).
  void physics_tick() {
    physics().step(WorldModel::kTimeStep);
    advance_clock();
  }
};

}  // namespace periskin::testing
