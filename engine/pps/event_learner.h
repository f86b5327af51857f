// Event-driven learning for one skin part (paper II-B.1, reference "Learning").
//
// Every tick the simulation hands the learner the poses of the part's virtual
// taxels (in the order of PartRepresentation::ids(), common frame) and the
// perceived objects. For each object, every `sample_step` (50 ms) the learner
// relates it to every virtual taxel (D, TTC, inside the RF?) and, when it is
// inside at least one RF of the part, keeps that sample; samples older than
// `buffer_length` (3 s) fall out. When the object touches the part, the buffer is
// traversed: for each touched virtual taxel every sample that was inside ITS RF
// becomes a positive example in the bin of its D (and TTC); for every other
// virtual taxel of the part, its in-RF samples become negatives. An approach that
// never touches produces nothing.
//
// Buffer clearing: after a contact has been learned the buffer is cleared and the
// object is ignored (no new samples, no second learning from the same contact)
// until a sample instant finds it outside every RF of the part; a buffer whose
// object has not been inside any RF for `idle_clear` seconds (2 s, the later
// code's rule) is cleared; objects no longer reported are forgotten after the
// same time. Objects with NaN or Inf are rejected and counted, never buffered.
#pragma once

#include <cstdint>
#include <deque>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "pps/part_representation.h"
#include "pps/receptive_field.h"

namespace periskin {

// Which contacts of the part teach (paper II-B.1):
//  Represented: only those that press a represented taxel, one the part's mapping assigns
//               to a virtual taxel (taxel2Repr >= 0), as the original code did ("the
//               fingers will not be considered"): the virtual taxels pressed learn
//               positives, the others negatives. The mapped id need not have a
//               representation: the 2015 right-hand template maps module 124 but
//               represents only 101, 103, 118 and 137, so a touch on 124 teaches the four
//               negatives, and a touch on a fingertip (unmapped) teaches nothing;
//  AnyOnPart:   every contact on the part's skin, as the paper words it ("for all the other
//               taxels on the same body part ... negative examples"): the represented
//               taxels a contact did not press learn its samples as negatives, so the palm
//               learns that what lands on the fingers does not land on it.
enum class ContactRule { Represented, AnyOnPart };
std::string_view to_string(ContactRule r);  // "represented", "part"
std::optional<ContactRule> contact_rule_from_string(std::string_view s);

struct LearningReport {
  bool learned = false;         // a buffered event was turned into examples
  int samples_in_buffer = 0;    // sample instants traversed
  int positive_examples = 0;    // counts added (in range) over all touched taxels
  int negative_examples = 0;    // counts added over the other taxels
  int touched = 0;              // touched virtual taxels that have a representation
  int unknown_touched_ids = 0;  // touched ids that have no representation in this part
  int unrepresented_modules = 0;  // of those, ids the part's mapping names (module 124)
};

class PartLearner {
 public:
  // Remembers the part's parameters and its number of virtual taxels.
  explicit PartLearner(const PartRepresentation& part);

  // Call every tick (any rate; samples are taken every sample_step). `virtual_taxels`
  // must hold part.size() poses in the order of part.ids() (throws Error otherwise);
  // `taxel_velocities`, empty or as many, the velocities of those taxels' points on their
  // moving link (TTC is relative to them).
  void observe(double time, std::span<const TaxelPose> virtual_taxels,
               std::span<const PerceivedObject> objects,
               std::span<const Vec3> taxel_velocities = {});

  // Object `object_id` touched the part on the virtual taxels `touched_ids` (ids as in
  // part.ids(), e.g. from part.touched_module_ids(contacted slots)). Learns into
  // `part`, which must be the part this learner was made for (same number of
  // representations; throws Error otherwise), refreshing each representation's table once.
  // With no id of a representation among `touched_ids` it learns negatives for every
  // taxel when one of the ids is mapped (part.maps_to: a module without a representation,
  // as the original), or under ContactRule::AnyOnPart; otherwise nothing.
  LearningReport learn_contact(double time, int object_id, std::span<const int> touched_ids,
                               PartRepresentation& part,
                               ContactRule rule = ContactRule::Represented);

  void clear();

  std::uint64_t rejected_non_finite() const { return rejected_; }
  std::uint64_t learned_events() const { return learned_events_; }
  int buffered_samples(int object_id) const;  // 0 when the object has no buffer
  int tracked_objects() const { return static_cast<int>(buffers_.size()); }

 private:
  struct Sample {
    double time = 0;
    std::vector<double> distance, ttc;  // per virtual taxel
    std::vector<std::uint8_t> inside;   // per virtual taxel
  };
  struct Buffer {
    int object_id = 0;
    std::deque<Sample> samples;
    double next_sample_time = 0;
    double last_inside_time = 0;
    double last_seen_time = 0;
    bool consumed = false;  // its contact was learned; waits until it leaves every RF
  };
  Buffer* find(int object_id);
  void drop_old(Buffer& b, double time) const;

  PpsParams params_;
  int taxels_ = 0;
  std::vector<Buffer> buffers_;
  std::uint64_t rejected_ = 0;
  std::uint64_t learned_events_ = 0;
};

}  // namespace periskin
