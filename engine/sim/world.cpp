// [SECTION] Construction
// [SECTION] Robot state and belief
// [SECTION] Skin
// [SECTION] Objects
// [SECTION] Perception and peripersonal space
// [SECTION] Control
// [SECTION] Time
#include "sim/world.h"

#include <cmath>
#include <limits>

#include "core/error.h"
#include "perception/stereo_perception.h"
#include "sim/bullet_body.h"
#include "sim/scene_check.h"
#include "sim/tick.h"

namespace periskin {

// ---- [SECTION] Construction --------------------------------------------------------------------
World::World(const SceneDescription& scene)
    : World(model_from_scene(RobotModel::icub_v2(), scene), scene.seed, scene.physics,
            scene.perception, scene.pps) {
  if (!scene.pps_file.empty()) set_representation(scene_representation(scene, model_.skin).body);
  std::vector<std::string> pps_parts;
  for (SkinPartId id : scene.pps_parts) pps_parts.emplace_back(skin_part_name(id));
  state_.pps.set_active_parts(std::move(pps_parts));
  state_.pps.set_contact_rule(scene.pps_contacts);
  validate_vote_threshold(scene.pps.threshold);
  state_.controller.set_params(scene.control);
  state_.controller.set_mode(scene.control_mode);
  state_.gaze.set_params(scene.gaze);
  seed_ = scene.seed;
  stereo_params_.rate = scene.perception.rate;
  if (scene.perception_mode == PerceptionMode::Stereo) set_perception_mode(PerceptionMode::Stereo);

  JointVector q = model_.robot.posture(scene.robot.posture);
  for (const auto& [joint, value] : scene.robot.joints) q[joint] = value;
  set_joints(q, Motion::Teleport);
  update_peripersonal_space(model_, state_);

  for (const ObjectSpec& o : scene.objects) add_object(o);
  for (const auto& s : scene.showers) state_.movers.schedule_shower(s.start, s.request);
  state_.probes = TaxelProbes(scene.run.log_period);
  for (const TaxelRef& t : scene.probes) state_.probes.add(t);
}

World::World(RobotModel robot, SkinModel skin, std::uint64_t seed)
    : World(WorldModel(std::move(robot), std::move(skin)), seed, PhysicsParams{}, OracleParams{},
            PpsParams{}) {}

World::World(WorldModel model, std::uint64_t seed, const PhysicsParams& physics,
             const OracleParams& perception, const PpsParams& pps)
    : model_(std::move(model)), state_(model_, pps, seed), oracle_params_(perception), seed_(seed) {
  body_ = std::make_unique<BulletBody>(model_.robot, model_.skin, physics, state_.link_poses);
  perception_ = std::make_unique<OraclePerception>(perception);
  update_peripersonal_space(model_, state_);
}

World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

void World::set_body(std::unique_ptr<BodySource> body) {
  if (!body) throw Error("a World needs a body");
  clear_objects();
  body_ = std::move(body);
  body_->set_skin(model_.skin);
  state_.teleport_pending = true;
}

// ---- [SECTION] Robot state and belief ----------------------------------------------------------
void World::set_joints(const JointVector& q, Motion motion) {
  periskin::set_joints(model_, state_, q, motion);
}

void World::set_posture(const std::string& name) {
  set_joints(model_.robot.posture(name), Motion::Teleport);
}

void World::set_belief(const BodyErrors& errors) {
  errors.validate();
  model_.errors = errors;
  update_believed_body(model_, state_);
}

// ---- [SECTION] Skin ----------------------------------------------------------------------------
const Iso3& World::part_pose(const SkinPart& part) const {
  const auto idx = static_cast<std::size_t>(&part - model_.skin.parts().data());
  if (idx < model_.part_links.size())
    return state_.link_poses[static_cast<std::size_t>(model_.part_links[idx])];
  const auto link = model_.robot.link_index(part.link);  // a part that is not ours (a copy)
  if (!link) throw Error("unknown link '" + part.link + "'");
  return state_.link_poses[static_cast<std::size_t>(*link)];
}

Iso3 World::believed_part_pose(const SkinPart& part) const {
  const auto idx = static_cast<std::size_t>(&part - model_.skin.parts().data());
  if (idx < model_.part_links.size()) return state_.believed.part_pose(idx);
  const auto link = model_.robot.link_index(part.link);  // a part that is not ours (a copy)
  if (!link) throw Error("unknown link '" + part.link + "'");
  Iso3 pose = state_.believed.link_poses()[static_cast<std::size_t>(*link)];
  if (auto it = model_.errors.part_errors.find(part.id); it != model_.errors.part_errors.end())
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
  const SkinPart* part = model_.skin.find(ref.part);
  return part ? part->taxel_at_slot(ref.slot) : nullptr;
}

void World::replace_skin_part(SkinPart part) {
  if (!model_.robot.link_index(part.link))
    throw Error("skin part " + part.name + " is mounted on unknown link '" + part.link + "'");
  SkinModel next = model_.skin;
  next.replace(std::move(part));
  SkinPps pps = state_.pps;
  pps.set_skin(next);  // throws before anything changes when the geometry is unusable
  model_.set_skin(std::move(next));
  state_.pps = std::move(pps);
  state_.index_skin(model_);
  body_->set_skin(model_.skin);
  state_.next_taxel_update = state_.time;
  update_peripersonal_space(model_, state_);
}

// ---- [SECTION] Objects -------------------------------------------------------------------------
std::optional<MoverContext> World::movers() {
  PhysicsWorld* objects = body_->physics();
  if (!objects) return std::nullopt;
  return mover_context(model_, state_, *objects);
}

AddObjectResult World::add_object(const ObjectSpec& spec) {
  auto ctx = movers();
  return ctx ? periskin::add_object(*ctx, spec) : AddObjectResult{-1, "no simulated objects"};
}

AddObjectResult World::throw_object(const ThrowRequest& request) {
  auto ctx = movers();
  return ctx ? state_.movers.throw_object(*ctx, request)
             : AddObjectResult{-1, "no simulated objects"};
}

AddObjectResult World::start_approach(const ApproachRequest& request) {
  auto ctx = movers();
  return ctx ? state_.movers.start_approach(*ctx, request)
             : AddObjectResult{-1, "no simulated objects"};
}

void World::start_shower(const ShowerRequest& request) {
  if (auto ctx = movers()) state_.movers.start_shower(*ctx, request);
}

void World::stop_shower() {
  if (auto ctx = movers()) state_.movers.stop_shower(*ctx);
}

bool World::drag_object(int id, const Vec3& target) {
  auto ctx = movers();
  return ctx && state_.movers.drag_object(*ctx, id, target);
}

void World::release_drag() {
  if (auto ctx = movers()) state_.movers.release_drag(*ctx);
}

bool World::remove_object(int id) {
  auto ctx = movers();
  return ctx && state_.movers.remove_object(*ctx, id);
}

void World::clear_objects() {
  if (auto ctx = movers()) state_.movers.clear_objects(*ctx);
  state_.touching.clear();
}

std::vector<ObjectState> World::objects() const {
  const PhysicsWorld* physics = body_->physics();
  return physics ? physics->objects() : std::vector<ObjectState>{};
}

std::optional<ObjectState> World::object(int id) const {
  const PhysicsWorld* physics = body_->physics();
  return physics ? physics->object(id) : std::nullopt;
}

std::optional<int> World::pick_object(const Vec3& origin, const Vec3& direction) const {
  const Vec3 d = direction.normalized();
  std::optional<int> best;
  double best_t = std::numeric_limits<double>::infinity();
  for (const ObjectState& o : objects()) {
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

// ---- [SECTION] Perception and peripersonal space -----------------------------------------------
void World::set_perception(std::unique_ptr<Perception> perception) {
  if (!perception) throw Error("a World needs a perception");
  perception_ = std::move(perception);
  state_.perceived.clear();
}

void World::set_perception_params(const OracleParams& p) {
  set_perception(std::make_unique<OraclePerception>(p));
  oracle_params_ = p;
}

void World::set_perception_mode(PerceptionMode mode) {
  const auto now = perception_mode();
  if (!now)
    throw Error("the perception is the " + perception_->name() + "'s: it has no mode to switch");
  if (*now == mode) return;
  if (mode == PerceptionMode::Stereo)
    set_perception(std::make_unique<StereoPerception>(stereo_params_, seed_));
  else
    set_perception(std::make_unique<OraclePerception>(oracle_params_));
  state_.pps.forget_trajectories();
}

std::optional<PerceptionMode> World::perception_mode() const {
  if (dynamic_cast<const OraclePerception*>(perception_.get())) return PerceptionMode::Oracle;
  if (dynamic_cast<const StereoPerception*>(perception_.get())) return PerceptionMode::Stereo;
  return std::nullopt;
}

void World::take_eye_images(double stamp, const Image& left, const Image& right) {
  perception_->take_images(eye_images(model_, state_, stamp, left, right));
}

void World::set_representation(const BodyRepresentation& body) {
  // The file's parameters come with it: the controller must accept its threshold.
  if (!body.parts().empty()) validate_vote_threshold(body.parts().front().params().threshold);
  state_.pps.set_representation(body, model_.skin);
}

std::vector<World::TaxelView> World::observe_taxel(const TaxelRef& ref) const {
  const auto p = part_index(ref.part);
  if (!p) return {};
  return state_.pps.observe_slot(*p, ref.slot, state_.perceived);
}

// ---- [SECTION] Control -------------------------------------------------------------------------
void World::set_control_params(const AvoidReachParams& params) {
  state_.controller.set_params(params);
}

void World::set_pps_params(const PpsParams& params) {
  validate_vote_threshold(params.threshold);  // the controller must accept it first
  state_.pps.set_params(params);
  // The new parts start from their link-local poses: place them again now, so that a
  // paused app shows (and queries) the fields where the believed body has them.
  state_.pps.update_poses(state_.believed.part_poses());
}

// ---- [SECTION] Time ----------------------------------------------------------------------------
void World::step() {
  periskin::step(model_, state_, WorldSources{*body_, *perception_, eyes_});
}

void World::step_for(double seconds) {
  const auto n = static_cast<long long>(std::llround(seconds / kTimeStep));
  for (long long i = 0; i < n; ++i) step();
}

}  // namespace periskin
