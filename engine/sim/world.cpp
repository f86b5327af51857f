// [SECTION] Construction
// [SECTION] Robot state and belief
// [SECTION] Skin
// [SECTION] Objects and movers
// [SECTION] Perception and peripersonal space
// [SECTION] The tick
#include "sim/world.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/error.h"
#include "sim/scene_check.h"

namespace periskin {

// One approach under way (see ApproachRequest).
struct World::Approach {
  int object = -1;
  ApproachRequest request;
  TaxelRef target;
  Vec3 start = Vec3::Zero(), landing = Vec3::Zero(), direction = Vec3::UnitX();
  double speed = 0.1;
  double path = 0;  // distance start -> landing
  ApproachPhase phase = ApproachPhase::Approaching;
  double phase_start = 0;
  ApproachOutcome outcome;  // filled in as it goes; logged when it ends
};

// ---- [SECTION] Construction --------------------------------------------------------------------
namespace {
constexpr std::size_t kMaxEvents = 200;

}  // namespace

World::World(const SceneDescription& scene) : World(RobotModel::icub_v2(), scene) {}

World::World(const RobotModel& robot, const SceneDescription& scene)
    : World(robot, scene_skin(robot, scene), scene.seed, scene.physics, scene.perception,
            scene.pps) {
  if (!scene.pps_file.empty()) pps_->set_representation(scene_representation(scene, skin_).body);
  learning_ = scene.learning;
  AvoidReachParams control = scene.control;
  control.threshold = scene.pps.threshold;
  controller_.set_params(control);
  controller_.set_mode(scene.control_mode);
  gaze_.set_params(scene.gaze);
  belief_ = scene.belief;

  JointVector q = robot_.posture(scene.robot.posture);
  for (const auto& [joint, value] : scene.robot.joints) q[joint] = value;
  set_joints(q, Motion::Teleport);
  update_pps();

  for (const ObjectSpec& o : scene.objects) add_object(o);
  for (const auto& s : scene.showers) scheduled_showers_.emplace_back(s.start, s.request);
  std::stable_sort(scheduled_showers_.begin(), scheduled_showers_.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  probes_ = TaxelProbes(scene.run.log_period);
  for (const TaxelRef& t : scene.probes) probes_.add(t);
}

World::World(RobotModel robot, SkinModel skin, std::uint64_t seed)
    : World(std::move(robot), std::move(skin), seed, PhysicsParams{}, OracleParams{}, PpsParams{}) {
}

World::World(RobotModel robot, SkinModel skin, std::uint64_t seed, const PhysicsParams& physics,
             const OracleParams& perception, const PpsParams& pps)
    : robot_(std::move(robot)), skin_(std::move(skin)), rng_(seed) {
  index_skin();
  q_ = robot_.home();
  update_link_poses();
  physics_ = std::make_unique<PhysicsWorld>(robot_, skin_, physics, link_poses_);
  perception_ = std::make_unique<OraclePerception>(perception);
  pps_ = std::make_unique<SkinPps>(skin_, pps);
  update_pps();
}

World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

void World::index_skin() {
  part_links_.clear();
  skin_state_.clear();
  control_parts_.clear();
  for (const auto& part : skin_.parts()) {
    control_parts_.push_back(make_control_part(robot_, part.name, part.link));
    const auto link = robot_.link_index(part.link);
    if (!link)
      throw Error("skin part " + part.name + " is mounted on unknown link '" + part.link + "'");
    part_links_.push_back(*link);
    const auto n = static_cast<std::size_t>(part.num_slots);
    skin_state_.push_back({std::vector<double>(n, 0.0), std::vector<double>(n, 0.0)});
  }
}

void World::log(std::string text) {
  events_.push_back({time_, std::move(text)});
  ++events_logged_;
  while (events_.size() > kMaxEvents) events_.pop_front();
}

// ---- [SECTION] Robot state and belief ----------------------------------------------------------
void World::set_joints(const JointVector& q, Motion motion) {
  q_ = robot_.clamp(q);
  update_link_poses();
  if (motion == Motion::Teleport) teleport_pending_ = true;
}

void World::set_posture(const std::string& name) {
  set_joints(robot_.posture(name), Motion::Teleport);
}

void World::update_link_poses() {
  link_poses_ = robot_.link_poses(q_);
  believed_link_poses_ =
      belief_.joint_offsets.isZero() ? link_poses_ : robot_.link_poses(q_ + belief_.joint_offsets);
}

void World::set_belief(const BodyBelief& b) {
  if (!b.joint_offsets.allFinite()) throw Error("belief joint offsets must be finite");
  for (const auto& [id, e] : b.part_errors)
    if (!e.matrix().allFinite())
      throw Error("belief error of " + std::string(skin_part_name(id)) + " must be finite");
  belief_ = b;
  update_link_poses();
}

// ---- [SECTION] Skin ----------------------------------------------------------------------------
std::optional<std::size_t> World::part_index(SkinPartId id) const {
  for (std::size_t i = 0; i < skin_.parts().size(); ++i)
    if (skin_.parts()[i].id == id) return i;
  return std::nullopt;
}

const Iso3& World::part_pose(const SkinPart& part) const {
  const auto idx = static_cast<std::size_t>(&part - skin_.parts().data());
  if (idx < part_links_.size()) return link_poses_[static_cast<std::size_t>(part_links_[idx])];
  const auto link = robot_.link_index(part.link);  // a part that is not ours (a copy)
  if (!link) throw Error("unknown link '" + part.link + "'");
  return link_poses_[static_cast<std::size_t>(*link)];
}

Iso3 World::believed_part_pose(const SkinPart& part) const {
  const auto link = robot_.link_index(part.link);
  if (!link) throw Error("unknown link '" + part.link + "'");
  Iso3 pose = believed_link_poses_[static_cast<std::size_t>(*link)];
  if (auto it = belief_.part_errors.find(part.id); it != belief_.part_errors.end())
    pose = pose * it->second;
  return pose;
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

void World::replace_skin_part(SkinPart part) {
  if (!robot_.link_index(part.link))
    throw Error("skin part " + part.name + " is mounted on unknown link '" + part.link + "'");
  SkinModel next = skin_;
  next.replace(std::move(part));
  SkinPps pps = *pps_;
  pps.set_skin(next);  // throws before anything changes when the geometry is unusable
  skin_ = std::move(next);
  *pps_ = std::move(pps);
  index_skin();
  physics_->set_skin(skin_);
  next_taxel_update_ = time_;
  update_pps();
}

// ---- [SECTION] Objects and movers --------------------------------------------------------------
AddObjectResult World::add_object(const ObjectSpec& spec) {
  AddObjectResult r = physics_->add_object(spec);
  if (!r.added()) {
    ++counters_.refusals;
    log(r.refusal);
  }
  return r;
}

AddObjectResult World::throw_object(const ThrowRequest& t) {
  if (!t.from.allFinite() || !t.target.allFinite() || !std::isfinite(t.speed) || t.speed <= 0 ||
      t.speed > 50)
    throw Error("a throw needs finite points and a speed in (0, 50] m/s", {"", 0, 0, "throw"});
  ObjectSpec spec;
  spec.shape = t.object.shape;
  spec.size = t.object.size;
  spec.mass = t.object.mass;
  spec.color = t.object.color;
  spec.pose = Iso3(Eigen::Translation3d(t.from));
  spec.linear_velocity = throw_velocity(t.from, t.target, t.speed, physics_->params().gravity);
  spec.gravity = true;
  AddObjectResult r = add_object(spec);
  if (r.added()) ++counters_.throws;
  return r;
}

AddObjectResult World::start_approach(const ApproachRequest& req) {
  auto bad = [](const char* field, const char* what) {
    return Error(what, {"", 0, 0, std::string("approach.") + field});
  };
  if (!(req.speed_min > 0 && req.speed_max >= req.speed_min && req.speed_max <= 2.0))
    throw bad("speed", "needs 0 < speed_min <= speed_max <= 2 m/s");
  if (!(req.landing_sigma >= 0 && req.landing_sigma <= 0.5))
    throw bad("spread", "must be in [0, 0.5] m");
  if (!(req.start_distance_min > 0 && req.start_distance_max >= req.start_distance_min &&
        req.start_distance_max <= 2.0))
    throw bad("start_distance", "needs 0 < min <= max <= 2 m");
  const auto p = part_index(req.part);
  if (!p) throw bad("part", "the skin has no such part");
  const SkinPart& part = skin_.parts()[*p];
  int slot = -1;
  if (req.slot) {
    slot = *req.slot;
  } else {
    const auto& ids = req.slots.empty() ? pps_->virtual_ids(*p) : req.slots;
    if (ids.empty()) throw bad("part", "the part has no virtual taxels");
    slot = ids[static_cast<std::size_t>(rng_.uniform_int(0, static_cast<int>(ids.size()) - 1))];
  }
  const Taxel* taxel = part.taxel_at_slot(slot);
  if (!taxel) throw bad("slot", "no taxel at that slot");

  const Vec3 pos = taxel_position(part, *taxel);
  const Vec3 nrm = taxel_normal(part, *taxel);
  const Mat3 frame = frame_from_z(nrm);
  const Vec3 tx = frame.col(0), ty = frame.col(1);
  auto approach = std::make_unique<Approach>();
  approach->request = req;
  approach->target = {req.part, slot};
  approach->landing =
      pos + rng_.gaussian(0, req.landing_sigma) * tx + rng_.gaussian(0, req.landing_sigma) * ty;
  approach->start = pos + rng_.uniform(req.start_distance_min, req.start_distance_max) * nrm +
                    rng_.uniform(-req.start_spread, req.start_spread) * tx +
                    rng_.uniform(-req.start_spread, req.start_spread) * ty;
  const Vec3 path = approach->landing - approach->start;
  approach->path = path.norm();
  approach->direction = path / approach->path;
  approach->speed = rng_.uniform(req.speed_min, req.speed_max);
  approach->phase_start = time_;
  approach->outcome.part = req.part;
  approach->outcome.slot = slot;
  approach->outcome.start = time_;
  approach->outcome.min_distance = std::numeric_limits<double>::infinity();

  ObjectSpec spec;
  spec.shape = req.object.shape;
  spec.size = req.object.size;
  spec.mass = req.object.mass;
  spec.color = req.object.color;
  spec.pose = Iso3(Eigen::Translation3d(approach->start));
  spec.gravity = false;
  AddObjectResult r = add_object(spec);
  if (!r.added()) return r;
  approach->object = r.id;
  physics_->carry_object(r.id, approach->direction * approach->speed);
  ++counters_.approaches;
  approaches_.push_back(std::move(approach));
  return r;
}

void World::start_shower(const ShowerRequest& request) {
  if (request.count < 1 || request.count > 100000)
    throw Error("must be in [1, 100000]", {"", 0, 0, "shower.count"});
  if (!part_index(request.approach.part))
    throw Error("the skin has no such part", {"", 0, 0, "shower.part"});
  shower_ = request;
  shower_status_ = ShowerStatus{};
  shower_status_.active = true;
  shower_status_.part = request.approach.part;
  shower_status_.count = request.count;
  shower_next_start_ = time_;
  log("shower of " + std::to_string(request.count) + " approaches at " +
      std::string(skin_part_name(request.approach.part)));
}

void World::stop_shower() {
  if (!shower_status_.active) return;
  shower_status_.active = false;
  shower_.reset();
  log("shower stopped after " + std::to_string(shower_status_.started) + " approaches");
}

bool World::drag_object(int id, const Vec3& target) {
  if (!target.allFinite() || !physics_->object(id)) return false;
  if (drag_id_ && *drag_id_ != id) release_drag();
  // A dragged object is no longer part of an approach.
  approaches_.erase(std::remove_if(approaches_.begin(), approaches_.end(),
                                   [id](const auto& a) { return a->object == id; }),
                    approaches_.end());
  drag_id_ = id;
  drag_target_ = target;
  return true;
}

void World::release_drag() {
  if (drag_id_) physics_->release_object(*drag_id_);
  drag_id_.reset();
}

bool World::remove_object(int id) {
  if (drag_id_ == id) drag_id_.reset();
  approaches_.erase(std::remove_if(approaches_.begin(), approaches_.end(),
                                   [id](const auto& a) { return a->object == id; }),
                    approaches_.end());
  return physics_->remove_object(id);
}

void World::clear_objects() {
  stop_shower();
  approaches_.clear();
  drag_id_.reset();
  physics_->clear_objects();
  touching_.clear();
}

std::vector<ObjectState> World::objects() const {
  return physics_->objects();
}
std::optional<ObjectState> World::object(int id) const {
  return physics_->object(id);
}

std::optional<ApproachPhase> World::approach_phase(int id) const {
  for (const auto& a : approaches_)
    if (a->object == id) return a->phase;
  return std::nullopt;
}

std::optional<int> World::pick_object(const Vec3& origin, const Vec3& direction) const {
  const Vec3 d = direction.normalized();
  std::optional<int> best;
  double best_t = std::numeric_limits<double>::infinity();
  for (const ObjectState& o : physics_->objects()) {
    const Vec3 c = o.pose.translation() - origin;
    const double along = c.dot(d);
    const double perp2 = c.squaredNorm() - along * along;
    const double r2 = o.bounding_radius * o.bounding_radius;
    if (perp2 > r2) continue;
    const double t = along - std::sqrt(r2 - perp2);
    if (t > 0 && t < best_t) {
      best_t = t;
      best = o.id;
    }
  }
  return best;
}

const std::vector<SkinContact>& World::contacts() const {
  return physics_->contacts();
}

void World::update_min_distance(Approach& a, const ObjectState& o) const {
  const SkinPart& part = skin_.parts()[*part_index(a.target.part)];
  const Iso3& pose = part_pose(part);
  const Vec3 c = pose.inverse() * o.pose.translation();
  for (const Taxel& t : part.taxels) {
    // The surface is at least (centre distance - bounding radius) away: skip what cannot be nearer.
    const double reach = a.outcome.min_distance + o.bounding_radius;
    if ((t.position - c).squaredNorm() >= reach * reach) continue;
    a.outcome.min_distance =
        std::min(a.outcome.min_distance,
                 object_surface_distance(o.shape, o.size, o.pose, pose * t.position));
  }
}

void World::tick_movers() {
  if (drag_id_) {
    if (auto o = physics_->object(*drag_id_)) {
      Vec3 v =
          (drag_target_ - o->pose.translation()) * 15.0;  // 1/s: a stiff, critically fast spring
      if (v.norm() > 3.0) v *= 3.0 / v.norm();
      physics_->carry_object(*drag_id_, v);
    } else {
      drag_id_.reset();
    }
  }
  for (auto it = approaches_.begin(); it != approaches_.end();) {
    Approach& a = **it;
    const auto o = physics_->object(a.object);
    bool done = !o;
    if (o) {
      // How close the object's surface comes to the target part's skin (true body),
      // every 5 ms: at 15 cm/s that misses at most 0.75 mm.
      if (ticks_ % 5 == 0) update_min_distance(a, *o);
      const double in_phase = time_ - a.phase_start;
      switch (a.phase) {
        case ApproachPhase::Approaching: {
          const double progress = (o->pose.translation() - a.start).dot(a.direction);
          if (a.outcome.touched || a.outcome.bumped) {
            a.phase = ApproachPhase::Pressing;
            a.phase_start = time_;
          } else if (progress > a.path + a.request.overshoot || in_phase > 60.0) {
            a.phase = ApproachPhase::Withdrawing;
            a.phase_start = time_;
            physics_->carry_object(a.object, -a.direction * a.request.withdraw_speed);
          }
          break;
        }
        case ApproachPhase::Pressing:
          if (in_phase >= a.request.hold) {
            a.phase = ApproachPhase::Withdrawing;
            a.phase_start = time_;
            physics_->carry_object(a.object, -a.direction * a.request.withdraw_speed);
          }
          break;
        case ApproachPhase::Withdrawing:
          if (in_phase * a.request.withdraw_speed >= a.request.withdraw_distance) {
            physics_->remove_object(a.object);
            done = true;
          }
          break;
      }
    }
    if (done) {
      a.outcome.object = a.object;
      a.outcome.end = time_;
      outcomes_.push_back(a.outcome);
      if (a.outcome.touched) {
        ++counters_.approach_touches;
      } else {
        ++counters_.approach_misses;
      }
      if (a.outcome.from_shower && shower_status_.active) {
        (a.outcome.touched ? shower_status_.touched : shower_status_.missed)++;
        shower_next_start_ = time_ + (shower_ ? shower_->gap : 0.0);
        if (shower_status_.started >= shower_status_.count && shower_status_.active) {
          shower_status_.active = false;
          shower_.reset();
          log("shower done: " + std::to_string(shower_status_.touched) + " of " +
              std::to_string(shower_status_.count) + " approaches touched");
        }
      }
      it = approaches_.erase(it);
    } else {
      ++it;
    }
  }
}

void World::tick_shower() {
  while (!scheduled_showers_.empty() && scheduled_showers_.front().first <= time_ + 1e-9 &&
         !shower_status_.active) {
    start_shower(scheduled_showers_.front().second);
    scheduled_showers_.erase(scheduled_showers_.begin());
  }
  if (!shower_status_.active || !shower_) return;
  const bool in_flight = std::any_of(approaches_.begin(), approaches_.end(),
                                     [](const auto& a) { return a->outcome.from_shower; });
  if (in_flight || time_ + 1e-9 < shower_next_start_ ||
      shower_status_.started >= shower_status_.count)
    return;
  const AddObjectResult r = start_approach(shower_->approach);
  ++shower_status_.started;
  if (r.added()) {
    approaches_.back()->outcome.from_shower = true;
  } else {
    shower_next_start_ = time_ + 1.0;  // at the cap: try again later
  }
}

// ---- [SECTION] Perception and peripersonal space -----------------------------------------------
void World::set_perception_params(const OracleParams& p) {
  perception_ = std::make_unique<OraclePerception>(p);
}

std::vector<PerceivedObject> World::perceived_for_pps() const {
  std::vector<PerceivedObject> out;
  for (const TrackedObject& t : perception_->objects())
    out.push_back({t.id, t.position, t.velocity, t.radius});
  return out;
}

void World::update_pps() {
  std::vector<Iso3> poses;
  poses.reserve(skin_.parts().size());
  for (const SkinPart& part : skin_.parts()) poses.push_back(believed_part_pose(part));
  pps_->update_poses(poses);
  const std::vector<PerceivedObject> objects = perceived_for_pps();
  if (learning_) pps_->observe(time_, objects);
  // Activations at the skin's own rate (perception brings news at 30 Hz anyway):
  // what the skin shows and the controller votes with.
  if (time_ + 1e-9 >= next_taxel_update_) {
    next_taxel_update_ = (std::floor(time_ / kTaxelPeriod + 1e-6) + 1.0) * kTaxelPeriod;
    pps_->evaluate(objects);
    pps_->evaluate_taxels(poses, objects);
    for (std::size_t p = 0; p < skin_state_.size(); ++p) {
      pps_->slot_activations(p, skin_state_[p].activation);
      ControlPart& part = control_parts_[p];
      part.taxels.clear();
      const auto slots = pps_->taxel_slots(p);
      const auto tposes = pps_->taxel_poses(p);
      const auto act = pps_->taxel_activations(p);
      for (std::size_t k = 0; k < slots.size(); ++k)
        part.taxels.push_back({tposes[k].position, tposes[k].normal, act[k], slots[k]});
    }
  }
}

std::vector<World::TaxelView> World::observe_taxel(const TaxelRef& ref) const {
  std::vector<TaxelView> out;
  const auto p = part_index(ref.part);
  if (!p) return out;
  const PartRepresentation& rep = pps_->part(*p);
  const int index = rep.representation_of_slot(ref.slot);
  if (index < 0) return out;
  const TaxelPose& pose = pps_->virtual_poses(*p)[static_cast<std::size_t>(index)];
  for (const PerceivedObject& o : perceived_for_pps()) {
    TaxelView v;
    v.object = o.id;
    v.observation = observe(pose, o, pps_->params());
    if (v.observation.inside)
      v.activation =
          rep.representation(index).activation(v.observation.distance, v.observation.ttc);
    out.push_back(v);
  }
  return out;
}

void World::record_probes() {
  if (probes_.size() == 0 || !probes_.due(time_)) return;
  const std::vector<PerceivedObject> objects = perceived_for_pps();
  for (std::size_t i = 0; i < probes_.size(); ++i) {
    const TaxelRef& ref = probes_.taxels()[i];
    ProbeSample s;
    s.time = time_;
    const auto p = part_index(ref.part);
    if (!p || ref.slot < 0 || ref.slot >= skin_.parts()[*p].num_slots) {
      probes_.record(i, s);
      continue;
    }
    const auto slot = static_cast<std::size_t>(ref.slot);
    s.activation = skin_state_[*p].activation[slot];
    s.pressure = skin_state_[*p].pressure[slot];
    const PartRepresentation& rep = pps_->part(*p);
    const int index = rep.representation_of_slot(ref.slot);
    if (index >= 0) {
      const TaxelPose& pose = pps_->virtual_poses(*p)[static_cast<std::size_t>(index)];
      const int best = pps_->best_objects(*p)[static_cast<std::size_t>(index)];
      if (best >= 0 && static_cast<std::size_t>(best) < objects.size()) {
        s.distance =
            observe(pose, objects[static_cast<std::size_t>(best)], pps_->params()).distance;
      } else {
        double nearest = std::numeric_limits<double>::infinity();
        for (const PerceivedObject& o : objects) {
          const TaxelObservation ob = observe(pose, o, pps_->params());
          if (ob.inside && std::abs(ob.distance) < std::abs(nearest)) nearest = ob.distance;
        }
        if (std::isfinite(nearest)) s.distance = nearest;
      }
    }
    probes_.record(i, s);
  }
  probes_.advance(time_);
}

// ---- [SECTION] Control -------------------------------------------------------------------------
void World::set_control_params(const AvoidReachParams& params) {
  AvoidReachParams p = params;
  p.threshold = pps_->params().threshold;
  controller_.set_params(p);
}

void World::set_pps_params(const PpsParams& params) {
  // Both must accept the threshold before either changes.
  AvoidReachParams c = controller_.params();
  c.threshold = params.threshold;
  c.validate();
  pps_->set_params(params);
  controller_.set_params(c);
}

void World::update_control() {
  const bool gazing = gaze_.params().enabled;
  if (controller_.mode() == ControlMode::Off && controller_.status().phase == ControlPhase::Idle &&
      !gazing)
    return;
  const JointVector believed_q = q_ + belief_.joint_offsets;
  JointVector qdot = JointVector::Zero();
  if (controller_.mode() != ControlMode::Off || controller_.status().phase != ControlPhase::Idle) {
    // The parts' taxels and activations are refreshed with the taxel activations (update_pps).
    qdot += controller_.update(robot_, believed_q, control_parts_, kTimeStep);
  }
  if (gazing) {
    // The head runs at 100 Hz (as the iCub's gaze controller does): the command of one
    // update is held for kGazePeriod.
    if (time_ + 1e-9 >= next_gaze_update_) {
      next_gaze_update_ = (std::floor(time_ / kGazePeriod + 1e-6) + 1.0) * kGazePeriod;
      std::vector<GazeObject> seen;
      for (const TrackedObject& t : perception_->objects()) seen.push_back({t.id, t.position});
      gaze_qdot_ = gaze_.update(robot_, believed_q, seen, kGazePeriod);
    }
    qdot += gaze_qdot_;
  }
  if (!qdot.isZero()) set_joints(q_ + qdot * kTimeStep, Motion::Move);
}

// ---- [SECTION] The tick ------------------------------------------------------------------------
void World::handle_contacts() {
  std::set<std::pair<int, std::size_t>> now;
  for (const SkinContact& c : physics_->contacts()) {
    const bool on_skin = c.part && !c.slots.empty();
    for (auto& a : approaches_) {
      if (a->object != c.object) continue;
      if (on_skin) {
        if (!a->outcome.touched) a->outcome.touched_part = c.part;
        a->outcome.touched = true;
      } else {
        if (!a->outcome.bumped)
          a->outcome.bumped_link = robot_.links()[static_cast<std::size_t>(c.link)].name;
        a->outcome.bumped = true;
      }
    }
    if (!on_skin) continue;
    const auto p = part_index(*c.part);
    if (!p) continue;
    const auto key = std::make_pair(c.object, *p);
    if (now.count(key)) continue;
    now.insert(key);
    if (touching_.count(key)) continue;  // an ongoing contact: learned at its onset
    ++counters_.contacts;
    ++counters_.part_contacts[*c.part];
    std::string text = "object " + std::to_string(c.object) + " touched " + skin_.parts()[*p].name +
                       " (" + std::to_string(c.slots.size()) + " taxels)";
    if (learning_) {
      const LearningReport r = pps_->on_contact(time_, *p, c.object, c.slots);
      if (r.learned) {
        ++counters_.learned_events;
        text += ": learned " + std::to_string(r.positive_examples) + " positive, " +
                std::to_string(r.negative_examples) + " negative examples";
      }
    }
    log(std::move(text));
  }
  touching_ = std::move(now);
}

void World::step() {
  tick_shower();
  tick_movers();
  if (teleport_pending_) {
    physics_->place_robot(link_poses_);
    teleport_pending_ = false;
  } else {
    physics_->set_robot_pose(link_poses_);
  }
  physics_->step(PhysicsWorld::kTimeStep);
  time_ += kTimeStep;
  ++ticks_;
  for (std::size_t p = 0; p < skin_state_.size(); ++p)
    skin_state_[p].pressure = physics_->pressures()[p];
  if (drag_id_ && !physics_->object(*drag_id_)) drag_id_.reset();

  std::vector<TrueObject> truth;
  for (const ObjectState& o : physics_->objects())
    truth.push_back({o.id, o.pose.translation(), o.linear_velocity, o.bounding_radius});
  perception_->update(time_, truth, rng_);
  handle_contacts();
  update_pps();
  update_control();
  record_probes();
}

void World::step_for(double seconds) {
  const auto n = static_cast<long long>(std::llround(seconds / kTimeStep));
  for (long long i = 0; i < n; ++i) step();
}

}  // namespace periskin
