#include "pps/event_learner.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace periskin {

namespace {
constexpr double kTimeEpsilon = 1e-9;  // sample instants computed by repeated addition
}

std::string_view to_string(ContactRule r) {
  return r == ContactRule::Represented ? "represented" : "part";
}

std::optional<ContactRule> contact_rule_from_string(std::string_view s) {
  if (s == "represented") return ContactRule::Represented;
  if (s == "part") return ContactRule::AnyOnPart;
  return std::nullopt;
}

PartLearner::PartLearner(const PartRepresentation& part)
    : params_(part.params()), taxels_(part.size()) {}

PartLearner::Buffer* PartLearner::find(int object_id) {
  for (auto& b : buffers_)
    if (b.object_id == object_id) return &b;
  return nullptr;
}

int PartLearner::buffered_samples(int object_id) const {
  for (const auto& b : buffers_)
    if (b.object_id == object_id) return static_cast<int>(b.samples.size());
  return 0;
}

void PartLearner::clear() {
  buffers_.clear();
}

void PartLearner::drop_old(Buffer& b, double time) const {
  while (!b.samples.empty() && b.samples.front().time < time - params_.buffer_length - kTimeEpsilon)
    b.samples.pop_front();
}

void PartLearner::observe(double time, std::span<const TaxelPose> virtual_taxels,
                          std::span<const PerceivedObject> objects,
                          std::span<const Vec3> taxel_velocities) {
  if (static_cast<int>(virtual_taxels.size()) != taxels_)
    throw Error("learner expects " + std::to_string(taxels_) + " virtual taxel poses, got " +
                std::to_string(virtual_taxels.size()));
  if (!taxel_velocities.empty() && static_cast<int>(taxel_velocities.size()) != taxels_)
    throw Error("learner expects " + std::to_string(taxels_) + " taxel velocities, got " +
                std::to_string(taxel_velocities.size()));
  if (!std::isfinite(time)) {
    rejected_ += objects.size();
    return;
  }
  bool poses_finite = true;
  for (const auto& p : virtual_taxels)
    poses_finite &= p.position.allFinite() && p.normal.allFinite();
  for (const Vec3& v : taxel_velocities) poses_finite &= v.allFinite();

  for (const PerceivedObject& o : objects) {
    if (!poses_finite || !is_finite(o)) {
      ++rejected_;
      continue;
    }
    Buffer* b = find(o.id);
    if (!b) {
      buffers_.push_back({});
      b = &buffers_.back();
      b->object_id = o.id;
      b->next_sample_time = time;
      b->last_inside_time = time;
    }
    b->last_seen_time = time;
    if (time < b->next_sample_time - kTimeEpsilon) continue;
    // Keep the sampling grid when ticks are regular; restart it after a gap.
    b->next_sample_time += params_.sample_step;
    if (b->next_sample_time <= time) b->next_sample_time = time + params_.sample_step;

    Sample s;
    s.time = time;
    s.distance.resize(taxels_);
    s.ttc.resize(taxels_);
    s.inside.resize(taxels_);
    bool any_inside = false;
    for (int k = 0; k < taxels_; ++k) {
      const TaxelObservation ob = periskin::observe(
          virtual_taxels[k], o, params_,
          taxel_velocities.empty() ? Vec3::Zero() : taxel_velocities[static_cast<std::size_t>(k)]);
      s.distance[k] = ob.distance;
      s.ttc[k] = ob.ttc;
      s.inside[k] = ob.inside ? 1 : 0;
      any_inside |= ob.inside;
    }
    drop_old(*b, time);
    if (!any_inside) {
      b->consumed = false;  // it left every RF: the next entry is a new event
      if (time - b->last_inside_time > params_.idle_clear + kTimeEpsilon) b->samples.clear();
      continue;
    }
    b->last_inside_time = time;
    if (!b->consumed) b->samples.push_back(std::move(s));
  }
  // Forget objects that are no longer reported.
  std::erase_if(buffers_, [&](const Buffer& b) {
    return time - b.last_seen_time > params_.idle_clear + kTimeEpsilon;
  });
}

LearningReport PartLearner::learn_contact(double time, int object_id,
                                          std::span<const int> touched_ids,
                                          PartRepresentation& part, ContactRule rule) {
  if (part.size() != taxels_)
    throw Error("learner was made for " + std::to_string(taxels_) + " virtual taxels, part " +
                part.name() + " has " + std::to_string(part.size()));
  LearningReport report;
  std::vector<std::uint8_t> touched(taxels_, 0);
  for (int id : touched_ids) {
    const int k = part.index_of(id);
    if (k < 0) {
      ++report.unknown_touched_ids;
      if (part.maps_to(id)) ++report.unrepresented_modules;
      continue;
    }
    if (!touched[k]) ++report.touched;
    touched[k] = 1;
  }
  Buffer* b = find(object_id);
  const bool teaches = report.touched > 0 || report.unrepresented_modules > 0 ||
                       rule == ContactRule::AnyOnPart;
  if (!b || b->consumed || !teaches) return report;
  if (std::isfinite(time)) drop_old(*b, time);
  if (b->samples.empty()) return report;

  report.learned = true;
  report.samples_in_buffer = static_cast<int>(b->samples.size());
  std::vector<LearningSample> examples;
  for (int k = 0; k < taxels_; ++k) {
    examples.clear();
    for (const Sample& s : b->samples)
      if (s.inside[k]) examples.push_back({s.distance[k], s.ttc[k], touched[k] != 0});
    if (examples.empty()) continue;
    const int counted = part.representation(k).add_samples(examples);
    (touched[k] ? report.positive_examples : report.negative_examples) += counted;
  }
  b->samples.clear();
  b->consumed = true;
  ++learned_events_;
  return report;
}

}  // namespace periskin
