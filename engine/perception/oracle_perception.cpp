#include "perception/oracle_perception.h"

#include <cmath>

#include "core/error.h"

namespace periskin {

void OracleParams::validate() const {
  auto check = [](bool ok, const char* field, const std::string& what) {
    if (!ok) throw Error(what, {"", 0, 0, std::string("perception.") + field});
  };
  check(std::isfinite(rate) && rate >= 1 && rate <= 1000, "rate", "must be in [1, 1000] Hz");
  check(std::isfinite(position_noise) && position_noise >= 0 && position_noise <= 1,
        "position_noise", "must be in [0, 1] m");
  check(std::isfinite(velocity_noise) && velocity_noise >= 0 && velocity_noise <= 10,
        "velocity_noise", "must be in [0, 10] m/s");
  check(offset.allFinite() && offset.norm() <= 1, "offset", "must be finite and at most 1 m long");
  check(std::isfinite(max_range) && max_range > 0 && max_range <= 100, "max_range",
        "must be in (0, 100] m");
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
