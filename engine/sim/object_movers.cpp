// [SECTION] Names and throws
// [SECTION] Context
// [SECTION] Approach
// [SECTION] Shower
// [SECTION] Drag
// [SECTION] Movers
#include "sim/object_movers.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "core/limits.h"

namespace periskin {

// ---- [SECTION] Names and throws ----------------------------------------------------------------
ApproachTally tally(std::span<const ApproachOutcome> outcomes) {
  ApproachTally t;
  for (const ApproachOutcome& a : outcomes) {
    ++t.approaches;
    t.touched += a.touched;
    t.bumped += a.bumped;
    if (!a.touched && !a.bumped) {
      ++t.no_contact;
      t.closest = std::min(t.closest, a.min_distance);
    }
  }
  return t;
}

std::string_view to_string(ApproachPhase p) {
  switch (p) {
    case ApproachPhase::Approaching:
      return "approaching";
    case ApproachPhase::Pressing:
      return "pressing";
    case ApproachPhase::Withdrawing:
      return "withdrawing";
  }
  return "?";
}

Vec3 throw_velocity(const Vec3& from, const Vec3& target, double speed, const Vec3& gravity) {
  const Vec3 delta = target - from;
  const double distance = delta.norm();
  if (distance < 1e-9 || speed <= 0) return Vec3::Zero();
  // Flight time of the straight-line speed, then the velocity whose parabola
  // passes through the target at that time: from + v T + g T^2 / 2 = target.
  const double t = distance / speed;
  return delta / t - 0.5 * gravity * t;
}

namespace {
ObjectSpec spec_of(const ObjectKind& kind, const Vec3& position) {
  ObjectSpec spec;
  spec.shape = kind.shape;
  spec.size = kind.size;
  spec.mass = kind.mass;
  spec.color = kind.color;
  spec.pose = Iso3(Eigen::Translation3d(position));
  return spec;
}
}  // namespace

// ---- [SECTION] Context -------------------------------------------------------------------------
std::optional<std::size_t> MoverContext::part_index(SkinPartId id) const {
  for (std::size_t i = 0; i < skin.parts().size(); ++i)
    if (skin.parts()[i].id == id) return i;
  return std::nullopt;
}

const Iso3& MoverContext::part_pose(std::size_t part) const {
  return link_poses[static_cast<std::size_t>(part_links[part])];
}

AddObjectResult add_object(MoverContext& ctx, const ObjectSpec& spec) {
  AddObjectResult r = ctx.objects.add_object(spec);
  if (!r.added()) {
    ++ctx.counters.refusals;
    ctx.log.add(ctx.time, r.refusal);
  }
  return r;
}

// ---- [SECTION] Approach ------------------------------------------------------------------------
Approach Approach::plan(MoverContext& ctx, const ApproachRequest& req) {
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
  const auto p = ctx.part_index(req.part);
  if (!p) throw bad("part", "the skin has no such part");
  const SkinPart& part = ctx.skin.parts()[*p];
  int slot = -1;
  if (req.slot) {
    slot = *req.slot;
  } else {
    const auto& ids = req.slots.empty() ? ctx.pps.virtual_ids(*p) : req.slots;
    if (ids.empty()) throw bad("part", "the part has no virtual taxels");
    slot = ids[static_cast<std::size_t>(ctx.rng.uniform_int(0, static_cast<int>(ids.size()) - 1))];
  }
  const Taxel* taxel = part.taxel_at_slot(slot);
  if (!taxel) throw bad("slot", "no taxel at that slot");

  const Iso3& part_pose = ctx.part_pose(*p);
  const Vec3 pos = part_pose * taxel->position;
  const Vec3 nrm = (part_pose.linear() * taxel->normal).normalized();
  const Mat3 frame = frame_from_z(nrm);
  const Vec3 tx = frame.col(0), ty = frame.col(1);
  Rng& rng = ctx.rng;
  Approach a;
  a.request_ = req;
  // The draws keep their order (landing, then start, then speed): a scene and seed
  // always give the same approaches.
  a.landing_ = pos + rng.gaussian(0, req.landing_sigma) * tx + rng.gaussian(0, req.landing_sigma) * ty;
  a.start_ = pos + rng.uniform(req.start_distance_min, req.start_distance_max) * nrm +
             rng.uniform(-req.start_spread, req.start_spread) * tx +
             rng.uniform(-req.start_spread, req.start_spread) * ty;
  const Vec3 path = a.landing_ - a.start_;
  a.path_ = path.norm();
  a.direction_ = path / a.path_;
  a.speed_ = rng.uniform(req.speed_min, req.speed_max);
  a.phase_start_ = ctx.time;
  a.outcome_.part = req.part;
  a.outcome_.slot = slot;
  a.outcome_.start = ctx.time;
  a.outcome_.min_distance = std::numeric_limits<double>::infinity();
  return a;
}

ObjectSpec Approach::object_spec() const {
  ObjectSpec spec = spec_of(request_.object, start_);
  spec.gravity = false;
  return spec;
}

void Approach::on_contact(const SkinContact& c, const RobotModel& robot) {
  if (c.part && !c.slots.empty()) {
    if (!outcome_.touched) outcome_.touched_part = c.part;
    outcome_.touched = true;
  } else {
    if (!outcome_.bumped) outcome_.bumped_link = robot.links()[static_cast<std::size_t>(c.link)].name;
    outcome_.bumped = true;
  }
}

void Approach::measure(const MoverContext& ctx, const ObjectState& o) {
  const std::size_t p = *ctx.part_index(request_.part);
  const SkinPart& part = ctx.skin.parts()[p];
  const Iso3& pose = ctx.part_pose(p);
  const Vec3 c = pose.inverse() * o.pose.translation();
  for (const Taxel& t : part.taxels) {
    // The surface is at least (centre distance - bounding radius) away: skip what cannot be nearer.
    const double reach = outcome_.min_distance + o.bounding_radius;
    if ((t.position - c).squaredNorm() >= reach * reach) continue;
    outcome_.min_distance = std::min(outcome_.min_distance,
                                     object_surface_distance(o.shape, o.size, o.pose, pose * t.position));
  }
}

void Approach::withdraw(MoverContext& ctx) {
  phase_ = ApproachPhase::Withdrawing;
  phase_start_ = ctx.time;
  ctx.objects.carry_object(object_, -direction_ * request_.withdraw_speed);
}

bool Approach::tick(MoverContext& ctx) {
  const auto o = ctx.objects.object(object_);
  bool done = !o;
  if (o) {
    // How close the object's surface comes to the target part's skin (true body),
    // every 5 ms: at 15 cm/s that misses at most 0.75 mm.
    if (ctx.ticks % 5 == 0) measure(ctx, *o);
    const double in_phase = ctx.time - phase_start_;
    switch (phase_) {
      case ApproachPhase::Approaching: {
        const double progress = (o->pose.translation() - start_).dot(direction_);
        if (outcome_.touched || outcome_.bumped) {
          phase_ = ApproachPhase::Pressing;
          phase_start_ = ctx.time;
        } else if (progress > path_ + request_.overshoot || in_phase > 60.0) {
          withdraw(ctx);
        }
        break;
      }
      case ApproachPhase::Pressing:
        if (in_phase >= request_.hold) withdraw(ctx);
        break;
      case ApproachPhase::Withdrawing:
        if (in_phase * request_.withdraw_speed >= request_.withdraw_distance) {
          ctx.objects.remove_object(object_);
          done = true;
        }
        break;
    }
  }
  if (done) {
    outcome_.object = object_;
    outcome_.end = ctx.time;
  }
  return done;
}

// ---- [SECTION] Shower --------------------------------------------------------------------------
void Shower::schedule(double start, const ShowerRequest& request) {
  scheduled_.emplace_back(start, request);
  std::stable_sort(scheduled_.begin(), scheduled_.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
}

void Shower::start(MoverContext& ctx, const ShowerRequest& request) {
  if (request.count < 1 || request.count > limits::kMaxShowerCount)
    throw Error("must be in [1, " + std::to_string(limits::kMaxShowerCount) + "]",
                {"", 0, 0, "shower.count"});
  if (!ctx.part_index(request.approach.part))
    throw Error("the skin has no such part", {"", 0, 0, "shower.part"});
  request_ = request;
  status_ = ShowerStatus{};
  status_.active = true;
  status_.part = request.approach.part;
  status_.count = request.count;
  next_start_ = ctx.time;
  ctx.log.add(ctx.time, "shower of " + std::to_string(request.count) + " approaches at " +
                            std::string(skin_part_name(request.approach.part)));
}

void Shower::stop(MoverContext& ctx) {
  if (!status_.active) return;
  status_.active = false;
  request_.reset();
  ctx.log.add(ctx.time, "shower stopped after " + std::to_string(status_.started) + " approaches");
}

bool Shower::approach_due(MoverContext& ctx, bool in_flight) {
  while (!scheduled_.empty() && scheduled_.front().first <= ctx.time + 1e-9 && !status_.active) {
    start(ctx, scheduled_.front().second);
    scheduled_.erase(scheduled_.begin());
  }
  if (!status_.active || !request_) return false;
  return !in_flight && ctx.time + 1e-9 >= next_start_ && status_.started < status_.count;
}

void Shower::approach_started(const MoverContext& ctx, bool added) {
  ++status_.started;
  if (!added) next_start_ = ctx.time + 1.0;  // at the cap: try again later
}

void Shower::approach_ended(MoverContext& ctx, const ApproachOutcome& outcome) {
  if (!status_.active) return;
  (outcome.touched ? status_.touched : status_.missed)++;
  next_start_ = ctx.time + (request_ ? request_->gap : 0.0);
  if (status_.started >= status_.count) {
    status_.active = false;
    request_.reset();
    ctx.log.add(ctx.time, "shower done: " + std::to_string(status_.touched) + " of " +
                              std::to_string(status_.count) + " approaches touched");
  }
}

// ---- [SECTION] Drag ----------------------------------------------------------------------------
bool Drag::grab(PhysicsWorld& objects, int id, const Vec3& target) {
  if (!target.allFinite() || !objects.object(id)) return false;
  if (id_ && *id_ != id) release(objects);
  id_ = id;
  target_ = target;
  return true;
}

void Drag::release(PhysicsWorld& objects) {
  if (id_) objects.release_object(*id_);
  id_.reset();
}

void Drag::tick(PhysicsWorld& objects) {
  if (!id_) return;
  if (auto o = objects.object(*id_)) {
    Vec3 v = (target_ - o->pose.translation()) * 15.0;  // 1/s: a stiff, critically fast spring
    if (v.norm() > 3.0) v *= 3.0 / v.norm();
    objects.carry_object(*id_, v);
  } else {
    id_.reset();
  }
}

// ---- [SECTION] Movers --------------------------------------------------------------------------
AddObjectResult ObjectMovers::throw_object(MoverContext& ctx, const ThrowRequest& t) {
  if (!t.from.allFinite() || !t.target.allFinite() || !std::isfinite(t.speed) || t.speed <= 0 ||
      t.speed > 50)
    throw Error("a throw needs finite points and a speed in (0, 50] m/s", {"", 0, 0, "throw"});
  ObjectSpec spec = spec_of(t.object, t.from);
  spec.linear_velocity = throw_velocity(t.from, t.target, t.speed, ctx.objects.params().gravity);
  spec.gravity = true;
  AddObjectResult r = add_object(ctx, spec);
  if (r.added()) ++ctx.counters.throws;
  return r;
}

AddObjectResult ObjectMovers::start_approach(MoverContext& ctx, const ApproachRequest& request) {
  Approach a = Approach::plan(ctx, request);
  AddObjectResult r = add_object(ctx, a.object_spec());
  if (!r.added()) return r;
  a.attach(r.id);
  ctx.objects.carry_object(r.id, a.velocity());
  ++ctx.counters.approaches;
  approaches_.push_back(std::move(a));
  return r;
}

void ObjectMovers::forget_approach(int id) {
  approaches_.erase(std::remove_if(approaches_.begin(), approaches_.end(),
                                   [id](const Approach& a) { return a.object() == id; }),
                    approaches_.end());
}

bool ObjectMovers::drag_object(MoverContext& ctx, int id, const Vec3& target) {
  if (!drag_.grab(ctx.objects, id, target)) return false;
  forget_approach(id);
  return true;
}

bool ObjectMovers::remove_object(MoverContext& ctx, int id) {
  if (drag_.object() == id) drag_.forget();
  forget_approach(id);
  return ctx.objects.remove_object(id);
}

void ObjectMovers::clear_objects(MoverContext& ctx) {
  shower_.stop(ctx);
  approaches_.clear();
  drag_.forget();
  ctx.objects.clear_objects();
}

void ObjectMovers::tick(MoverContext& ctx) {
  const bool in_flight = std::any_of(approaches_.begin(), approaches_.end(),
                                     [](const Approach& a) { return a.outcome().from_shower; });
  if (shower_.approach_due(ctx, in_flight)) {
    const AddObjectResult r = start_approach(ctx, shower_.approach());
    shower_.approach_started(ctx, r.added());
    if (r.added()) approaches_.back().set_from_shower();
  }
  drag_.tick(ctx.objects);
  for (auto it = approaches_.begin(); it != approaches_.end();) {
    if (!it->tick(ctx)) {
      ++it;
      continue;
    }
    const ApproachOutcome& outcome = it->outcome();
    outcomes_.push_back(outcome);
    ++(outcome.touched ? ctx.counters.approach_touches : ctx.counters.approach_misses);
    if (outcome.from_shower) shower_.approach_ended(ctx, outcome);
    it = approaches_.erase(it);
  }
}

void ObjectMovers::on_contact(const SkinContact& contact, const RobotModel& robot) {
  for (Approach& a : approaches_)
    if (a.object() == contact.object) a.on_contact(contact, robot);
}

void ObjectMovers::forget_missing(const PhysicsWorld& objects) {
  if (drag_.object() && !objects.object(*drag_.object())) drag_.forget();
}

std::optional<ApproachPhase> ObjectMovers::approach_phase(int id) const {
  for (const Approach& a : approaches_)
    if (a.object() == id) return a.phase();
  return std::nullopt;
}

}  // namespace periskin
