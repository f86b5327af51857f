// Perception: what the robot believes it sees of the objects around it.
//
// The simulation hands the true object states to a Perception every tick; the
// perception decides when it has a new estimate (camera rate) and what it is
// (ground truth plus an error model here; the OpenCV stereo pipeline on the
// rendered eye images later). Everything downstream (peripersonal space,
// learning, control) reads only perceived objects, never the truth.
#pragma once

#include <span>
#include <string>
#include <vector>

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

class Perception {
 public:
  virtual ~Perception() = default;
  // Called every tick with the true objects; updates objects() at the perception's own rate.
  virtual void update(double time, std::span<const TrueObject> truth, Rng& rng) = 0;
  // The latest estimate of every visible object.
  virtual const std::vector<TrackedObject>& objects() const = 0;
  virtual std::string name() const = 0;
};

}  // namespace periskin
