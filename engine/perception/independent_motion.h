// Independent-motion detection by sparse optical flow (paper II-A.4, after
// Ciliberto et al. 2011): points on a regular grid, those that sit on a corner
// (cv::cornerMinEigenVal), are followed by pyramidal Lucas-Kanade
// (cv::calcOpticalFlowPyrLK) from an earlier image to the current one and back
// (points that do not return to where they started are dropped); the flow a static world would show, given how the eye itself turned
// between the two images (its believed orientations), is subtracted; points
// whose remaining flow exceeds a threshold move on their own, and clusters of
// them (cv::partition) are the moving blobs that seed the colour tracker.
//
// The ego-motion prediction is a pure rotation: the eye also translates a little
// when the neck turns (it sits about 8 cm from the neck axes), which adds a
// parallax of a fraction of a pixel for what is more than half a metre away. Comparing with an image a few frames back (`lag`) lets the
// slow approaches of the experiments (5 cm/s, under a pixel per frame) add up.
//
// Internal to perception (OpenCV types).
#pragma once

#include <deque>
#include <vector>

#include <opencv2/core.hpp>

#include "core/camera_intrinsics.h"
#include "core/math.h"
#include "perception/stereo_params.h"

namespace periskin {


struct FlowVector {
  Vec2 from = Vec2::Zero();       // px, in the earlier image
  Vec2 to = Vec2::Zero();         // px, measured in the current image
  Vec2 predicted = Vec2::Zero();  // px, where the eye's own rotation would have taken it
  bool independent = false;       // |to - predicted| > residual
};

struct MotionBlob {
  Vec2 centre = Vec2::Zero();  // px, mean of the moving points
  cv::Rect box;                // their bounding box
  int points = 0;
};

class IndependentMotion {
 public:
  explicit IndependentMotion(const MotionParams& params = {});

  // One image: 8-bit grey, `intrinsics`' size; `eye_rotation`: the believed orientation of
  // the camera frame in the root frame. Compares with the image `lag` calls earlier.
  // The same as remember() then follow().
  void process(const cv::Mat& gray, const CameraIntrinsics& intrinsics, const Mat3& eye_rotation);
  // One image kept for later comparisons, without following anything (flow and blobs
  // cleared): while a track is up nothing needs seeding, and the flow is most of the
  // pipeline's cost.
  void remember(const cv::Mat& gray, const Mat3& eye_rotation);
  // The flow and blobs of the last image remembered against the one `lag` images before
  // it (none until there is one): the same whenever it is called, until the next image.
  void follow(const CameraIntrinsics& intrinsics);
  void reset();

  const std::vector<FlowVector>& flow() const { return flow_; }
  // Largest first; empty until `lag` images have been seen.
  const std::vector<MotionBlob>& blobs() const { return blobs_; }
  const MotionParams& params() const { return params_; }

 private:
  struct Frame {
    cv::Mat gray;
    Mat3 rotation;
  };
  MotionParams params_;
  std::deque<Frame> history_;
  std::vector<FlowVector> flow_;
  std::vector<MotionBlob> blobs_;
  cv::Mat corner_;  // scratch: the smaller structure-tensor eigenvalue per pixel
};

}  // namespace periskin
