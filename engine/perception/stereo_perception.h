// The stereo pipeline as a Perception source: it never looks at the simulation's
// objects, only at the pairs of eye images the host renders for it (at the camera
// rate, at exactly the simulated times it asks for) with the robot's BELIEVED eye
// poses and intrinsics.
//
//   StereoPerception eyes(params, seed);
//   if (auto due = eyes.images_due(); due && *due <= now)    // the host, with GL
//     eyes.take_images({*due, &left, &right, believed_left, believed_right, kl, kr});
//   eyes.objects();                                          // root frame
#pragma once

#include <cstdint>
#include <optional>

#include "perception/perception.h"
#include "perception/stereo_pipeline.h"

namespace periskin {

struct StereoPerceptionParams {
  double rate = 30.0;  // Hz, eye images per second (the iCub's cameras)
  StereoParams pipeline;

  // Throws Error naming the field ("perception.rate", "perception.stereo....").
  void validate() const;
};

class StereoPerception final : public Perception {
 public:
  explicit StereoPerception(const StereoPerceptionParams& params = {}, std::uint64_t seed = 1);

  // The simulation's objects are not looked at; a pair that was due and never came
  // (no host renders, or it skipped one) is counted and the clock moves on.
  void update(double time, std::span<const TrueObject> truth, Rng& rng) override;
  const std::vector<TrackedObject>& objects() const override { return pipeline_.objects(); }
  std::string name() const override { return "stereo"; }

  // The simulated time of the next pair it needs (always: the eyes never close).
  std::optional<double> images_due() const override { return next_due_; }
  // A pair (its stamp should be the due time; a late or early one is used all the same).
  void take_images(const EyeImages& images) override;

  const StereoPipeline& pipeline() const { return pipeline_; }
  const StereoPerceptionParams& params() const { return params_; }
  std::uint64_t missed_pairs() const { return missed_; }
  std::uint64_t pairs() const { return pairs_; }

 private:
  double period() const { return 1.0 / params_.rate; }
  StereoPerceptionParams params_;
  StereoPipeline pipeline_;
  double next_due_ = 0;
  std::uint64_t missed_ = 0, pairs_ = 0;
  bool started_ = false;  // the camera clock runs from the first update
};

}  // namespace periskin
