// Where the TRUE body comes from: the joints it is at and what its skin feels.
// The tick (sim/tick.h) commands it and reads it back without knowing which one
// is plugged in:
//
//   BulletBody (sim/bullet_body.h)   the simulated body: kinematic links in a Bullet
//                                    world, objects that collide with it, contacts ->
//                                    tactile values; it is exactly where it is commanded
//   a robot over YARP                encoders -> joints, skin ports -> tactile values;
//                                    no simulated objects (physics() is null)
//   a replayed log                   joints and tactile values as they were recorded
//
// Every tick:  body.command(q, link_poses, motion);  body.advance(dt);
//              then tactile(), contacts(), measured_joints().
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/math.h"
#include "physics/skin_contact.h"
#include "robot/robot_model.h"
#include "skin/skin_model.h"

namespace periskin {

class PhysicsWorld;

// How the body gets to the commanded joints: moving there during the next tick (it
// pushes what it meets), or jumping there at rest (posture presets: a jump must not
// turn into a huge velocity that launches the objects).
enum class BodyMotion { Move, Teleport };

class BodySource {
 public:
  virtual ~BodySource() = default;
  virtual std::string name() const = 0;

  // The joints to reach by the end of the next advance(), with their link poses
  // (world frame, indexed like RobotModel::links()).
  virtual void command(const JointVector& q, std::span<const Iso3> link_poses,
                       BodyMotion motion) = 0;
  // One tick of dt seconds.
  virtual void advance(double dt) = 0;

  // After advance(): the joints the body reports (encoders); none when it is exactly
  // where it was commanded (a kinematic simulation).
  virtual std::optional<JointVector> measured_joints() const { return std::nullopt; }
  // Per skin part (indexed like SkinModel::parts()), num_slots values 0..255 (0 = no
  // pressure, as on the iCub skin ports): the highest value of the last tick.
  virtual const std::vector<std::vector<double>>& tactile() const = 0;
  // The touches of the last tick, sorted by tick, object and link. A source that cannot
  // tell which object touched reports object -1.
  virtual std::span<const SkinContact> contacts() const = 0;
  // After the skin model changed (a part recalibrated).
  virtual void set_skin(const SkinModel& skin) = 0;

  // The objects simulated with this body (they collide with it; the movers carry them;
  // the oracle perception sees them). Null when the body is real: there are no
  // simulated objects then.
  virtual PhysicsWorld* physics() { return nullptr; }
  virtual const PhysicsWorld* physics() const { return nullptr; }
};

}  // namespace periskin
