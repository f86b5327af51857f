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

  const SkinPps& pps = world.pps();
  const auto& tracked = world.perceived_objects();
  for (std::size_t p = 0; p < pps.part_count(); ++p) {
    const auto acts = pps.taxel_activations(p);
    const auto best = pps.taxel_best_objects(p);
    const auto poses = pps.taxel_poses(p);
    for (std::size_t k = 0; k < acts.size(); ++k) {
      if (acts[k] <= 0.0f) continue;
      float d = std::numeric_limits<float>::quiet_NaN();
      if (best[k] >= 0 && static_cast<std::size_t>(best[k]) < tracked.size()) {
        const TrackedObject& t = tracked[static_cast<std::size_t>(best[k])];
        d = static_cast<float>(observe(poses[k], PerceivedObject{t.id, t.position, t.velocity, t.radius},
                                       pps.params())
                                   .distance);
      }
      readings_[{p, k}].push_back({index, acts[k], d});
    }
  }
  if (st.active_part >= 0 && st.triggered)
    for (int k : st.voting_taxels) ++voters_[{static_cast<std::size_t>(st.active_part), static_cast<std::size_t>(k)}];
}

std::vector<double> ControlTrace::activation(const TraceTaxel& taxel) const {
  std::vector<double> out(samples_.size(), 0.0);
  if (auto it = readings_.find(taxel); it != readings_.end())
    for (const Reading& r : it->second) out[r.sample] = r.activation;
  return out;
}

std::vector<double> ControlTrace::distance(const TraceTaxel& taxel) const {
  std::vector<double> out(samples_.size(), std::numeric_limits<double>::quiet_NaN());
  if (auto it = readings_.find(taxel); it != readings_.end())
    for (const Reading& r : it->second) out[r.sample] = r.distance;
  return out;
}

}  // namespace periskin
