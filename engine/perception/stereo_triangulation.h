// Stereo triangulation of one blob seen by both eyes (cv::triangulatePoints)
// with the projection matrices of the BELIEVED eye poses and intrinsics, and
// the checks that keep bad measurements out of the filter: non-finite input,
// a blob cut by the image edge (out of view), a point behind either camera, a
// parallax too small to give depth, two blobs that are not one point (large
// reprojection error), a point beyond the range. (Whether a blob is partly
// hidden, the pipeline judges from its size in both eyes: StereoReject::Occluded.)
//
// Internal to perception.
#pragma once

#include "core/camera_intrinsics.h"
#include "core/math.h"
#include "perception/stereo_params.h"

namespace periskin {

enum class StereoReject {
  None,
  NonFinite,       // NaN or Inf in a pixel, a pose or the result
  OutOfView,       // a blob outside the image or cut by its edge
  BehindCamera,    // the point is not in front of both eyes
  SmallDisparity,  // the rays are (nearly) parallel: depth unknown
  Reprojection,    // the two blobs do not belong to one 3D point
  OutOfRange,      // farther from the root than max_range
  Occluded,        // the blob is partly hidden: its size differs between the eyes, or shrank
};
const char* to_string(StereoReject r);

struct StereoView {
  Vec2 pixel = Vec2::Zero();  // the blob's centroid (distorted pixels, as measured)
  bool touches_border = false;
  Iso3 pose = Iso3::Identity();  // believed camera frame in the root frame
  CameraIntrinsics intrinsics;
};

struct StereoPoint {
  StereoReject reject = StereoReject::None;
  Vec3 position = Vec3::Zero();      // root frame, m
  double depth_left = 0, depth_right = 0;  // m along each optical axis
  double disparity = 0;              // px: parallax angle times the mean focal length
  double reprojection = 0;           // px, the larger of the two eyes'
  Mat3 covariance = Mat3::Identity();  // m^2, from pixel_noise through the stereo geometry
};

StereoPoint triangulate(const StereoView& left, const StereoView& right,
                        const StereoCheckParams& params);

}  // namespace periskin
