// Dynamic objects of the physics world: what they are (ObjectSpec), what a step
// changes (ObjectState), and their geometry as primitives so that the renderer draws
// exactly what collides. Nothing here includes Bullet.
//
// [SECTION] Shapes       sphere, cube, toy (a dumbbell)
// [SECTION] Spec         what add_object takes, and its validation
// [SECTION] State        what PhysicsWorld::objects() returns
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/math.h"
#include "core/object_surface.h"
#include "robot/robot_model.h"

namespace periskin {

// ---- [SECTION] Shapes ---------------------------------------------------------------------------
enum class ObjectShape { Sphere, Cube, Toy };

// "sphere", "cube", "toy" (the names scene files and the GUI use).
std::string_view object_shape_name(ObjectShape shape);
std::optional<ObjectShape> object_shape_from_name(std::string_view name);

// One primitive of an object in the object's frame, with BodyShape's conventions
// (local z is the primitive's axis; sizes as BodyShape::size).
struct ObjectPrimitive {
  BodyShape::Kind kind = BodyShape::Kind::Sphere;
  Iso3 local = Iso3::Identity();
  Vec3 size = Vec3::Zero();
};

// The primitives of an object of `size` (see ObjectSpec::size):
//   sphere: one sphere of radius size;
//   cube:   one box of edge size;
//   toy:    a dumbbell along the object's x: two balls of radius 0.4 size centred at
//           x = +-0.6 size, joined by a bar (cylinder) of radius 0.15 size; it spans
//           2 size end to end.
std::vector<ObjectPrimitive> object_primitives(ObjectShape shape, double size);
// Radius of the smallest sphere about the object's origin that holds it.
double object_bounding_radius(ObjectShape shape, double size);
// Radius of the largest sphere about the origin inside it (CCD's swept sphere).
double object_inner_radius(ObjectShape shape, double size);
// Curvature radius of the surface that touches the skin (the contact patch grows with
// it): the ball radius; half the edge for the cube; the end ball's radius for the toy.
double object_curvature_radius(ObjectShape shape, double size);

// The object's surface (the primitives above) oriented by `rotation` (object -> world),
// for perception and the peripersonal space, which know nothing of Bullet.
ObjectSurface object_surface(ObjectShape shape, double size, const Mat3& rotation);
// Distance (m) from `point` (world frame) to the surface of an object of `shape`
// and `size` at `pose`; 0 when the point is inside. Exact for spheres, boxes and
// the toy's bar (a capped cylinder).
double object_surface_distance(ObjectShape shape, double size, const Iso3& pose, const Vec3& point);

// ---- [SECTION] Spec -----------------------------------------------------------------------------
struct ObjectSpec {
  ObjectShape shape = ObjectShape::Sphere;
  // m. Sphere: radius. Cube: edge length. Toy: half its length (its bounding radius).
  double size = 0.03;
  double mass = 0.05;                              // kg
  Vec4f color = Vec4f(0.95f, 0.55f, 0.10f, 1.0f);  // RGBA 0..1, carried for the renderer
  Iso3 pose = Iso3::Identity();                    // world frame
  Vec3 linear_velocity = Vec3::Zero();             // m/s, world frame
  Vec3 angular_velocity = Vec3::Zero();            // rad/s, world frame
  bool gravity = true;                             // false: floats (e.g. an "approach")
  double friction = 0.6;
  double restitution = 0.5;
  // Rolling resistance (m, Bullet's rolling and spinning friction): a ball rolling on the
  // floor slows down and comes to rest (and sleeps) instead of rolling for ever.
  double rolling_friction = 0.002;
};

// Limits of ObjectSpec (and of the velocities and poses given later).
inline constexpr double kMinObjectSize = 0.002;   // m
inline constexpr double kMaxObjectSize = 0.5;     // m
inline constexpr double kMinObjectMass = 1e-3;    // kg
inline constexpr double kMaxObjectMass = 50.0;    // kg
inline constexpr double kMaxObjectSpeed = 200.0;  // m/s
inline constexpr double kMaxObjectSpin = 2000.0;  // rad/s

// Throws Error naming the field ("object.size", "object.pose") when a value is NaN,
// infinite or outside its limits, or when the pose's rotation is not a rotation.
void validate_object_spec(const ObjectSpec& spec);
// The checks of validate_object_spec for one pose / velocity, with `field` in the Error.
void validate_pose(const Iso3& pose, const std::string& field);
void validate_velocity(const Vec3& v, double max_norm, const std::string& field);

// ---- [SECTION] State ----------------------------------------------------------------------------
struct ObjectState {
  int id = -1;
  ObjectShape shape = ObjectShape::Sphere;
  double size = 0;             // as ObjectSpec::size
  double mass = 0;             // kg
  double bounding_radius = 0;  // m, object_bounding_radius
  Vec4f color = Vec4f::Ones();
  Iso3 pose = Iso3::Identity();  // world frame
  Vec3 linear_velocity = Vec3::Zero();
  Vec3 angular_velocity = Vec3::Zero();
  bool gravity = true;                   // its own gravity flag (suspended while carried)
  std::optional<Vec3> carried_velocity;  // set while carried (see PhysicsWorld::carry_object)
  bool sleeping = false;                 // Bullet put it to rest
};

}  // namespace periskin
