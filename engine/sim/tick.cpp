// [SECTION] Step
// [SECTION] Stages
// [SECTION] Between ticks
#include "sim/tick.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "physics/physics_world.h"

namespace periskin {

namespace {
// The next multiple of `period` after `time`: fixed clocks that do not drift with the tick.
double next_multiple(double time, double period) {
  return (std::floor(time / period + 1e-6) + 1.0) * period;
}
bool due(double time, double next) {
  return time + 1e-9 >= next;
}
}  // namespace

// ---- [SECTION] Step ----------------------------------------------------------------------------
void step(const WorldModel& model, WorldState& state, WorldSources sources) {
  move_objects(model, state, sources.body);
  advance_body(model, state, sources.body);
  perceive(model, state, sources.perception, sources.body, sources.eyes);
  sense_touch(model, state, sources.body, sources.perception);
  update_peripersonal_space(model, state);
  update_control(model, state);
  record_probes(model, state);
}

// ---- [SECTION] Stages --------------------------------------------------------------------------
void move_objects(const WorldModel& model, WorldState& state, BodySource& body) {
  PhysicsWorld* objects = body.physics();
  if (!objects) return;
  MoverContext ctx = mover_context(model, state, *objects);
  state.movers.tick(ctx);
}

void advance_body(const WorldModel& model, WorldState& state, BodySource& body) {
  body.command(state.joints, state.link_poses,
               state.teleport_pending ? BodyMotion::Teleport : BodyMotion::Move);
  state.teleport_pending = false;
  body.advance(WorldModel::kTimeStep);
  state.time += WorldModel::kTimeStep;
  ++state.ticks;
  const auto& tactile = body.tactile();
  for (std::size_t p = 0; p < state.skin.size(); ++p) state.skin[p].pressure = tactile[p];
  if (const PhysicsWorld* objects = body.physics()) state.movers.forget_missing(*objects);
  if (const auto q = body.measured_joints()) set_joints(model, state, *q, BodyMotion::Move);
}

void perceive(const WorldModel& model, WorldState& state, Perception& perception,
              const BodySource& body, EyeImageSource* eyes) {
  std::vector<TrueObject> truth;
  if (const PhysicsWorld* objects = body.physics())
    for (const ObjectState& o : objects->objects())
      truth.push_back({o.id, o.pose.translation(), o.linear_velocity, o.bounding_radius,
                       object_surface(o.shape, o.size, o.pose.linear())});
  perception.update(state.time, truth, state.rng);
  if (const auto due_at = perception.images_due(); eyes && due_at && due(state.time, *due_at)) {
    // Rendered now, at the first tick at or after the due time: the images show this tick.
    const EyeImagePair pair = eyes->render_eyes(true_eye_view(model, state, body, state.time));
    perception.take_images(eye_images(model, state, state.time, pair.left, pair.right));
    ++state.counters.eye_pairs;
  }
  state.perceived.clear();
  for (const TrackedObject& t : perception.objects())
    state.perceived.push_back({t.id, t.position, t.velocity, t.radius, t.surface});
}

namespace {
// The perceived object nearest the touched taxels (believed body), within kTouchGate
// of its surface (of its centre when its radius is unknown).
std::optional<int> perceived_near_touch(const WorldModel& model, const WorldState& state,
                                        std::size_t p, std::span<const int> slots) {
  const SkinPart& part = model.skin.parts()[p];
  Vec3 sum = Vec3::Zero();
  int n = 0;
  for (int slot : slots)
    if (const Taxel* t = part.taxel_at_slot(slot)) {
      sum += t->position;
      ++n;
    }
  if (n == 0 || state.perceived.empty()) return std::nullopt;
  const Vec3 touch = state.believed.part_pose(p) * (sum / n);
  std::optional<int> best;
  double best_gap = kTouchGate;
  for (const PerceivedObject& o : state.perceived) {
    if (!is_finite(o)) continue;
    const double gap = (o.position - touch).norm() - std::max(o.radius, 0.0);
    if (gap <= best_gap) {
      best_gap = gap;
      best = o.id;
    }
  }
  return best;
}
}  // namespace

void sense_touch(const WorldModel& model, WorldState& state, const BodySource& body,
                 const Perception& perception) {
  std::set<std::pair<int, std::size_t>> now;
  for (const SkinContact& c : body.contacts()) {
    state.movers.on_contact(c, model.robot);
    if (!c.part || c.slots.empty()) continue;
    const auto p = model.part_index(*c.part);
    if (!p) continue;
    const auto key = std::make_pair(c.object, *p);
    if (now.count(key)) continue;
    now.insert(key);
    if (state.touching.count(key)) continue;  // an ongoing contact: learned at its onset
    ++state.counters.contacts;
    ++state.counters.part_contacts[*c.part];
    std::string text = "object " + std::to_string(c.object) + " touched " +
                       model.skin.parts()[*p].name + " (" + std::to_string(c.slots.size()) +
                       " taxels)";
    std::optional<int> seen = c.object;
    if (!perception.knows_object_ids()) {
      seen = perceived_near_touch(model, state, *p, c.slots);
      if (!seen) {
        ++state.counters.unseen_touches;
        text += ": no perceived object near the touch";
      }
    }
    if (model.learning && seen) {
      const LearningReport r = state.pps.on_contact(state.time, *p, *seen, c.slots);
      if (r.learned) {
        ++state.counters.learned_events;
        text += ": learned " + std::to_string(r.positive_examples) + " positive, " +
                std::to_string(r.negative_examples) + " negative examples; modules";
        // The virtual taxels the contact pressed, as the 2015 code mapped its taxel list
        // (a module without a representation, the palm's 124, teaches only negatives).
        for (int id : state.pps.part(*p).touched_module_ids(c.slots))
          text += " " + std::to_string(id);
      }
    }
    state.log_event(std::move(text));
  }
  state.touching = std::move(now);
}

void update_peripersonal_space(const WorldModel& model, WorldState& state) {
  const std::vector<Iso3>& poses = state.believed.part_poses();
  SkinPps& pps = state.pps;
  pps.update_poses(poses);
  if (state.joint_velocities.isZero()) {
    pps.clear_velocities();
  } else {
    // Where the believed taxels will be a tick later at the joints' velocity: TTC is
    // measured from the object's velocity relative to them.
    const JointVector q = state.joints + state.joint_velocities * WorldModel::kTimeStep;
    BelievedBody later;
    later.update(model.robot, model.skin, model.part_links, model.errors, q,
                 model.robot.link_poses(q));
    pps.update_velocities(poses, later.part_poses(), WorldModel::kTimeStep);
  }
  if (model.learning) pps.observe(state.time, state.perceived);
  // Activations at the skin's own rate (perception brings news at 30 Hz anyway):
  // what the skin shows and the controller votes with.
  if (!due(state.time, state.next_taxel_update)) return;
  state.next_taxel_update = next_multiple(state.time, WorldModel::kTaxelPeriod);
  pps.evaluate(state.perceived);
  pps.evaluate_taxels(poses, state.perceived);
  for (std::size_t p = 0; p < state.skin.size(); ++p) {
    pps.slot_activations(p, state.skin[p].activation);
    ControlPart& part = state.control_parts[p];
    part.taxels.clear();
    const auto slots = pps.taxel_slots(p);
    const auto tposes = pps.taxel_poses(p);
    const auto act = pps.taxel_activations(p);
    for (std::size_t k = 0; k < slots.size(); ++k)
      part.taxels.push_back({tposes[k].position, tposes[k].normal, act[k], slots[k]});
  }
}

void update_control(const WorldModel& model, WorldState& state) {
  AvoidReachController& controller = state.controller;
  const bool gazing = state.gaze.params().enabled;
  const bool controlling =
      controller.mode() != ControlMode::Off || controller.status().phase != ControlPhase::Idle;
  state.joint_velocities.setZero();
  if (!controlling && !gazing) return;
  const JointVector& believed_q = state.believed.joints();
  JointVector qdot = JointVector::Zero();
  if (controlling) {
    // The parts' taxels and activations are refreshed with the taxel activations.
    qdot += controller.update(model.robot, believed_q, state.control_parts,
                              state.pps.params().threshold, WorldModel::kTimeStep);
  }
  if (gazing) {
    // The head runs at 100 Hz (as the iCub's gaze controller does): the command of one
    // update is held for kGazePeriod.
    if (due(state.time, state.next_gaze_update)) {
      state.next_gaze_update = next_multiple(state.time, WorldModel::kGazePeriod);
      std::vector<GazeObject> seen;
      for (const PerceivedObject& o : state.perceived) seen.push_back({o.id, o.position});
      state.gaze_command =
          state.gaze.update(model.robot, believed_q, seen, WorldModel::kGazePeriod);
    }
    qdot += state.gaze_command;
  }
  state.joint_velocities = qdot;
  if (!qdot.isZero())
    set_joints(model, state, state.joints + qdot * WorldModel::kTimeStep, BodyMotion::Move);
}

void record_probes(const WorldModel& model, WorldState& state) {
  TaxelProbes& probes = state.probes;
  if (probes.size() == 0 || !probes.due(state.time)) return;
  for (std::size_t i = 0; i < probes.size(); ++i) {
    const TaxelRef& ref = probes.taxels()[i];
    ProbeSample s;
    s.time = state.time;
    const auto p = model.part_index(ref.part);
    if (p && ref.slot >= 0 && ref.slot < model.skin.parts()[*p].num_slots) {
      const auto slot = static_cast<std::size_t>(ref.slot);
      s.activation = state.skin[*p].activation[slot];
      s.pressure = state.skin[*p].pressure[slot];
      const int index = state.pps.part(*p).representation_of_slot(ref.slot);
      if (index >= 0)
        s.distance = state.pps.probe_distance(*p, static_cast<std::size_t>(index), state.perceived);
    }
    probes.record(i, s);
  }
  probes.advance(state.time);
}

// ---- [SECTION] Between ticks -------------------------------------------------------------------
void set_joints(const WorldModel& model, WorldState& state, const JointVector& q,
                BodyMotion motion) {
  state.joints = model.robot.clamp(q);
  state.link_poses = model.robot.link_poses(state.joints);
  update_believed_body(model, state);
  if (motion == BodyMotion::Teleport) state.teleport_pending = true;
}

void update_believed_body(const WorldModel& model, WorldState& state) {
  state.believed.update(model.robot, model.skin, model.part_links, model.errors, state.joints,
                        state.link_poses);
}

EyeView true_eye_view(const WorldModel& model, const WorldState& state, const BodySource& body,
                      double stamp) {
  std::vector<ObjectState> objects;
  if (const PhysicsWorld* physics = body.physics()) objects = physics->objects();
  return {stamp, eye_poses(model.robot, state.link_poses), model.cameras,
          eye_scene(model.robot, state.link_poses, objects)};
}

EyeImages eye_images(const WorldModel& model, const WorldState& state, double stamp,
                     const Image& left, const Image& right) {
  const EyePoses believed = eye_poses(model.robot, state.believed.link_poses());
  return {stamp,
          &left,
          &right,
          believed.left * model.errors.left_camera_error,
          believed.right * model.errors.right_camera_error,
          model.cameras.left,
          model.cameras.right};
}

MoverContext mover_context(const WorldModel& model, WorldState& state, PhysicsWorld& objects) {
  return MoverContext{objects,     model.robot, model.skin,    model.part_links,
                      state.link_poses, state.pps, state.time, state.ticks,
                      state.rng,   state.log,   state.counters};
}

}  // namespace periskin
