#include "pps/part_representation.h"

#include <algorithm>
#include <set>

#include "core/error.h"

namespace periskin {

namespace {
constexpr int kMaxId = 1 << 20;
}

PartRepresentation::PartRepresentation(std::string name, const PpsParams& params,
                                       std::vector<int> mapping, std::vector<int> ids)
    : name_(std::move(name)), params_(params), mapping_(std::move(mapping)), ids_(std::move(ids)) {
  if (name_.empty()) throw Error("a skin part needs a name", {"", 0, 0, "part.name"});
  params_.validate();
  int max_id = -1;
  for (int id : ids_) {
    if (id < 0 || id >= kMaxId)
      throw Error("virtual taxel id " + std::to_string(id) + " is out of [0, 2^20)",
                  {"", 0, 0, name_ + ".ids"});
    max_id = std::max(max_id, id);
  }
  index_.assign(max_id + 1, -1);
  for (int i = 0; i < static_cast<int>(ids_.size()); ++i) {
    if (index_[ids_[i]] >= 0)
      throw Error("virtual taxel id " + std::to_string(ids_[i]) + " appears twice",
                  {"", 0, 0, name_ + ".ids"});
    index_[ids_[i]] = i;
  }
  const Representation prototype(params_);  // copies share its kernel tables
  reps_.assign(ids_.size(), prototype);
}

PartRepresentation PartRepresentation::from_mapping(std::string name, const PpsParams& params,
                                                    std::vector<int> mapping) {
  std::set<int> distinct;
  for (int v : mapping)
    if (v >= 0) distinct.insert(v);
  return PartRepresentation(std::move(name), params, std::move(mapping),
                            std::vector<int>(distinct.begin(), distinct.end()));
}

Representation& PartRepresentation::by_id(int id) {
  const int i = index_of(id);
  if (i < 0)
    throw Error("virtual taxel " + std::to_string(id) + " has no representation in part " + name_);
  return reps_[i];
}

const Representation& PartRepresentation::by_id(int id) const {
  return const_cast<PartRepresentation*>(this)->by_id(id);
}

int PartRepresentation::representation_of_slot(int slot) const {
  if (slot < 0 || slot >= slot_count()) return -1;
  return index_of(mapping_[slot]);
}

std::vector<int> PartRepresentation::touched_virtual_ids(std::span<const int> slots) const {
  std::vector<int> out;
  for (int s : slots) {
    const int i = representation_of_slot(s);
    if (i >= 0 && std::find(out.begin(), out.end(), ids_[i]) == out.end()) out.push_back(ids_[i]);
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<int> PartRepresentation::touched_module_ids(std::span<const int> slots) const {
  std::vector<int> out;
  for (int s : slots) {
    if (s < 0 || s >= slot_count()) continue;
    const int id = mapping_[static_cast<std::size_t>(s)];
    if (id >= 0 && std::find(out.begin(), out.end(), id) == out.end()) out.push_back(id);
  }
  std::sort(out.begin(), out.end());
  return out;
}

bool PartRepresentation::maps_to(int id) const {
  return id >= 0 && std::find(mapping_.begin(), mapping_.end(), id) != mapping_.end();
}

void PartRepresentation::spread_to_slots(std::span<const float> per_representation,
                                         std::span<float> per_slot) const {
  for (std::size_t s = 0; s < per_slot.size(); ++s) {
    const int i = representation_of_slot(static_cast<int>(s));
    per_slot[s] =
        i >= 0 && i < static_cast<int>(per_representation.size()) ? per_representation[i] : 0.0f;
  }
}

std::uint64_t PartRepresentation::total_samples() const {
  std::uint64_t s = 0;
  for (const auto& r : reps_) s += r.total_samples();
  return s;
}

void PartRepresentation::clear_counts() {
  for (auto& r : reps_) r.clear();
}

PartRepresentation PartRepresentation::with_slot_count(int slots) const {
  if (slots < slot_count())
    throw Error("cannot shrink part " + name_ + " from " + std::to_string(slot_count()) + " to " +
                    std::to_string(slots) + " slots",
                {"", 0, 0, name_ + ".slots"});
  PartRepresentation r = *this;
  r.mapping_.resize(static_cast<std::size_t>(slots), -1);
  return r;
}

PartRepresentation PartRepresentation::without_ids(const std::vector<int>& ids) const {
  const auto dropped = [&](int id) { return std::find(ids.begin(), ids.end(), id) != ids.end(); };
  std::vector<int> mapping = mapping_;
  for (int& m : mapping)
    if (dropped(m)) m = -1;
  std::vector<int> kept;
  for (int id : ids_)
    if (!dropped(id)) kept.push_back(id);
  PartRepresentation r(name_, params_, std::move(mapping), kept);
  r.origin_ = origin_;
  for (std::size_t k = 0; k < kept.size(); ++k) {
    const Representation& from = by_id(kept[k]);
    r.reps_[k].set_counts(from.positive_counts(), from.negative_counts());
  }
  return r;
}

PartRepresentation* BodyRepresentation::find(std::string_view name) {
  for (auto& p : parts_)
    if (p.name() == name) return &p;
  return nullptr;
}

const PartRepresentation* BodyRepresentation::find(std::string_view name) const {
  return const_cast<BodyRepresentation*>(this)->find(name);
}

PartRepresentation& BodyRepresentation::add(PartRepresentation part) {
  if (PartRepresentation* existing = find(part.name())) {
    *existing = std::move(part);
    return *existing;
  }
  parts_.push_back(std::move(part));
  return parts_.back();
}

std::uint64_t BodyRepresentation::total_samples() const {
  std::uint64_t s = 0;
  for (const auto& p : parts_) s += p.total_samples();
  return s;
}

std::string BodyRepresentation::part_list() const {
  std::string s = std::to_string(parts_.size()) + (parts_.size() == 1 ? " part" : " parts");
  for (std::size_t i = 0; i < parts_.size(); ++i) s += (i ? ", " : ": ") + parts_[i].name();
  return s;
}

}  // namespace periskin
