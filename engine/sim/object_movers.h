// The ways a user moves objects: throw, approach, shower, drag. Each
// is a small state machine the World ticks; the physics does the rest.
//
// [SECTION] Object kinds   shape, size, mass, colour of what is moved
// [SECTION] Requests       what the GUI, a scene or a test asks for
// [SECTION] Status         what the GUI shows
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/math.h"
#include "physics/physics_object.h"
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

// Phase of one approach.
enum class ApproachPhase { Approaching, Pressing, Withdrawing };
std::string_view to_string(ApproachPhase p);

// The launch velocity of a throw (see ThrowRequest) under gravity g.
Vec3 throw_velocity(const Vec3& from, const Vec3& target, double speed, const Vec3& gravity);

}  // namespace periskin
