#include "perception/oracle_perception.h"

#include <cmath>

#include "core/validation.h"

namespace periskin {

void OracleParams::validate() const {
  const FieldCheck check("perception");
  check.in_range("rate", rate, Interval::closed(1, 1000), "Hz");
  check.in_range("position_noise", position_noise, Interval::closed(0, 1), "m");
  check.in_range("velocity_noise", velocity_noise, Interval::closed(0, 10), "m/s");
  check.finite("offset", offset);
  check.require(offset.norm() <= 1, "offset", "must be at most 1 m long");
  check.in_range("max_range", max_range, Interval::above(0, 100), "m");
}

OraclePerception::OraclePerception(const OracleParams& params) : params_(params) {
  params_.validate();
}

void OraclePerception::update(double time, std::span<const TrueObject> truth, Rng& rng) {
  if (time + 1e-12 < next_update_) return;
  // Keep a fixed camera clock (no drift with the tick length).
  const double period = 1.0 / params_.rate;
  next_update_ = (std::floor(time / period + 1e-9) + 1.0) * period;
  objects_.clear();
  for (const TrueObject& t : truth) {
    if (!t.position.allFinite() || !t.velocity.allFinite()) continue;  // nothing to see
    if (t.position.norm() > params_.max_range) continue;
    TrackedObject o;
    o.id = t.id;
    o.stamp = time;
    o.position = t.position + params_.offset;
    o.velocity = t.velocity;
    if (params_.position_noise > 0)
      for (int k = 0; k < 3; ++k) o.position[k] += rng.gaussian(0, params_.position_noise);
    if (params_.velocity_noise > 0)
      for (int k = 0; k < 3; ++k) o.velocity[k] += rng.gaussian(0, params_.velocity_noise);
    o.radius = params_.radius_known ? t.radius : -1.0;
    if (params_.radius_known && params_.shape_known) o.surface = t.surface;
    objects_.push_back(o);
  }
}

}  // namespace periskin
