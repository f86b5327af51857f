// PhysicsWorld: the Bullet world of the TRUE body. Every link of the robot that has
// body shapes is a kinematic body that follows the link poses it is given; objects
// (sphere, cube, toy) are dynamic; contacts between objects and the body are read in
// Bullet's internal tick callback and mapped to the taxels of the skin part(s) on the
// touched link (physics/contact_patch.h), with iCub port values 0..255.
//
// [SECTION] Construction  robot bodies, floor, taxel maps
// [SECTION] Robot         link poses in, kinematic velocities derived by Bullet
// [SECTION] Objects       add (with the cap), remove, carry, states
// [SECTION] Time          fixed 1 ms ticks, deterministic
//
// The sim calls it once per tick (1 ms):
//
//   physics.set_robot_pose(world.link_poses());   // the true body after the joint update
//   physics.step(PhysicsWorld::kTimeStep);
//   for (std::size_t p = 0; p < skin.parts().size(); ++p)
//     skin_state[p].pressure = physics.pressures()[p];  // num_slots values, 0..255
//   for (const SkinContact& c : physics.contacts()) { /* c.object touched c.part at c.slots */ }
//
// Bullet stays behind a pimpl: nothing outside engine/physics includes it. The world
// keeps no reference to the RobotModel or SkinModel it was built from.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/math.h"
#include "physics/physics_object.h"
#include "physics/physics_params.h"
#include "physics/skin_contact.h"
#include "robot/robot_model.h"
#include "skin/skin_model.h"

namespace periskin {

// The answer of add_object: an id, or the reason for a refusal (shown by the GUI).
struct AddObjectResult {
  int id = -1;          // >= 0 when the object was added
  std::string refusal;  // empty when added
  bool added() const { return id >= 0; }
};

class PhysicsWorld {
 public:
  static constexpr double kTimeStep = 0.001;  // s, Bullet's fixed internal tick

  // ---- [SECTION] Construction ------------------------------------------------------------------
  // One kinematic body per link with shapes (a compound of its shapes when it has
  // several), a floor plane at z = -robot.root_height() when params.floor, and the taxel
  // maps of `skin`. The robot starts at `link_poses` (robot.link_poses(robot.home())
  // when empty). Throws Error for invalid params (physics.<field>) or poses.
  PhysicsWorld(const RobotModel& robot, const SkinModel& skin, const PhysicsParams& params = {},
               std::span<const Iso3> link_poses = {});
  ~PhysicsWorld();
  PhysicsWorld(PhysicsWorld&&) noexcept;
  PhysicsWorld& operator=(PhysicsWorld&&) noexcept;
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  const PhysicsParams& params() const;
  // Swaps the taxel maps (e.g. after World::replace_skin_part); the bodies stay.
  void set_skin(const SkinModel& skin);
  double floor_z() const;  // m, world frame (-root_height)

  // ---- [SECTION] Robot -------------------------------------------------------------------------
  // The link poses (indexed like RobotModel::links(), world frame) to reach at the end of
  // the next step(). Over a step of n ticks the bodies move along the straight path
  // (translation lerp, rotation slerp), so Bullet derives their velocities and pushes
  // objects as a moving arm would. Throws Error ("link_poses[i] (name)") for a wrong
  // count, NaN/Inf or a non-rotation; the world is left untouched.
  void set_robot_pose(std::span<const Iso3> link_poses);
  // Teleports the body (zero velocity: nothing is pushed). Same checks.
  void place_robot(std::span<const Iso3> link_poses);
  // The poses the bodies are at now (after the last step or placement).
  const std::vector<Iso3>& robot_pose() const;
  int num_robot_bodies() const;

  // ---- [SECTION] Objects -----------------------------------------------------------------------
  // Adds a dynamic object. Throws Error naming the field for bad values (NaN, absurd
  // size or mass, see physics_object.h); refuses (no throw) when params.max_objects
  // objects exist already.
  AddObjectResult add_object(const ObjectSpec& spec);
  bool remove_object(int id);  // false when there is no such object
  void clear_objects();
  int num_objects() const;
  // States in ascending id order (ids are never reused).
  std::vector<ObjectState> objects() const;
  // The same into a caller-owned vector (cleared first; no allocation once it has grown:
  // for per-tick loops).
  void objects(std::vector<ObjectState>& out) const;
  std::optional<ObjectState> object(int id) const;

  // These return false (and change nothing) for an unknown id, and throw Error for
  // NaN/Inf or absurd values.
  bool set_object_pose(int id, const Iso3& pose);  // teleport; velocities are kept
  bool set_object_velocity(int id, const Vec3& linear, const Vec3& angular = Vec3::Zero());
  bool set_object_gravity(int id, bool on);
  // "Carried" (the paper's approach): gravity off, and before every tick the linear
  // velocity is set to `velocity` and the spin to zero; the object still collides, so
  // it presses on the skin until it is released or withdrawn.
  bool carry_object(int id, const Vec3& velocity);
  // Back to free motion with its own gravity flag; it keeps its current velocity.
  bool release_object(int id);

  // ---- [SECTION] Time --------------------------------------------------------------------------
  // Advances by dt, a positive whole number of ticks (1 ms, at most 10 s), each tick
  // btDiscreteDynamicsWorld::stepSimulation(kTimeStep, 1, kTimeStep). Same inputs give
  // bit-identical states. Throws Error ("physics.dt") otherwise.
  void step(double dt = kTimeStep);
  std::uint64_t ticks() const;
  double time() const;  // ticks() * kTimeStep

  // Of the last step() (all of its ticks): the contacts between objects and the body,
  // sorted by tick, object and link, and the value of every slot of every skin part
  // (indexed like SkinModel::parts(), num_slots each, 0..255: the highest value over
  // the step's ticks).
  const std::vector<SkinContact>& contacts() const;
  const std::vector<std::vector<double>>& pressures() const;
  // Objects removed by the last step because they left params.world_radius (or, should
  // Bullet ever blow up, because their state stopped being finite).
  const std::vector<int>& removed_objects() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace periskin
