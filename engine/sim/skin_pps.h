// The peripersonal space of the whole skin: one representation and one
// learner per skin part, evaluated on the BELIEVED body. The tick feeds it
// (sim/tick.h); the GUI reads and tunes it through the World.
//
// Virtual taxels are the representative taxels of each part (the ids of
// taxel2Repr): they learn (one representation each) and are what the learners
// observe. Which taxels have a field is PpsParams::fields: with `virtual` (the
// paper, II-A.1) only the triangle centres do, and every taxel of a module shows
// and votes with its centre's activation; with `every_taxel` each taxel, at its own
// pose, reads the representation of its virtual taxel (for narrow custom fields,
// whose centres alone leave gaps). Either way the per-taxel activations are what
// the skin shows and what the controller votes with.
//
// Time to contact is measured from the object's velocity relative to the taxel's
// point on its moving link (update_velocities), so an arm moving away from a still
// object sees it recede.
//
// D and TTC of one object at one virtual taxel are measured here and nowhere else
// in the sim (observe_virtual): the inspector, the probes and the control trace
// read them from SkinPps. It keeps no copy of the skin model: the calls that
// (re)build the geometry take it.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "pps/activation_evaluator.h"
#include "pps/event_learner.h"
#include "pps/part_representation.h"
#include "skin/skin_model.h"

namespace periskin {

class SkinPps {
 public:
  // A blank representation for every part of `skin` (mapping = its taxel2Repr).
  SkinPps(const SkinModel& skin, const PpsParams& params);

  const PpsParams& params() const { return params_; }
  // True when going from a to b changes the bins (modality, ranges, bin counts):
  // the counts cannot be kept.
  static bool changes_layout(const PpsParams& a, const PpsParams& b);
  // New parameters, live. Counts are kept when the layout is the same (sigma,
  // normalisation, RF, buffers, threshold...); otherwise they are reset, so the
  // GUI asks the user first. Learners restart (their buffers are dropped).
  void set_params(const PpsParams& p);

  const BodyRepresentation& representation() const { return body_; }
  // Replaces the learned state (a loaded file). Every part of `body` must match a
  // part of `skin` (the one this was built on) by name and slot count; parts the file
  // lacks start blank. Throws Error naming the part otherwise; on error nothing changes.
  void set_representation(const BodyRepresentation& body, const SkinModel& skin);
  void reset_counts();
  // The parts with a peripersonal space (by name; empty: all): the others neither learn
  // nor activate, and keep their counts. Kept across set_skin / set_representation.
  void set_active_parts(std::vector<std::string> names);
  bool part_active(std::size_t p) const { return parts_[p].active; }
  // Which contacts teach (pps/event_learner.h); Represented by default, as the original.
  void set_contact_rule(ContactRule rule) { contact_rule_ = rule; }
  ContactRule contact_rule() const { return contact_rule_; }
  // Drops the trajectories buffered for the next contact, keeping every count (the
  // objects they followed are no longer perceived as they were: another perception).
  void forget_trajectories();
  // After the skin model changed (a part recalibrated): the virtual taxel geometry
  // is recomputed, the counts are kept when the mapping is unchanged.
  void set_skin(const SkinModel& skin);

  // ---- per tick -------------------------------------------------------------------------
  // part_poses[p]: believed pose of part p's link (indexed like skin.parts()).
  void update_poses(std::span<const Iso3> part_poses);
  // The velocity of every taxel's point on its moving link, from the part poses now
  // (those of update_poses) and `dt` s later with the joints going on at their
  // velocity. clear_velocities(): a still body (the velocities start at zero).
  void update_velocities(std::span<const Iso3> now, std::span<const Iso3> later, double dt);
  void clear_velocities();
  // Activations of every virtual taxel against `objects`.
  void evaluate(std::span<const PerceivedObject> objects);
  void observe(double time, std::span<const PerceivedObject> objects);
  // A contact of `object_id` on part p at `slots`: learns (positives for the touched
  // virtual taxels, negatives for the others of the part). What it touches is every id
  // the mapping gives its slots (PartRepresentation::touched_module_ids), as the 2015
  // code mapped a contact's whole taxel list: a mapped module without a representation
  // (the palm's 124) makes it a contact whose represented taxels all learn negatives.
  LearningReport on_contact(double time, std::size_t part, int object_id,
                            std::span<const int> slots);

  // ---- reading -------------------------------------------------------------------------
  std::size_t part_count() const { return parts_.size(); }
  const PartRepresentation& part(std::size_t p) const {
    return body_.parts()[parts_[p].body_index];
  }
  // Ids (slots) of part p's virtual taxels, the order of everything below.
  const std::vector<int>& virtual_ids(std::size_t p) const { return part(p).ids(); }
  std::span<const TaxelPose> virtual_poses(std::size_t p) const { return parts_[p].poses; }
  std::span<const float> virtual_activations(std::size_t p) const { return parts_[p].activation; }
  std::span<const Vec3> virtual_velocities(std::size_t p) const { return parts_[p].velocities; }
  // Index in the last evaluate()'s objects of the most activating object, -1 when none.
  std::span<const int> best_objects(std::size_t p) const { return parts_[p].best; }

  // ---- every taxel (a slower rate is fine: the iCub skin streams at 50 Hz) ------------------
  // Activation of every taxel of every part: at its own believed pose (every_taxel), or
  // its virtual taxel's from the last evaluate() (virtual; call evaluate() first).
  void evaluate_taxels(std::span<const Iso3> part_poses, std::span<const PerceivedObject> objects);
  // Indexed like SkinPart::taxels of part p.
  std::span<const int> taxel_slots(std::size_t p) const { return parts_[p].taxel_slots; }
  std::span<const TaxelPose> taxel_poses(std::size_t p) const { return parts_[p].taxel_poses; }
  std::span<const float> taxel_activations(std::size_t p) const {
    return parts_[p].taxel_activation;
  }
  std::span<const int> taxel_best_objects(std::size_t p) const { return parts_[p].taxel_best; }
  // Activation of every slot of part p (num_slots values) from the last evaluate_taxels();
  // slots without a taxel read 0.
  void slot_activations(std::size_t p, std::span<double> out) const;

  // ---- one taxel, as the inspector, the probes and the traces read it -----------------
  // D, TTC and inside-the-RF of `object` at virtual taxel `index` of part p (believed pose).
  TaxelObservation observe_virtual(std::size_t p, std::size_t index,
                                   const PerceivedObject& object) const {
    return periskin::observe(parts_[p].poses[index], object, params_, parts_[p].velocities[index]);
  }
  // Every object seen from the virtual taxel that slot `slot` of part p reads, with the
  // activation it gives there (0 on a quiet part); empty when the slot has no virtual taxel.
  struct TaxelView {
    int object = -1;
    TaxelObservation observation;
    double activation = 0;
  };
  std::vector<TaxelView> observe_slot(std::size_t p, int slot,
                                      std::span<const PerceivedObject> objects) const;
  // D at virtual taxel `index` of the nearest object (smallest |D|) inside its RF; NaN
  // when none.
  double nearest_distance(std::size_t p, std::size_t index,
                          std::span<const PerceivedObject> objects) const;
  // What a probe of the virtual taxel records: D of `objects[best]`, best being the most
  // activating object of the last evaluate() (an index, applied to `objects`), else the
  // nearest one inside its RF; NaN when none.
  double probe_distance(std::size_t p, std::size_t index,
                        std::span<const PerceivedObject> objects) const;

  std::uint64_t learned_events() const;
  std::uint64_t rejected_non_finite() const;
  // Objects ignored by the last evaluate() because of NaN/Inf.
  int objects_rejected() const { return objects_rejected_; }

 private:
  struct Part {
    std::size_t body_index = 0;
    bool active = true;  // see set_active_parts
    std::vector<Vec3> local_positions, local_normals;  // virtual taxels, link frame
    std::vector<TaxelPose> poses;                      // believed, world frame
    std::vector<Vec3> velocities;                      // of those points, world frame
    TaxelBatch batch;
    std::vector<float> activation;
    std::vector<int> best;
    // Every taxel of the part.
    std::vector<Vec3> taxel_local_positions, taxel_local_normals;
    std::vector<int> taxel_slots;
    std::vector<int> taxel_representations;  // the representation each taxel reads (-1: none)
    std::vector<TaxelPose> taxel_poses;
    std::vector<Vec3> taxel_velocities;
    TaxelBatch taxel_batch;
    std::vector<float> taxel_activation;
    std::vector<int> taxel_best;
  };
  // The link-frame geometry of every part (throws Error when a virtual taxel has no
  // taxel on the skin), then reset_parts().
  void build_parts(const SkinModel& skin);
  // World-frame poses back to the link frame's, activations to 0, learners restarted.
  void reset_parts();
  PpsParams params_;
  ContactRule contact_rule_ = ContactRule::Represented;
  BodyRepresentation body_;
  std::vector<Part> parts_;
  std::vector<PartLearner> learners_;
  std::vector<std::string> active_names_;  // empty: every part is active
  int objects_rejected_ = 0;
  bool moving_ = false;  // some velocity is not zero
};

}  // namespace periskin
