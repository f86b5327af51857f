#include "sim/skin_pps.h"

#include <algorithm>
#include <cmath>
#include <limits>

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

SkinPps::SkinPps(const SkinModel& skin, const PpsParams& params) : params_(params) {
  params_.validate();
  for (const SkinPart& part : skin.parts()) body_.add(blank_part(part, params_));
  build_parts(skin);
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
  reset_parts();  // the mapping and the geometry stay
}

void SkinPps::set_representation(const BodyRepresentation& body, const SkinModel& skin) {
  BodyRepresentation next;
  const PpsParams params = body.parts().empty() ? params_ : body.parts().front().params();
  for (const PartRepresentation& part : body.parts()) {
    const auto id = skin_part_from_name(part.name());
    const SkinPart* skin_part = id ? skin.find(*id) : nullptr;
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
  for (const SkinPart& sp : skin.parts()) {
    const PartRepresentation* from_file = body.find(sp.name);
    next.add(from_file ? retuned(*from_file, params) : blank_part(sp, params));
  }
  // Check the geometry before committing anything (build_parts throws on a mismatch).
  const PpsParams old_params = params_;
  BodyRepresentation old = std::move(body_);
  params_ = params;
  body_ = std::move(next);
  try {
    build_parts(skin);
  } catch (...) {
    params_ = old_params;
    body_ = std::move(old);
    build_parts(skin);
    throw;
  }
}

void SkinPps::reset_counts() {
  for (PartRepresentation& part : body_.parts()) part.clear_counts();
  for (PartLearner& l : learners_) l.clear();
}

void SkinPps::set_active_parts(std::vector<std::string> names) {
  active_names_ = std::move(names);
  for (Part& p : parts_) {
    const std::string& name = body_.parts()[p.body_index].name();
    p.active = active_names_.empty() ||
               std::find(active_names_.begin(), active_names_.end(), name) != active_names_.end();
    if (!p.active) {
      std::fill(p.activation.begin(), p.activation.end(), 0.0f);
      std::fill(p.best.begin(), p.best.end(), -1);
      std::fill(p.taxel_activation.begin(), p.taxel_activation.end(), 0.0f);
      std::fill(p.taxel_best.begin(), p.taxel_best.end(), -1);
    }
  }
  for (std::size_t p = 0; p < parts_.size(); ++p)
    if (!parts_[p].active) learners_[p].clear();
}

void SkinPps::forget_trajectories() {
  for (PartLearner& l : learners_) l.clear();
}

void SkinPps::set_skin(const SkinModel& skin) {
  BodyRepresentation next;
  for (const SkinPart& sp : skin.parts()) {
    const PartRepresentation* old = body_.find(sp.name);
    if (old && old->mapping() == sp.taxel2repr)
      next.add(retuned(*old, params_));
    else
      next.add(blank_part(sp, params_));
  }
  body_ = std::move(next);
  build_parts(skin);
}

void SkinPps::build_parts(const SkinModel& skin) {
  std::vector<Part> parts;
  for (const SkinPart& sp : skin.parts()) {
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
    }
    for (const Taxel& t : sp.taxels) {
      p.taxel_local_positions.push_back(t.position);
      p.taxel_local_normals.push_back(t.normal.normalized());
      p.taxel_slots.push_back(t.slot);
      p.taxel_representations.push_back(rep->representation_of_slot(t.slot));
    }
    parts.push_back(std::move(p));
  }
  parts_ = std::move(parts);
  reset_parts();
  set_active_parts(std::move(active_names_));
}

void SkinPps::reset_parts() {
  std::vector<PartLearner> learners;
  for (Part& p : parts_) {
    const PartRepresentation& rep = body_.parts()[p.body_index];
    p.poses.clear();
    for (std::size_t k = 0; k < p.local_positions.size(); ++k)
      p.poses.push_back({p.local_positions[k], p.local_normals[k]});
    p.batch = TaxelBatch::for_virtual_taxels(rep, p.poses);
    p.velocities.assign(p.poses.size(), Vec3::Zero());
    p.activation.assign(p.poses.size(), 0.0f);
    p.best.assign(p.poses.size(), -1);
    p.taxel_poses.clear();
    p.taxel_batch.clear();
    for (std::size_t k = 0; k < p.taxel_local_positions.size(); ++k) {
      p.taxel_poses.push_back({p.taxel_local_positions[k], p.taxel_local_normals[k]});
      p.taxel_batch.add(p.taxel_local_positions[k], p.taxel_local_normals[k],
                        p.taxel_representations[k]);
    }
    p.taxel_velocities.assign(p.taxel_poses.size(), Vec3::Zero());
    p.taxel_activation.assign(p.taxel_poses.size(), 0.0f);
    p.taxel_best.assign(p.taxel_poses.size(), -1);
    learners.emplace_back(rep);
  }
  learners_ = std::move(learners);
  moving_ = false;
}

namespace {
// The believed world-frame poses of a part's taxels (link frame -> `pose`), into `batch` too.
void place(const Iso3& pose, std::span<const Vec3> local_positions,
           std::span<const Vec3> local_normals, std::span<TaxelPose> poses, TaxelBatch& batch) {
  const Mat3 r = pose.linear();
  for (std::size_t k = 0; k < poses.size(); ++k) {
    poses[k].position = pose * local_positions[k];
    poses[k].normal = r * local_normals[k];
    batch.set_pose(k, poses[k]);
  }
}
}  // namespace

void SkinPps::update_poses(std::span<const Iso3> part_poses) {
  for (std::size_t p = 0; p < parts_.size(); ++p) {
    Part& part = parts_[p];
    place(part_poses[p], part.local_positions, part.local_normals, part.poses, part.batch);
  }
}

void SkinPps::update_velocities(std::span<const Iso3> now, std::span<const Iso3> later,
                                double dt) {
  for (std::size_t p = 0; p < parts_.size(); ++p) {
    Part& part = parts_[p];
    const auto velocity = [&](const Vec3& local) {
      return Vec3((later[p] * local - now[p] * local) / dt);
    };
    for (std::size_t k = 0; k < part.velocities.size(); ++k) {
      part.velocities[k] = velocity(part.local_positions[k]);
      part.batch.set_velocity(k, part.velocities[k]);
    }
    for (std::size_t k = 0; k < part.taxel_velocities.size(); ++k) {
      part.taxel_velocities[k] = velocity(part.taxel_local_positions[k]);
      part.taxel_batch.set_velocity(k, part.taxel_velocities[k]);
    }
  }
  moving_ = true;
}

void SkinPps::clear_velocities() {
  if (!moving_) return;
  for (Part& part : parts_) {
    for (std::size_t k = 0; k < part.velocities.size(); ++k) {
      part.velocities[k].setZero();
      part.batch.set_velocity(k, Vec3::Zero());
    }
    for (std::size_t k = 0; k < part.taxel_velocities.size(); ++k) {
      part.taxel_velocities[k].setZero();
      part.taxel_batch.set_velocity(k, Vec3::Zero());
    }
  }
  moving_ = false;
}

void SkinPps::evaluate(std::span<const PerceivedObject> objects) {
  int rejected = 0;
  for (std::size_t p = 0; p < parts_.size(); ++p) {
    Part& part = parts_[p];
    if (!part.active) continue;
    const EvaluationStats s =
        evaluate_activations(this->part(p), part.batch, objects, part.activation, part.best);
    rejected = std::max(rejected, s.objects_rejected);
  }
  objects_rejected_ = rejected;
}

void SkinPps::observe(double time, std::span<const PerceivedObject> objects) {
  for (std::size_t p = 0; p < parts_.size(); ++p)
    if (parts_[p].active) learners_[p].observe(time, parts_[p].poses, objects, parts_[p].velocities);
}

LearningReport SkinPps::on_contact(double time, std::size_t p, int object_id,
                                   std::span<const int> slots) {
  if (!parts_[p].active) return {};
  PartRepresentation& rep = body_.parts()[parts_[p].body_index];
  const std::vector<int> ids = rep.touched_module_ids(slots);
  if (ids.empty() && (contact_rule_ == ContactRule::Represented || slots.empty())) return {};
  return learners_[p].learn_contact(time, object_id, ids, rep, contact_rule_);
}

void SkinPps::evaluate_taxels(std::span<const Iso3> part_poses,
                              std::span<const PerceivedObject> objects) {
  for (std::size_t p = 0; p < parts_.size(); ++p) {
    Part& part = parts_[p];
    place(part_poses[p], part.taxel_local_positions, part.taxel_local_normals, part.taxel_poses,
          part.taxel_batch);
    if (!part.active) continue;
    if (params_.fields == TaxelFields::Virtual) {
      // The paper's fields, on the triangle centres: a module's taxels show its centre's.
      for (std::size_t k = 0; k < part.taxel_representations.size(); ++k) {
        const int r = part.taxel_representations[k];
        const auto i = static_cast<std::size_t>(r);
        part.taxel_activation[k] = r >= 0 ? part.activation[i] : 0.0f;
        part.taxel_best[k] = r >= 0 ? part.best[i] : -1;
      }
      continue;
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

std::vector<SkinPps::TaxelView> SkinPps::observe_slot(
    std::size_t p, int slot, std::span<const PerceivedObject> objects) const {
  std::vector<TaxelView> out;
  const PartRepresentation& rep = part(p);
  const int index = rep.representation_of_slot(slot);
  if (index < 0) return out;
  for (const PerceivedObject& o : objects) {
    TaxelView v;
    v.object = o.id;
    v.observation = observe_virtual(p, static_cast<std::size_t>(index), o);
    if (v.observation.inside && parts_[p].active)
      v.activation =
          rep.representation(index).activation(v.observation.distance, v.observation.ttc);
    out.push_back(v);
  }
  return out;
}

double SkinPps::nearest_distance(std::size_t p, std::size_t index,
                                 std::span<const PerceivedObject> objects) const {
  double nearest = std::numeric_limits<double>::infinity();
  for (const PerceivedObject& o : objects) {
    const TaxelObservation ob = observe_virtual(p, index, o);
    if (ob.inside && std::abs(ob.distance) < std::abs(nearest)) nearest = ob.distance;
  }
  return std::isfinite(nearest) ? nearest : std::numeric_limits<double>::quiet_NaN();
}

double SkinPps::probe_distance(std::size_t p, std::size_t index,
                               std::span<const PerceivedObject> objects) const {
  const int best = parts_[p].best[index];
  if (best >= 0 && static_cast<std::size_t>(best) < objects.size())
    return observe_virtual(p, index, objects[static_cast<std::size_t>(best)]).distance;
  return nearest_distance(p, index, objects);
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
