// PhysicsParams: everything the Bullet world is built with (part of the Model: it does
// not change while the simulation runs).
//
// [SECTION] World        gravity, floor, object cap, solver
// [SECTION] Materials    friction and restitution of the body and the floor
// [SECTION] Touch        contact patch and pressure scale (see physics/contact_patch.h)
// [SECTION] Validation   every field checked, errors name the field
#pragma once

#include "core/math.h"

namespace periskin {

struct PhysicsParams {
  // ---- [SECTION] World --------------------------------------------------------------------------
  Vec3 gravity = Vec3(0, 0, -9.81);  // m/s^2, world frame (z up)
  bool floor = true;                 // a static plane at z = -robot.root_height() (the soles)
  int max_objects = 64;              // add_object refuses past this (the GUI shows the refusal)
  int solver_iterations = 10;        // Bullet's sequential-impulse iterations per tick
  bool ccd = true;                   // continuous collision detection for fast objects
  // Objects farther than this from the root are removed at the end of a step (they fell
  // off the world or were thrown away); PhysicsWorld::removed_objects() lists them.
  double world_radius = 20.0;  // m
  // Collision margin of boxes, cylinders and hulls (Bullet needs one; it is kept inside
  // the nominal surface so that the collision shape matches the skin cover).
  double collision_margin = 0.001;  // m

  // ---- [SECTION] Materials ----------------------------------------------------------------------
  // Bullet combines friction and restitution of two bodies by multiplying them.
  double body_friction = 0.8, body_restitution = 0.5;
  double floor_friction = 0.8, floor_restitution = 0.5;

  // ---- [SECTION] Touch --------------------------------------------------------------------------
  // Contact patch radius a = clamp(sqrt(2 R (skin_compliance + penetration)), min, max)
  // with R the object's curvature radius at the contact (Hertz: a ball of radius R pressed
  // a depth d into a soft layer touches a disc of radius sqrt(2 R d)). The iCub skin's soft
  // layer is about 3 mm; 1 cm is the smallest patch that covers 3 taxels at the 6.4 mm pitch
  // anywhere on a triangle, 3 cm is one triangle module.
  double skin_compliance = 0.003;   // m
  double min_patch_radius = 0.010;  // m
  double max_patch_radius = 0.030;  // m
  // The contact force (normal impulse of one tick / 1 ms) that reads 255 at the patch
  // centre; the value falls off across the patch like a Hertz pressure profile.
  double full_scale_force = 4.0;  // N

  // ---- [SECTION] Validation ---------------------------------------------------------------------
  // Throws Error naming the field ("physics.max_objects") when a value is NaN, infinite
  // or outside its range.
  void validate() const;
};

}  // namespace periskin
