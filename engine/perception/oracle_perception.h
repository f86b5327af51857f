// The oracle: ground truth seen through an error model (camera rate, Gaussian
// noise on position and velocity, a systematic offset, radius known or not),
// the experiments of the paper's Figs. 7 and 8 on a whole body.
#pragma once

#include "perception/perception.h"

namespace periskin {

struct OracleParams {
  double rate = 30.0;           // Hz, new estimates per second (camera rate)
  double position_noise = 0.0;  // m, sigma per component
  double velocity_noise = 0.0;  // m/s, sigma per component
  Vec3 offset = Vec3::Zero();   // m, systematic error added to every position (world frame)
  bool radius_known = true;     // false: report radius -1, as the original code did
  // true (with radius_known): also report the object's surface (a cube's faces, a toy's
  // balls), so that D is measured to it; false: the radius only (the later code).
  bool shape_known = true;
  double max_range = 3.0;       // m from the root: farther objects are not seen

  // Throws Error naming the field ("perception.rate", ...) for absurd values.
  void validate() const;
};

class OraclePerception final : public Perception {
 public:
  explicit OraclePerception(const OracleParams& params = {});
  void update(double time, std::span<const TrueObject> truth, Rng& rng) override;
  const std::vector<TrackedObject>& objects() const override { return objects_; }
  std::string name() const override { return "oracle"; }
  bool knows_object_ids() const override { return true; }
  const OracleParams& params() const { return params_; }

 private:
  OracleParams params_;
  double next_update_ = 0;
  std::vector<TrackedObject> objects_;
};

}  // namespace periskin
