#include "sim/control_trace.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/world.h"

namespace periskin {

ControlTrace::ControlTrace(double period) : period_(period) {}

void ControlTrace::record(const World& world) {
  if (world.time() + 1e-9 < next_) return;
  next_ = (std::floor(world.time() / period_ + 1e-6) + 1.0) * period_;
  const SkinPps& pps = world.pps();
  if (module_of_taxel_.size() != pps.part_count()) {
    module_of_taxel_.assign(pps.part_count(), {});
    for (std::size_t p = 0; p < pps.part_count(); ++p)
      for (int slot : pps.taxel_slots(p))
        module_of_taxel_[p].push_back(pps.part(p).representation_of_slot(slot));
  }

  const AvoidReachStatus& st = world.controller().status();
  ControlTraceSample s;
  s.time = world.time();
  s.phase = st.phase;
  s.commanded_speed = st.cartesian_velocity.norm();
  s.active_part = st.active_part;
  for (const auto& part : world.skin_state())
    for (double v : part.pressure) s.max_pressure = std::max(s.max_pressure, v);
  const auto index = static_cast<std::uint32_t>(samples_.size());
  samples_.push_back(s);

  const std::vector<PerceivedObject>& objects = world.state().perceived;
  std::vector<float> module_act;
  for (std::size_t p = 0; p < pps.part_count(); ++p) {
    const auto acts = pps.taxel_activations(p);
    module_act.assign(pps.virtual_ids(p).size(), 0.0f);
    for (std::size_t k = 0; k < acts.size(); ++k)
      if (const int m = module_of_taxel_[p][k]; m >= 0)
        module_act[static_cast<std::size_t>(m)] =
            std::max(module_act[static_cast<std::size_t>(m)], acts[k]);
    for (std::size_t m = 0; m < module_act.size(); ++m) {
      const auto d = static_cast<float>(pps.nearest_distance(p, m, objects));
      if (module_act[m] > 0.0f || !std::isnan(d))
        readings_[{p, m}].push_back({index, module_act[m], d});
    }
  }
  if (st.active_part >= 0 && st.triggered) {
    const auto p = static_cast<std::size_t>(st.active_part);
    std::vector<bool> counted(pps.virtual_ids(p).size(), false);
    for (int k : st.voting_taxels) {
      const int m = module_of_taxel_[p][static_cast<std::size_t>(k)];
      if (m < 0 || counted[static_cast<std::size_t>(m)]) continue;
      counted[static_cast<std::size_t>(m)] = true;
      ++voters_[{p, static_cast<std::size_t>(m)}];
    }
  }
}

std::vector<double> ControlTrace::activation(const TraceModule& m) const {
  std::vector<double> out(samples_.size(), 0.0);
  if (auto it = readings_.find(m); it != readings_.end())
    for (const Reading& r : it->second) out[r.sample] = r.activation;
  return out;
}

std::vector<double> ControlTrace::distance(const TraceModule& m) const {
  std::vector<double> out(samples_.size(), std::numeric_limits<double>::quiet_NaN());
  if (auto it = readings_.find(m); it != readings_.end())
    for (const Reading& r : it->second) out[r.sample] = r.distance;
  return out;
}

std::vector<ApproachActivation> ControlTrace::approach_activations(
    std::span<const ApproachOutcome> approaches, double threshold) const {
  std::vector<ApproachActivation> out;
  for (const ApproachOutcome& a : approaches) {
    const auto first_at = [&](double t) {
      return static_cast<std::uint32_t>(
          std::lower_bound(samples_.begin(), samples_.end(), t,
                           [](const ControlTraceSample& s, double v) { return s.time < v; }) -
          samples_.begin());
    };
    const std::uint32_t from = first_at(a.start), to = first_at(a.end + 1e-9);
    // Per module: its readings within the approach, the first crossing and the first entry.
    struct Candidate {
      const std::vector<Reading>* readings = nullptr;
      std::size_t begin = 0, end = 0;  // readings within [from, to)
      std::optional<std::size_t> crossing, first_inside;
    };
    std::optional<std::pair<TraceModule, Candidate>> best;
    const auto key = [](const Candidate& c) {
      return c.crossing ? std::pair<int, std::uint32_t>{0, (*c.readings)[*c.crossing].sample}
                        : std::pair<int, std::uint32_t>{1, (*c.readings)[*c.first_inside].sample};
    };
    for (const auto& [module, readings] : readings_) {
      Candidate c;
      c.readings = &readings;
      const auto by_sample = [](const Reading& r, std::uint32_t v) { return r.sample < v; };
      c.begin = static_cast<std::size_t>(
          std::lower_bound(readings.begin(), readings.end(), from, by_sample) - readings.begin());
      c.end = static_cast<std::size_t>(
          std::lower_bound(readings.begin(), readings.end(), to, by_sample) - readings.begin());
      for (std::size_t i = c.begin; i < c.end; ++i) {
        if (!c.first_inside && !std::isnan(readings[i].distance)) c.first_inside = i;
        if (!c.crossing && readings[i].activation >= threshold) c.crossing = i;
      }
      if (!c.first_inside && !c.crossing) continue;
      if (!c.first_inside) c.first_inside = c.crossing;
      if (!best || key(c) < key(best->second)) best.emplace(module, c);
    }
    ApproachActivation r;
    if (best) {
      const Candidate& c = best->second;
      const std::vector<Reading>& rd = *c.readings;
      r.module = best->first;
      std::size_t entry = *c.first_inside;
      if (c.crossing) {
        // Back from the crossing over the unbroken stretch of samples inside the field.
        entry = *c.crossing;
        while (entry > c.begin && rd[entry - 1].sample + 1 == rd[entry].sample &&
               !std::isnan(rd[entry - 1].distance))
          --entry;
        r.crossing_time = samples_[rd[*c.crossing].sample].time;
        r.crossing_distance = rd[*c.crossing].distance;
      }
      r.entry_time = samples_[rd[entry].sample].time;
      r.entry_distance = rd[entry].distance;
      r.entry_activation = rd[entry].activation;
      for (std::size_t i = entry; i < c.end && !std::isnan(rd[i].distance) &&
                                  (i == entry || rd[i - 1].sample + 1 == rd[i].sample);
           ++i)
        if (rd[i].distance <= r.entry_distance - ApproachActivation::kRiseDepth) {
          r.activation_inside = rd[i].activation;
          break;
        }
      for (std::size_t i = c.begin; i < c.end; ++i)
        r.peak_activation = std::max(r.peak_activation, static_cast<double>(rd[i].activation));
    }
    out.push_back(r);
  }
  return out;
}

}  // namespace periskin
