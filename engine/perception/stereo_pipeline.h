// The robot's own vision (paper II-A.4, Figs. 3 and 4), on the two eye images:
//
//   1. independent motion   sparse optical flow minus the flow of the eyes' own
//                           rotation: a moving blob in both eyes seeds a track
//   2. colour tracker       a particle filter on a hue-saturation histogram per eye
//   3. stereo               the two blobs' centroids triangulated with the BELIEVED
//                           eye poses and intrinsics; bad measurements rejected
//   4. Kalman filter        position and velocity in the root frame; the radius
//                           from the blobs' size at the triangulated depth
//
// The pipeline sees only images and what the robot believes of its cameras, so
// model errors (camera extrinsics, eye encoders) become perception errors as on
// the real robot. It knows nothing of GL or of the renderer, and no OpenCV type
// appears here. One object is tracked at a time (the paper's pipeline too).
//
//   StereoPipeline eyes(params, seed);
//   eyes.process(t, {&left_image, believed_left_pose, k_left}, {&right_image, ..., k_right});
//   for (const TrackedObject& o : eyes.objects()) ...   // root frame
//   eyes.counters().rejected();                         // bad measurements so far
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "core/camera_intrinsics.h"
#include "core/image.h"
#include "core/math.h"
#include "perception/perception.h"
#include "perception/stereo_params.h"

namespace periskin {

enum class Eye { Left = 0, Right = 1 };

// One eye's image with what the robot believes of the camera that took it.
struct EyeFrame {
  const Image* image = nullptr;  // RGBA, intrinsics.width x intrinsics.height
  Iso3 pose = Iso3::Identity();  // believed camera frame in the root frame (x right, y down, z ahead)
  CameraIntrinsics intrinsics;   // believed
};

struct StereoCounters {
  std::uint64_t pairs = 0;         // stereo pairs processed
  std::uint64_t measurements = 0;  // triangulated points the filter accepted
  std::uint64_t partial_measurements = 0;  // ... of them, of a partly hidden blob's outline
  std::uint64_t unseen = 0;        // pairs during a track where an eye did not see the object
  // Rejected measurements, by reason (never passed to the filter):
  std::uint64_t rejected_non_finite = 0;
  std::uint64_t rejected_out_of_view = 0;
  std::uint64_t rejected_behind = 0;
  std::uint64_t rejected_small_disparity = 0;
  std::uint64_t rejected_reprojection = 0;
  std::uint64_t rejected_out_of_range = 0;
  std::uint64_t rejected_occluded = 0;  // the blob partly hidden (its size disagrees)
  std::uint64_t rejected_gate = 0;  // the filter's innovation gate
  // Tracks:
  std::uint64_t tracks_started = 0;
  std::uint64_t tracks_lost = 0;
  std::uint64_t seeds_grey = 0;        // a moving blob without colour (the robot's own arm)
  std::uint64_t seeds_mismatched = 0;  // the two eyes' blobs did not look alike

  std::uint64_t rejected() const {
    return rejected_non_finite + rejected_out_of_view + rejected_behind +
           rejected_small_disparity + rejected_reprojection + rejected_out_of_range +
           rejected_occluded + rejected_gate;
  }
};

// What one eye's stages found in the last pair, for the Eyes panel and the figures.
struct EyeOverlay {
  struct Flow {
    Vec2 from = Vec2::Zero(), to = Vec2::Zero();
    bool independent = false;
  };
  std::vector<Flow> flow;                 // the sparse flow (px)
  std::vector<Vec2> motion_blobs;         // centres of the moving blobs
  std::vector<Vec3> particles;            // x, y (px), weight
  bool tracking = false;                  // the colour tracker follows a track
  bool seen = false;                      // ... and saw the object in this image
  Vec2 blob = Vec2::Zero();               // the blob's centroid (px) when seen
  double blob_radius = 0;                 // px
  std::optional<Vec2> reprojected;        // the filtered 3D point through the believed camera
};

class StereoPipeline {
 public:
  explicit StereoPipeline(const StereoParams& params = {}, std::uint64_t seed = 1);
  ~StereoPipeline();
  StereoPipeline(StereoPipeline&&) noexcept;
  StereoPipeline& operator=(StereoPipeline&&) noexcept;

  // One stereo pair taken at `time` (s, increasing). Throws Error when an image is missing
  // or its size is not its intrinsics'; non-finite poses are rejected and counted.
  void process(double time, const EyeFrame& left, const EyeFrame& right);
  void reset();  // forget the track (counters kept)

  // The tracked object (root frame) at the time of the last pair: empty when there is no
  // track, or when it has not been measured for longer than filter.max_coast.
  const std::vector<TrackedObject>& objects() const { return objects_; }
  // The last triangulated point that passed the checks (before the filter), and when.
  std::optional<Vec3> last_measurement() const { return last_measurement_; }
  double last_measurement_time() const { return last_measurement_time_; }
  const StereoCounters& counters() const { return counters_; }
  // While a track is up the flow is not needed and not computed; the overlay computes the
  // last pair's on the first call (the same flow, from the images the motion stage keeps).
  const EyeOverlay& overlay(Eye eye) const;
  const StereoParams& params() const { return params_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  StereoParams params_;
  std::vector<TrackedObject> objects_;
  std::optional<Vec3> last_measurement_;
  double last_measurement_time_ = 0;
  StereoCounters counters_;
  mutable EyeOverlay overlays_[2];
  mutable bool flow_pending_[2] = {false, false};
  CameraIntrinsics last_intrinsics_[2];
};

}  // namespace periskin
