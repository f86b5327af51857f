#include "sim/skin_pps.h"

#include "core/error.h"

namespace periskin {

namespace {
PartRepresentation blank_part(const SkinPart& part, const PpsParams& params) {
  return PartRepresentation::from_mapping(part.name, params, part.taxel2repr);
}

// A representation with new parameters and the same counts (same bin layout).
PartRepresentation retuned(const PartRepresentation& old, const PpsParams& params) {
  PartRepresentation r(old.name(), params, old.mapping(), old.ids());
  for (int i = 0; i < old.size(); ++i)
    r.representation(i).set_counts(old.representation(i).positive_counts(),
                                   old.representation(i).negative_counts());
  return r;
}
}  // namespace

SkinPps::SkinPps(const SkinModel& skin, const PpsParams& params) : params_(params), skin_(skin) {
  params_.validate();
  for (const SkinPart& part : skin_.parts()) body_.add(blank_part(part, params_));
  build_parts();
}

bool SkinPps::changes_layout(const PpsParams& a, const PpsParams& b) {
  return !a.same_layout(b);
}

void SkinPps::set_params(const PpsParams& p) {
  p.validate();
  BodyRepresentation next;
  const bool reset = changes_layout(params_, p);
  for (const PartRepresentation& part : body_.parts()) {
    if (reset) {
      next.add(PartRepresentation(part.name(), p, part.mapping(), part.ids()));
    } else {
      next.add(retuned(part, p));
    }
  }
  params_ = p;
  body_ = std::move(next);
  build_parts();
}

void SkinPps::set_representation(const BodyRepresentation& body) {
  BodyRepresentation next;
  const PpsParams params = body.parts().empty() ? params_ : body.parts().front().params();
  for (const PartRepresentation& part : body.parts()) {
    const auto id = skin_part_from_name(part.name());
    const SkinPart* skin_part = id ? skin_.find(*id) : nullptr;
    if (!skin_part)
      throw Error("the representation has a part '" + part.name() + "' that this skin lacks");
    if (part.slot_count() != skin_part->num_slots)
      throw Error("part " + part.name() + " has " + std::to_string(part.slot_count()) +
                  " slots in the representation, " + std::to_string(skin_part->num_slots) +
                  " on the skin");
    if (SkinPps::changes_layout(params, part.params()))
      throw Error("part " + part.name() +
                  " uses other bins than the first part of the representation");
  }
  for (const SkinPart& sp : skin_.parts()) {
    const PartRepresentation* from_file = body.find(sp.name);
    next.add(from_file ? retuned(*from_file, params) : blank_part(sp, params));
  }
  // Check the geometry before committing anything (build_parts throws on a mismatch).
  const PpsParams old_params = params_;
  BodyRepresentation old = std::move(body_);
  params_ = params;
  body_ = std::move(next);
  try {
    build_parts();
  } catch (...) {
    params_ = old_params;
    body_ = std::move(old);
    build_parts();
    throw;
  }
}

void SkinPps::reset_counts() {
  for (PartRepresentation& part : body_.parts()) part.clear_counts();
  for (PartLearner& l : learners_) l.clear();
}

void SkinPps::set_skin(const SkinModel& skin) {
  skin_ = skin;
  BodyRepresentation next;
  for (const SkinPart& sp : skin_.parts()) {
    const PartRepresentation* old = body_.find(sp.name);
    if (old && old->mapping() == sp.taxel2repr)
      next.add(retuned(*old, params_));
    else
      next.add(blank_part(sp, params_));
  }
  body_ = std::move(next);
  build_parts();
}

void SkinPps::build_parts() {
  std::vector<Part> parts;
  std::vector<PartLearner> learners;
  for (const SkinPart& sp : skin_.parts()) {
    Part p;
    const PartRepresentation* rep = nullptr;
    for (std::size_t i = 0; i < body_.parts().size(); ++i)
      if (body_.parts()[i].name() == sp.name) {
        p.body_index = i;
        rep = &body_.parts()[i];
      }
    if (!rep) throw Error("no representation for skin part " + sp.name);
    for (int id : rep->ids()) {
      Vec3 pos = Vec3::Zero(), nrm = Vec3::Zero();
      if (const Taxel* t = sp.taxel_at_slot(id)) {
        pos = t->position;
        nrm = t->normal;
      } else {
        // A representative slot without a taxel of its own: the centre of its taxels.
        int n = 0;
        for (const Taxel& t2 : sp.taxels)
          if (rep->representation_of_slot(t2.slot) == rep->index_of(id)) {
            pos += t2.position;
            nrm += t2.normal;
            ++n;
          }
        if (n == 0 || nrm.norm() < 1e-9)
          throw Error("virtual taxel " + std::to_string(id) + " of " + sp.name +
                      " has no taxel on the skin");
        pos /= n;
      }
      p.local_positions.push_back(pos);
      p.local_normals.push_back(nrm.normalized());
      p.poses.push_back({pos, nrm.normalized()});
    }
    p.batch = TaxelBatch::for_virtual_taxels(*rep, p.poses);
    p.activation.assign(p.poses.size(), 0.0f);
    p.best.assign(p.poses.size(), -1);
    for (const Taxel& t : sp.taxels) {
      const int rep_index = rep->representation_of_slot(t.slot);
      p.taxel_local_positions.push_back(t.position);
      p.taxel_local_normals.push_back(t.normal.normalized());
      p.taxel_slots.push_back(t.slot);
      p.taxel_poses.push_back({t.position, t.normal.normalized()});
      p.taxel_batch.add(t.position, t.normal, rep_index);
    }
    p.taxel_activation.assign(sp.taxels.size(), 0.0f);
    p.taxel_best.assign(sp.taxels.size(), -1);
    std::size_t count = 0;
    for (const Vec3& x : p.taxel_local_positions) p.local_centre += x, ++count;
    for (const Vec3& x : p.local_positions) p.local_centre += x, ++count;
    if (count > 0) p.local_centre /= static_cast<double>(count);
    for (const Vec3& x : p.taxel_local_positions)
      p.radius = std::max(p.radius, (x - p.local_centre).norm());
    for (const Vec3& x : p.local_positions)
      p.radius = std::max(p.radius, (x - p.local_centre).norm());
    learners.emplace_back(*rep);
    parts.push_back(std::move(p));
  }
  parts_ = std::move(parts);
  learners_ = std::move(learners);
}

void SkinPps::objects_near(const Part& part, const Iso3& pose,
                           std::span<const PerceivedObject> objects,
                           std::vector<PerceivedObject>& near, std::vector<int>& index) const {
  near.clear();
  index.clear();
  // The farthest a receptive field reaches from its taxel (the cone's slant height),
  // with a margin for the object's size.
  // Every point of a cone lies within its slant height of the apex, which is
  // apex_offset below the taxel (the part below the skin is no wider than that).
  const double slant = (std::max(params_.rf.extent, params_.rf.depth) + params_.rf.apex_offset) /
                       std::cos(params_.rf.half_angle);
  const double reach = slant + params_.rf.apex_offset;
  const Vec3 centre = pose * part.local_centre;
  for (std::size_t j = 0; j < objects.size(); ++j) {
    const PerceivedObject& o = objects[j];
    const double r = o.radius > 0 ? o.radius : 0.0;
    // Non-finite objects go through: the evaluator rejects and counts them.
    if (!is_finite(o) || (o.position - centre).norm() <= part.radius + reach + r) {
      near.push_back(o);
      index.push_back(static_cast<int>(j));
    }
  }
}

void SkinPps::update_poses(std::span<const Iso3> part_poses) {
  last_poses_.assign(part_poses.begin(), part_poses.end());
  for (std::size_t p = 0; p < parts_.size(); ++p) {
    Part& part = parts_[p];
    const Iso3& pose = part_poses[p];
    const Mat3 r = pose.linear();
    for (std::size_t k = 0; k < part.poses.size(); ++k) {
      part.poses[k].position = pose * part.local_positions[k];
      part.poses[k].normal = r * part.local_normals[k];
      part.batch.set_pose(k, part.poses[k]);
    }
  }
}

void SkinPps::evaluate(std::span<const PerceivedObject> objects) {
  int rejected = 0;
  for (std::size_t p = 0; p < parts_.size(); ++p) {
    Part& part = parts_[p];
    const EvaluationStats s =
        evaluate_activations(this->part(p), part.batch, objects, part.activation, part.best);
    rejected = std::max(rejected, s.objects_rejected);
  }
  objects_rejected_ = rejected;
}

void SkinPps::observe(double time, std::span<const PerceivedObject> objects) {
  for (std::size_t p = 0; p < parts_.size(); ++p)
    learners_[p].observe(time, parts_[p].poses, objects);
}

LearningReport SkinPps::on_contact(double time, std::size_t p, int object_id,
                                   std::span<const int> slots) {
  PartRepresentation& rep = body_.parts()[parts_[p].body_index];
  const std::vector<int> ids = rep.touched_virtual_ids(slots);
  if (ids.empty()) return {};
  return learners_[p].learn_contact(time, object_id, ids, rep);
}

void SkinPps::evaluate_taxels(std::span<const Iso3> part_poses,
                              std::span<const PerceivedObject> objects) {
  for (std::size_t p = 0; p < parts_.size(); ++p) {
    Part& part = parts_[p];
    const Iso3& pose = part_poses[p];
    const Mat3 r = pose.linear();
    for (std::size_t k = 0; k < part.taxel_poses.size(); ++k) {
      part.taxel_poses[k].position = pose * part.taxel_local_positions[k];
      part.taxel_poses[k].normal = r * part.taxel_local_normals[k];
      part.taxel_batch.set_pose(k, part.taxel_poses[k]);
    }
    evaluate_activations(this->part(p), part.taxel_batch, objects, part.taxel_activation,
                         part.taxel_best);
  }
}

void SkinPps::slot_activations(std::size_t p, std::span<double> out) const {
  const Part& part = parts_[p];
  std::fill(out.begin(), out.end(), 0.0);
  for (std::size_t k = 0; k < part.taxel_slots.size(); ++k) {
    const auto slot = static_cast<std::size_t>(part.taxel_slots[k]);
    if (slot < out.size()) out[slot] = part.taxel_activation[k];
  }
}

std::uint64_t SkinPps::learned_events() const {
  std::uint64_t n = 0;
  for (const PartLearner& l : learners_) n += l.learned_events();
  return n;
}

std::uint64_t SkinPps::rejected_non_finite() const {
  std::uint64_t n = 0;
  for (const PartLearner& l : learners_) n += l.rejected_non_finite();
  return n;
}

}  // namespace periskin
