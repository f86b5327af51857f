#include "skin/skin_model.h"

#include <algorithm>
#include <string>

#include "core/error.h"

namespace periskin {

// ---- [SECTION] Part ids
// --------------------------------------------------------------------------
std::string_view skin_part_name(SkinPartId id) {
  switch (id) {
    case SkinPartId::LeftHand:
      return "l_hand";
    case SkinPartId::LeftForearm:
      return "l_forearm";
    case SkinPartId::LeftUpperArm:
      return "l_upper_arm";
    case SkinPartId::RightHand:
      return "r_hand";
    case SkinPartId::RightForearm:
      return "r_forearm";
    case SkinPartId::RightUpperArm:
      return "r_upper_arm";
    case SkinPartId::Torso:
      return "torso";
  }
  return "unknown";
}

std::optional<SkinPartId> skin_part_from_name(std::string_view name) {
  for (const SkinPartId id : kAllSkinParts)
    if (skin_part_name(id) == name) return id;
  if (name == "chest") return SkinPartId::Torso;  // the name in the real torso position file
  return std::nullopt;
}

std::string_view skin_part_link(SkinPartId id) {
  // Every part is mounted on the link of its own name, but the torso skin on the chest.
  return id == SkinPartId::Torso ? std::string_view("chest") : skin_part_name(id);
}

int skin_part_slots(SkinPartId id) {
  switch (id) {
    case SkinPartId::LeftHand:
    case SkinPartId::RightHand:
      return 192;
    case SkinPartId::LeftForearm:
    case SkinPartId::RightForearm:
      return 384;
    case SkinPartId::LeftUpperArm:
    case SkinPartId::RightUpperArm:
    case SkinPartId::Torso:
      return 768;
  }
  return 0;
}

// ---- [SECTION] Parts
// -----------------------------------------------------------------------------
const Taxel* SkinPart::taxel_at_slot(int slot) const {
  if (slot < 0 || slot >= static_cast<int>(slot_to_taxel.size())) return nullptr;
  const int i = slot_to_taxel[static_cast<std::size_t>(slot)];
  return i < 0 ? nullptr : &taxels[static_cast<std::size_t>(i)];
}

void SkinPart::reindex() {
  const std::string where = name.empty() ? std::string(skin_part_name(id)) : name;
  if (num_slots <= 0) throw Error(where + ": the part has no slots");
  std::stable_sort(taxels.begin(), taxels.end(),
                   [](const Taxel& a, const Taxel& b) { return a.slot < b.slot; });
  slot_to_taxel.assign(static_cast<std::size_t>(num_slots), -1);
  for (std::size_t i = 0; i < taxels.size(); ++i) {
    const int s = taxels[i].slot;
    if (s < 0 || s >= num_slots)
      throw Error(where + ": taxel slot " + std::to_string(s) + " is outside 0.." +
                  std::to_string(num_slots - 1));
    if (slot_to_taxel[static_cast<std::size_t>(s)] >= 0)
      throw Error(where + ": two taxels share slot " + std::to_string(s));
    slot_to_taxel[static_cast<std::size_t>(s)] = static_cast<int>(i);
  }
  if (taxel2repr.empty()) {
    taxel2repr.assign(static_cast<std::size_t>(num_slots), -1);
    for (const Taxel& t : taxels) taxel2repr[static_cast<std::size_t>(t.slot)] = t.representative;
  }
  if (static_cast<int>(taxel2repr.size()) != num_slots)
    throw Error(where + ": taxel2repr has " + std::to_string(taxel2repr.size()) +
                " entries, expected " + std::to_string(num_slots));
  // A representative counts only when its own slot carries a taxel (the real hand
  // files name fingertip representatives whose rows are all zeros).
  virtual_taxels.clear();
  for (Taxel& t : taxels) {
    const int r = taxel2repr[static_cast<std::size_t>(t.slot)];
    t.representative =
        (r >= 0 && r < num_slots && slot_to_taxel[static_cast<std::size_t>(r)] >= 0) ? r : -1;
    if (t.representative >= 0) virtual_taxels.push_back(t.representative);
  }
  std::sort(virtual_taxels.begin(), virtual_taxels.end());
  virtual_taxels.erase(std::unique(virtual_taxels.begin(), virtual_taxels.end()),
                       virtual_taxels.end());
}

// ---- [SECTION] Model
// -----------------------------------------------------------------------------
const SkinPart* SkinModel::find(SkinPartId id) const {
  for (const SkinPart& p : parts_)
    if (p.id == id) return &p;
  return nullptr;
}

SkinPart* SkinModel::find(SkinPartId id) {
  for (SkinPart& p : parts_)
    if (p.id == id) return &p;
  return nullptr;
}

void SkinModel::replace(SkinPart part) {
  if (SkinPart* existing = find(part.id)) {
    *existing = std::move(part);
    return;
  }
  parts_.push_back(std::move(part));
}

int SkinModel::total_taxels() const {
  int n = 0;
  for (const SkinPart& p : parts_) n += static_cast<int>(p.taxels.size());
  return n;
}

}  // namespace periskin
