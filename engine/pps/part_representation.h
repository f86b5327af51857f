// The representations of one skin part (one [group] of the original .ini files)
// and of the whole body.
//
// A part is named like its skin port ("l_forearm"), has `slot_count()` slots
// (the port-vector size) with the taxel2Repr mapping from each slot to the id of
// its virtual (representative) taxel, and one Representation per virtual taxel id
// that has one. Ids are slot numbers (e.g. 3, 15, ... on the forearm); indices are
// positions in ids() and are what the evaluator and the learner use in hot loops.
// All representations of a part share one PpsParams (the original files carry
// ext/binsNum per group).
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "pps/representation.h"

namespace periskin {

class PartRepresentation {
 public:
  // `mapping`: taxel2Repr per slot (negative: absent or thermal). `ids`: the virtual
  // taxels that get a representation, unique and in [0, 2^20). Throws Error otherwise,
  // or when params do not validate.
  PartRepresentation(std::string name, const PpsParams& params, std::vector<int> mapping,
                     std::vector<int> ids);
  // ids = the distinct non-negative values of `mapping`, ascending.
  static PartRepresentation from_mapping(std::string name, const PpsParams& params,
                                         std::vector<int> mapping);

  const std::string& name() const { return name_; }
  const PpsParams& params() const { return params_; }
  Modality modality() const { return params_.modality; }
  int slot_count() const { return static_cast<int>(mapping_.size()); }
  const std::vector<int>& mapping() const { return mapping_; }
  const std::vector<int>& ids() const { return ids_; }
  int size() const { return static_cast<int>(ids_.size()); }  // number of representations

  // Index of virtual taxel `id` in ids(), -1 when it has no representation.
  int index_of(int id) const {
    return id >= 0 && id < static_cast<int>(index_.size()) ? index_[id] : -1;
  }
  Representation& representation(int index) { return reps_.at(index); }
  const Representation& representation(int index) const { return reps_.at(index); }
  // Throws Error naming the part when `id` has no representation.
  Representation& by_id(int id);
  const Representation& by_id(int id) const;

  // Index of the representation that slot `slot` reports to (through the mapping), or -1.
  int representation_of_slot(int slot) const;
  // The distinct virtual taxel ids (with a representation) that the given contacted
  // slots report to.
  std::vector<int> touched_virtual_ids(std::span<const int> slots) const;
  // The distinct ids the mapping gives the contacted slots (taxel2Repr >= 0), with or
  // without a representation, ascending: what a skin contact "touches" for learning, as
  // the 2015 code's getRepresentativeTaxels mapped a contact's taxel list (its right-hand
  // template maps module 124's taxels to 124, which has no representation).
  std::vector<int> touched_module_ids(std::span<const int> slots) const;
  // Whether some slot's mapping names virtual taxel `id`.
  bool maps_to(int id) const;
  // Copies per-representation values (activations) to every slot of its module, as
  // the iCub skinGui shows them; slots without a representation get 0.
  void spread_to_slots(std::span<const float> per_representation, std::span<float> per_slot) const;

  std::uint64_t total_samples() const;
  void clear_counts();

  // A copy with `slots` slots: the mapping gets -1 (no representation) for the slots
  // it lacks. `slots` must not be below slot_count().
  PartRepresentation with_slot_count(int slots) const;
  // A copy without the representations of `ids`; the slots that reported to them report
  // to none (-1). The others keep their counts.
  PartRepresentation without_ids(const std::vector<int>& ids) const;

  // Where the part was read from (its header line in a file); empty when it was not.
  // Checks made later (against the skin) name this line.
  const SourceLocation& origin() const { return origin_; }
  void set_origin(SourceLocation where) { origin_ = std::move(where); }

 private:
  SourceLocation origin_;
  std::string name_;
  PpsParams params_;
  std::vector<int> mapping_;
  std::vector<int> ids_;
  std::vector<int> index_;  // id -> index, -1 when none
  std::vector<Representation> reps_;
};

class BodyRepresentation {
 public:
  std::vector<PartRepresentation>& parts() { return parts_; }
  const std::vector<PartRepresentation>& parts() const { return parts_; }
  PartRepresentation* find(std::string_view name);
  const PartRepresentation* find(std::string_view name) const;
  // Adds `part`, replacing a part of the same name. Returns the stored part.
  PartRepresentation& add(PartRepresentation part);
  std::uint64_t total_samples() const;
  // "4 parts: l_hand, l_forearm, r_hand, r_forearm" (what a file brought).
  std::string part_list() const;

 private:
  std::vector<PartRepresentation> parts_;
};

}  // namespace periskin
