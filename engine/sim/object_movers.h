// The ways a user moves the simulated objects: throw, approach, shower, drag. An
// approach, a shower and a drag are each a small state machine; ObjectMovers holds
// them, is the one entry point for every user action on the objects, and is ticked
// once per tick before the physics (sim/tick.h). The physics does the rest. With a
// real robot there are no simulated objects and nothing to move.
//
// [SECTION] Object kinds   shape, size, mass, colour of what is moved
// [SECTION] Requests       what the GUI, a scene or a test asks for
// [SECTION] Status         what the GUI shows
// [SECTION] Context        what the movers act on and read at one tick
// [SECTION] Approach       one approach: approaching -> pressing -> withdrawing
// [SECTION] Shower         a stream of approaches at one part
// [SECTION] Drag           an object on a spring toward the pointer
// [SECTION] Movers         all of them, and the user's entry points
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "core/math.h"
#include "core/rng.h"
#include "physics/physics_object.h"
#include "physics/physics_world.h"
#include "robot/robot_model.h"
#include "sim/skin_pps.h"
#include "sim/world_events.h"
#include "skin/skin_model.h"

namespace periskin {

// ---- [SECTION] Object kinds --------------------------------------------------------------------
struct ObjectKind {
  ObjectShape shape = ObjectShape::Sphere;
  double size = 0.03;  // m: sphere radius, cube edge, toy half-length (physics_object.h)
  double mass = 0.05;  // kg
  Vec4f color = Vec4f(0.95f, 0.55f, 0.10f, 1.0f);
};

// ---- [SECTION] Requests ------------------------------------------------------------------------
// A throw from `from` that reaches `target` at `speed` (m/s), gravity included:
// the launch velocity is aimed so the ballistic arc passes through the target.
struct ThrowRequest {
  ObjectKind object;
  Vec3 from = Vec3::Zero();
  Vec3 target = Vec3::Zero();
  double speed = 2.0;
};

// The experimenter's approach (paper II-B): an object carried without gravity
// toward a taxel at a constant speed, landing with a Gaussian spread about it;
// it touches the skin (and stays pressed for `hold` s) or passes by, then it is
// withdrawn and removed.
struct ApproachRequest {
  ObjectKind object{ObjectShape::Sphere, 0.02, 0.05, Vec4f(0.20f, 0.55f, 0.95f, 1.0f)};
  SkinPartId part = SkinPartId::LeftForearm;
  std::optional<int> slot;  // target taxel; default: a random one of `slots`
  std::vector<int> slots;   // candidate targets; empty: every virtual taxel of the part
  double speed_min = 0.05;  // m/s, speed uniform in [min, max]
  double speed_max = 0.15;
  double landing_sigma = 0.05;       // m, Gaussian spread of the landing point (tangent plane)
  double start_distance_min = 0.22;  // m from the skin along its normal, uniform in [min, max]
  double start_distance_max = 0.30;
  double start_spread = 0.08;       // m, uniform lateral spread of the start point
  double hold = 0.3;                // s pressed on the skin before the withdrawal
  double withdraw_speed = 0.3;      // m/s
  double withdraw_distance = 0.25;  // m, then the object is removed
  double overshoot = 0.05;          // m past the landing point without a touch: a miss
};

// A stream of approaches at one part, one after the other, for fast learning.
struct ShowerRequest {
  ApproachRequest approach;
  int count = 100;
  double gap = 0.2;  // s between the end of one approach and the start of the next
};

// ---- [SECTION] Status --------------------------------------------------------------------------
struct ShowerStatus {
  bool active = false;
  SkinPartId part = SkinPartId::LeftForearm;
  int count = 0;    // requested
  int started = 0;  // approaches started so far
  int touched = 0;  // that pressed taxels (of any part)
  int missed = 0;   // that passed by, or hit the body where it has no skin
};

// How one approach ended (World::approach_outcomes()).
struct ApproachOutcome {
  int object = -1;
  SkinPartId part = SkinPartId::LeftForearm;
  int slot = 0;                            // the target taxel
  double start = 0, end = 0;               // s
  bool touched = false;                    // it pressed taxels (of any part)
  bool bumped = false;                     // it hit the body where there is no skin
  std::optional<SkinPartId> touched_part;  // the first part it pressed
  std::string bumped_link;                 // the first link it hit off the skin
  double min_distance = 0;  // m, closest the object's surface came to the target part's taxels
  bool from_shower = false;
};

// How a set of approaches ended, counted: those that pressed the skin, those that hit the
// body where it has no skin (an approach can do both), those that did neither, and the
// smallest distance the last kept (infinity when none).
struct ApproachTally {
  int approaches = 0;
  int touched = 0;
  int bumped = 0;
  int no_contact = 0;
  double closest = std::numeric_limits<double>::infinity();  // m
};
ApproachTally tally(std::span<const ApproachOutcome> outcomes);

// Phase of one approach.
enum class ApproachPhase { Approaching, Pressing, Withdrawing };
std::string_view to_string(ApproachPhase p);

// The launch velocity of a throw (see ThrowRequest) under gravity g.
Vec3 throw_velocity(const Vec3& from, const Vec3& target, double speed, const Vec3& gravity);

// ---- [SECTION] Context -------------------------------------------------------------------------
// The simulated objects and what the movers read of the world; built by the tick (and by
// the World for a user action) for one moment.
struct MoverContext {
  PhysicsWorld& objects;
  const RobotModel& robot;
  const SkinModel& skin;
  std::span<const int> part_links;   // per skin part: its link
  std::span<const Iso3> link_poses;  // the TRUE body
  // The candidate targets of an approach that names none: its part's virtual taxels.
  const SkinPps& pps;
  double time = 0;
  std::uint64_t ticks = 0;  // ticks done so far
  Rng& rng;
  EventLog& log;
  WorldCounters& counters;

  std::optional<std::size_t> part_index(SkinPartId id) const;
  const Iso3& part_pose(std::size_t part) const;  // true
};

// Adds an object; a refusal (the object cap) is counted and logged.
AddObjectResult add_object(MoverContext& ctx, const ObjectSpec& spec);

// ---- [SECTION] Approach ------------------------------------------------------------------------
class Approach {
 public:
  // Plans an approach of `request` at its target (the true pose of the taxel at
  // `target.slot`): the landing point spread about the taxel, the start above it, the
  // speed. The target is the request's slot, else one of its candidates (or of the part's
  // virtual taxels) drawn at random. Throws Error naming the field ("approach.speed",
  // ...) for a bad request.
  static Approach plan(MoverContext& ctx, const ApproachRequest& request);

  // The object it carries (at the start, gravity off) and the velocity it carries it at.
  ObjectSpec object_spec() const;
  Vec3 velocity() const { return direction_ * speed_; }
  void attach(int object) { object_ = object; }

  // A touch by its object, on the skin (pressed taxels) or off it (a bump).
  void on_contact(const SkinContact& contact, const RobotModel& robot);
  // One tick at ctx.time: the phase changes, the closest distance every 5 ticks. True
  // when it has ended: its object withdrawn and removed, or gone.
  bool tick(MoverContext& ctx);

  int object() const { return object_; }
  ApproachPhase phase() const { return phase_; }
  const ApproachOutcome& outcome() const { return outcome_; }
  void set_from_shower() { outcome_.from_shower = true; }

 private:
  void measure(const MoverContext& ctx, const ObjectState& o);
  void withdraw(MoverContext& ctx);
  int object_ = -1;
  ApproachRequest request_;
  Vec3 start_ = Vec3::Zero(), landing_ = Vec3::Zero(), direction_ = Vec3::UnitX();
  double speed_ = 0.1;
  double path_ = 0;  // distance start -> landing
  ApproachPhase phase_ = ApproachPhase::Approaching;
  double phase_start_ = 0;
  ApproachOutcome outcome_;  // filled in as it goes
};

// ---- [SECTION] Shower --------------------------------------------------------------------------
class Shower {
 public:
  // A shower that starts at `start` (s) unless another one runs then (it waits).
  void schedule(double start, const ShowerRequest& request);
  // Throws Error ("shower.count", "shower.part") for a bad request; replaces one under way.
  void start(MoverContext& ctx, const ShowerRequest& request);
  void stop(MoverContext& ctx);  // the approach under way finishes; no new one starts
  // Starts the scheduled showers that are due, then tells whether a new approach is due
  // (none of its approaches in flight, the gap elapsed, some left).
  bool approach_due(MoverContext& ctx, bool in_flight);
  // After an approach was started for it (`added`: an object could be made).
  void approach_started(const MoverContext& ctx, bool added);
  // After one of its approaches ended.
  void approach_ended(MoverContext& ctx, const ApproachOutcome& outcome);

  const ShowerStatus& status() const { return status_; }
  const ApproachRequest& approach() const { return request_->approach; }
  // True while one runs or a scheduled one has yet to start.
  bool pending() const { return status_.active || !scheduled_.empty(); }

 private:
  std::optional<ShowerRequest> request_;
  ShowerStatus status_;
  double next_start_ = 0;
  std::vector<std::pair<double, ShowerRequest>> scheduled_;  // by start time
};

// ---- [SECTION] Drag ----------------------------------------------------------------------------
// The object follows `target` (a spring on its velocity, gravity off) until released,
// when it keeps its velocity (so it can be flung).
class Drag {
 public:
  // False (nothing changes) for an unknown object or a non-finite target.
  bool grab(PhysicsWorld& objects, int id, const Vec3& target);
  void release(PhysicsWorld& objects);
  void forget() { id_.reset(); }  // its object is gone
  void tick(PhysicsWorld& objects);
  std::optional<int> object() const { return id_; }

 private:
  std::optional<int> id_;
  Vec3 target_ = Vec3::Zero();
};

// ---- [SECTION] Movers --------------------------------------------------------------------------
class ObjectMovers {
 public:
  // The user's actions on the objects (with the World's add_object, the only ones).
  AddObjectResult throw_object(MoverContext& ctx, const ThrowRequest& request);
  AddObjectResult start_approach(MoverContext& ctx, const ApproachRequest& request);
  void schedule_shower(double start, const ShowerRequest& request) {
    shower_.schedule(start, request);
  }
  void start_shower(MoverContext& ctx, const ShowerRequest& request) { shower_.start(ctx, request); }
  void stop_shower(MoverContext& ctx) { shower_.stop(ctx); }
  // A dragged object is no longer part of an approach.
  bool drag_object(MoverContext& ctx, int id, const Vec3& target);
  void release_drag(MoverContext& ctx) { drag_.release(ctx.objects); }
  bool remove_object(MoverContext& ctx, int id);
  void clear_objects(MoverContext& ctx);  // also ends approaches and the shower

  // One tick, before the physics: the shower, the drag, every approach.
  void tick(MoverContext& ctx);
  // After the physics: what touched what, and the drag of an object that is gone.
  void on_contact(const SkinContact& contact, const RobotModel& robot);
  void forget_missing(const PhysicsWorld& objects);

  const ShowerStatus& shower() const { return shower_.status(); }
  bool showers_pending() const { return shower_.pending(); }
  std::optional<int> dragged_object() const { return drag_.object(); }
  std::optional<ApproachPhase> approach_phase(int id) const;
  // Every approach that has ended, in order.
  const std::vector<ApproachOutcome>& outcomes() const { return outcomes_; }

 private:
  void forget_approach(int id);
  std::vector<Approach> approaches_;
  std::vector<ApproachOutcome> outcomes_;
  Shower shower_;
  Drag drag_;
};

}  // namespace periskin
