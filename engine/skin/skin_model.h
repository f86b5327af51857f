// Skin parts, taxels, triangle modules and virtual taxels (a Model: it never
// changes while the simulation runs; calibration is swapped between runs).
//
// Every part follows the iCub port-vector indexing: a part streams `num_slots`
// values; slots come in triangular modules of 12, slot 3 of a module is its
// centre and slots 6 and 10 are thermal pads. Positions and normals are in the
// frame of the link the part is mounted on (RobotModel::links()).
//
// [SECTION] Part ids      the skinManager enum and the iCub part names
// [SECTION] Taxels        one pressure-sensitive taxel
// [SECTION] Parts         a skin part with its slot mapping and virtual taxels
// [SECTION] Model         all parts of the robot
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/math.h"

namespace periskin {

class RobotModel;

// ---- [SECTION] Part ids -------------------------------------------------------------------------
// Values are the skinManager `skinPart` enum of skin_events:o.
// clang-format off
enum class SkinPartId : int {
  LeftHand = 1, LeftForearm = 2, LeftUpperArm = 3,
  RightHand = 4, RightForearm = 5, RightUpperArm = 6, Torso = 7
};
inline constexpr SkinPartId kAllSkinParts[] = {
    SkinPartId::LeftHand,  SkinPartId::LeftForearm,  SkinPartId::LeftUpperArm, SkinPartId::RightHand,
    SkinPartId::RightForearm, SkinPartId::RightUpperArm, SkinPartId::Torso};
// clang-format on

// "l_hand", "l_forearm", "l_upper_arm", "r_hand", "r_forearm", "r_upper_arm", "torso".
std::string_view skin_part_name(SkinPartId id);
// The inverse of skin_part_name; also accepts "chest" for the torso (the name the
// real torso position file carries).
std::optional<SkinPartId> skin_part_from_name(std::string_view name);
// Name of the link the part is mounted on: "l_hand", "l_forearm", "l_upper_arm", ..., "chest".
std::string_view skin_part_link(SkinPartId id);
// Port-vector size: hand 192, forearm 384, upper arm 768, torso 768.
int skin_part_slots(SkinPartId id);

// ---- [SECTION] Taxels ---------------------------------------------------------------------------
struct Taxel {
  int slot = 0;             // index in the part's port vector
  Vec3 position;            // link frame, m
  Vec3 normal;              // link frame, unit, pointing out of the body
  int representative = -1;  // slot of its virtual taxel (taxel2Repr), -1 when none
};

// ---- [SECTION] Parts ----------------------------------------------------------------------------
struct SkinPart {
  SkinPartId id = SkinPartId::LeftForearm;
  std::string name;  // skin_part_name(id)
  std::string link;  // skin_part_link(id)
  int num_slots = 0;
  std::vector<Taxel> taxels;        // pressure taxels only, in slot order
  std::vector<int> taxel2repr;      // per slot, as in the position files: repr slot, -1, -2
  std::vector<int> slot_to_taxel;   // per slot: index into taxels, -1 when absent/thermal
  std::vector<int> virtual_taxels;  // slots of the representative taxels, ascending
  std::string source;               // "procedural" or the position file it was read from

  // The taxel at `slot`, or nullptr when the slot is absent or thermal.
  const Taxel* taxel_at_slot(int slot) const;
  // Triangle module of a slot (slot / 12).
  static int triangle_of(int slot) { return slot / 12; }
  // Rebuilds slot_to_taxel from taxels (call after editing taxels): sorts taxels by
  // slot, fills taxel2repr from the taxels' representatives when it is empty, sets
  // each taxel's representative from taxel2repr (-1 when that representative slot
  // carries no taxel) and rebuilds virtual_taxels (the representatives that are
  // taxels). Throws Error on a slot outside 0..num_slots-1, two taxels on one slot,
  // or a taxel2repr of the wrong size.
  void reindex();
};

// ---- [SECTION] Model ----------------------------------------------------------------------------
class SkinModel {
 public:
  std::vector<SkinPart>& parts() { return parts_; }
  const std::vector<SkinPart>& parts() const { return parts_; }
  const SkinPart* find(SkinPartId id) const;
  SkinPart* find(SkinPartId id);
  // Replaces (or adds) the part with the same id, e.g. with a real robot's calibration.
  void replace(SkinPart part);
  int total_taxels() const;

 private:
  std::vector<SkinPart> parts_;
};

}  // namespace periskin
