// From a Bullet contact to taxel values: which taxels of a skin part a contact
// presses, and how hard (the iCub port scale, 0..255). No Bullet here: the physics
// world hands over the touching points in the link frame.
//
// The model (parameters in PhysicsParams, [SECTION] Touch):
// - patch radius a = clamp(sqrt(2 R (skin_compliance + penetration)), min, max), R the
//   object's curvature radius: a ball of 3 cm gives a = 1.3 cm; the 1 cm minimum (a
//   small or sharp object) already holds 8-11 taxels of a palm or forearm, so a touch
//   inside a skin patch activates well over the 3 taxels a real iCub contact needs
//   (fewer only at the border of the skin);
// - a taxel is touched when it lies within a of a touching point and faces it (its
//   normal has a positive dot product with the contact normal, so the far side of a
//   fingertip is not pressed through the finger);
// - centre value p0 = 255 * F / full_scale_force (at most 255), F the contact's normal
//   force over the tick; a taxel at distance r from the nearest touching point reads
//   round(p0 sqrt(1 - (r/a)^2)) (a Hertz profile), at least 1: a touched taxel always
//   reads, an untouched one reads 0.
#pragma once

#include <span>
#include <vector>

#include "core/math.h"
#include "physics/physics_params.h"
#include "skin/skin_model.h"

namespace periskin {

// A touching point of a contact, in the frame of the touched link.
struct PatchPoint {
  Vec3 position = Vec3::Zero();  // on the body surface
  Vec3 normal = Vec3::UnitZ();   // unit, out of the body
};

double contact_patch_radius(const PhysicsParams& params, double curvature_radius,
                            double penetration);
double patch_centre_pressure(const PhysicsParams& params, double force);
// The value of a taxel at distance r from the nearest touching point of a patch of
// radius a whose centre reads `centre`: 0 when r > a, else in [1, 255].
double taxel_pressure(double centre, double r, double a);

struct TaxelPress {
  int slot = 0;
  double pressure = 0;  // 1..255
};

// The pressure taxels of one skin part, in its link frame, ready for patch queries.
class PartTaxels {
 public:
  explicit PartTaxels(const SkinPart& part);

  SkinPartId id() const { return id_; }
  int num_slots() const { return num_slots_; }
  std::size_t size() const { return slots_.size(); }

  // Appends the taxels touched by a patch of `radius` around `points` (see the model
  // above), in ascending slot order, each once with its highest value.
  void press(std::span<const PatchPoint> points, double radius, double centre_pressure,
             std::vector<TaxelPress>& out) const;

 private:
  SkinPartId id_;
  int num_slots_ = 0;
  std::vector<Vec3> positions_;
  std::vector<Vec3> normals_;
  std::vector<int> slots_;      // ascending (SkinPart::taxels is in slot order)
  Vec3 centre_ = Vec3::Zero();  // bounding sphere of the taxels, for a quick reject
  double radius_ = 0;
};

}  // namespace periskin
