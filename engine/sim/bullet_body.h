// The simulated body: a BodySource on a PhysicsWorld (Bullet). Its links are
// kinematic bodies that follow the commanded link poses; the objects of the scene are
// dynamic bodies in the same world, so they collide with it and press its skin.
#pragma once

#include <memory>

#include "physics/physics_params.h"
#include "physics/physics_world.h"
#include "sim/body_source.h"

namespace periskin {

class BulletBody final : public BodySource {
 public:
  // The robot starts at `link_poses`. Throws Error for invalid params (physics.<field>).
  BulletBody(const RobotModel& robot, const SkinModel& skin, const PhysicsParams& params,
             std::span<const Iso3> link_poses);

  std::string name() const override { return "simulated (Bullet)"; }
  void command(const JointVector& q, std::span<const Iso3> link_poses,
               BodyMotion motion) override;
  void advance(double dt) override;
  const std::vector<std::vector<double>>& tactile() const override;
  std::span<const SkinContact> contacts() const override;
  void set_skin(const SkinModel& skin) override;
  PhysicsWorld* physics() override { return &physics_; }
  const PhysicsWorld* physics() const override { return &physics_; }

 private:
  PhysicsWorld physics_;
};

}  // namespace periskin
