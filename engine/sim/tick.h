// One tick (WorldModel::kTimeStep = 1 ms): step() calls the stages below in this
// order. Each reads the model and the state and writes only what its comment says;
// none knows which body source or perception is plugged in. Deterministic for a
// scene and seed.
//
//   1 move_objects           showers, drag, approaches          (simulated objects only)
//   2 advance_body           the body to the joints, 1 ms        BodySource
//   3 perceive               perceived objects                   Perception
//   4 sense_touch            contacts -> outcomes, learning
//   5 update_peripersonal_space   activations on the BELIEVED body
//   6 update_control         avoidance / reaching, gaze -> joints
//   7 record_probes          the probes' samples
//
// [SECTION] Sources   what the stages read the world from
// [SECTION] Step      the whole tick
// [SECTION] Stages    in tick order
// [SECTION] Between ticks   helpers the World's entry points share with the stages
#pragma once

#include "perception/perception.h"
#include "sim/body_source.h"
#include "sim/eye_view.h"
#include "sim/object_movers.h"
#include "sim/world_model.h"
#include "sim/world_state.h"

namespace periskin {

// ---- [SECTION] Sources -------------------------------------------------------------------------
struct WorldSources {
  BodySource& body;
  Perception& perception;
  // The host's renderer of the eye images; without one a perception that looks sees
  // nothing (StereoPerception counts the pairs that never came).
  EyeImageSource* eyes = nullptr;
};

// ---- [SECTION] Step ----------------------------------------------------------------------------
void step(const WorldModel& model, WorldState& state, WorldSources sources);

// ---- [SECTION] Stages --------------------------------------------------------------------------
// 1. The movers, before the physics: a due shower starts an approach, the dragged
//    object is pulled toward its target, every approach changes phase (and its closest
//    distance is measured every 5 ticks). Nothing when the body has no simulated objects.
//    Reads  model.robot, model.skin, model.part_links; state.time, ticks, link_poses
//           (true), pps.virtual_ids (targets); the objects' states.
//    Writes state.movers, rng (new approaches), counters, log; the objects (added,
//           carried, removed).
void move_objects(const WorldModel& model, WorldState& state, BodySource& body);

// 2. The body goes to the commanded joints (moving, or jumping after a teleport) and
//    advances 1 ms; the time advances with it.
//    Reads  state.joints, link_poses, teleport_pending.
//    Writes state.time, ticks, teleport_pending, skin[].pressure (the body's tactile
//           values), movers (a dragged object the physics removed is let go); with a
//           body that measures its joints, joints, link_poses and believed.
void advance_body(const WorldModel& model, WorldState& state, BodySource& body);

// 3. The perception sees the simulated objects (none with a real body) at its own rate.
//    When it looks through the eyes and a pair is due, the eye image source renders
//    the true eye view and the perception takes the pair with the believed eye poses.
//    Reads  model.robot, model.cameras; state.time, link_poses (true), believed; the
//           objects' true states.
//    Writes the perception's objects, state.perceived, counters.eye_pairs, rng (its noise).
void perceive(const WorldModel& model, WorldState& state, Perception& perception,
              const BodySource& body, EyeImageSource* eyes = nullptr);

// 4. The body's contacts: approaches learn they touched (or bumped), and each new
//    contact of an object with a part (its onset) is counted, logged and, with
//    learning on, turned into examples for that part, from what was perceived of the
//    object that touched: the perceived object of the same id when the perception
//    reports the simulation's ids (the oracle), else the perceived object nearest the
//    touched taxels on the believed body within kTouchGate of its surface (the eyes
//    number their own tracks; the robot pairs a skin event with the object it sees).
//    Reads  model.robot, model.skin, model.learning; the body's contacts; state.touching,
//           believed, perceived; perception.knows_object_ids().
//    Writes state.movers (outcomes), touching, counters, log, pps (counts, learners).
inline constexpr double kTouchGate = 0.15;  // m
void sense_touch(const WorldModel& model, WorldState& state, const BodySource& body,
                 const Perception& perception);

// 5. The peripersonal space on the believed body: the virtual taxels move with it,
//    the learners buffer what they see (learning on), and every kTaxelPeriod the
//    activations of the virtual taxels and of every taxel are evaluated.
//    Reads  model.robot, model.errors, model.learning; state.believed, joints,
//           joint_velocities (the taxels' velocities, for TTC), perceived, time.
//    Writes state.pps (poses, velocities, buffers, activations), next_taxel_update, skin[].activation,
//           control_parts.
void update_peripersonal_space(const WorldModel& model, WorldState& state);

// 6. Avoidance / reaching on the believed body with the PPS threshold, and the gaze at
//    the perceived objects (every kGazePeriod, its command held in between); the sum of
//    their commands moves the joints.
//    Reads  model.robot; state.believed, control_parts, perceived, pps.params().threshold,
//           time.
//    Writes state.controller, gaze, gaze_command, next_gaze_update, joint_velocities;
//           joints, link_poses and believed when anything moved.
void update_control(const WorldModel& model, WorldState& state);

// 7. The probes, when a record is due: activation, pressure and D of each probed taxel.
//    Reads  model.skin; state.time, skin, pps, perceived.
//    Writes state.probes.
void record_probes(const WorldModel& model, WorldState& state);

// ---- [SECTION] Between ticks -------------------------------------------------------------------
// Sets the true joints (clamped into the limits) and updates the true and believed
// poses; a teleport makes the body jump there at the next tick.
void set_joints(const WorldModel& model, WorldState& state, const JointVector& q,
                BodyMotion motion);
// The believed body again, after the joints, the errors or the skin changed.
void update_believed_body(const WorldModel& model, WorldState& state);
// What the movers act on now: the body's simulated objects (which it must have).
MoverContext mover_context(const WorldModel& model, WorldState& state, PhysicsWorld& objects);

// The true view of the eyes at `stamp`: what an EyeImageSource renders.
EyeView true_eye_view(const WorldModel& model, const WorldState& state, const BodySource& body,
                      double stamp);
// A pair of eye images rendered at `stamp` from the true eye poses, with what the
// robot believes of the cameras (its believed eye poses, the model's intrinsics).
EyeImages eye_images(const WorldModel& model, const WorldState& state, double stamp,
                     const Image& left, const Image& right);

}  // namespace periskin
