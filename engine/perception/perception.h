// Perception: what the robot believes it sees of the objects around it.
//
// The simulation hands the true object states to a Perception every tick (none when
// the body is a real robot: there are no simulated objects then); the perception
// decides when it has a new estimate (camera rate) and what it is: ground truth
// through an error model (the oracle), the stereo pipeline on the eye images, or the
// robot's own visual events. Everything downstream (peripersonal space, learning,
// control, gaze) reads only perceived objects, never the truth.
//
// A perception that looks through the robot's eyes says when it needs the next pair
// of eye images (images_due); the host that owns GL renders them from the true eye
// poses at exactly that simulated time and the World hands them back (take_images)
// with what the robot BELIEVES of the cameras that took them: the perception
// triangulates with the believed eye poses, as the robot can know no others.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/camera_intrinsics.h"
#include "core/image.h"
#include "core/math.h"
#include "core/object_surface.h"
#include "core/rng.h"

namespace periskin {

// An object as the simulation knows it (true state, world frame).
struct TrueObject {
  TrueObject() = default;
  TrueObject(int id_, const Vec3& position_, const Vec3& velocity_, double radius_,
             const ObjectSurface& surface_ = {})
      : id(id_), position(position_), velocity(velocity_), radius(radius_), surface(surface_) {}

  int id = 0;
  Vec3 position = Vec3::Zero();  // centre, m
  Vec3 velocity = Vec3::Zero();  // m/s
  double radius = 0;             // m, bounding sphere
  ObjectSurface surface;         // its real surface (Kind::Point when not given)
};

// An object as perception reports it (believed, world frame).
struct TrackedObject {
  int id = 0;
  Vec3 position = Vec3::Zero();
  Vec3 velocity = Vec3::Zero();
  double radius = -1;  // m; negative when perception does not know it
  double stamp = 0;    // s, time of the measurement
  // Its surface when perception knows the shape (D is then measured to it).
  ObjectSurface surface;
};

// A pair of eye images rendered at `stamp` (from the TRUE eye poses) with the
// robot's BELIEVED eye poses (camera frames in the root frame: x right, y down,
// z ahead) and the intrinsics it believes the cameras have.
struct EyeImages {
  double stamp = 0;
  const Image* left = nullptr;
  const Image* right = nullptr;
  Iso3 believed_left = Iso3::Identity(), believed_right = Iso3::Identity();
  CameraIntrinsics left_intrinsics, right_intrinsics;
};

class Perception {
 public:
  virtual ~Perception() = default;
  // Called every tick with the true objects; updates objects() at the perception's own rate.
  virtual void update(double time, std::span<const TrueObject> truth, Rng& rng) = 0;
  // The latest estimate of every visible object.
  virtual const std::vector<TrackedObject>& objects() const = 0;
  virtual std::string name() const = 0;
  // True when objects() carry the simulation's own object ids (the oracle); the others
  // number their own tracks, and a touch is paired with what they see by place.
  virtual bool knows_object_ids() const { return false; }

  // The simulated time of the next pair of eye images it needs; none when it does not
  // look (the oracle).
  virtual std::optional<double> images_due() const { return std::nullopt; }
  // The pair that was due (a late or early one is used all the same); ignored by a
  // perception that does not look.
  virtual void take_images(const EyeImages& /*images*/) {}
};

}  // namespace periskin
