// Pinhole camera intrinsics with the iCub's radial-tangential distortion
// (icubEyes.ini: fx fy cx cy k1 k2 p1 p2), shared by the renderer (the GL
// projection of an eye camera) and perception (triangulation), which must not
// know each other.
//
// Camera frame: x right, y down, z forward along the optical axis (OpenCV's and
// the iCub eye frames'). Pixel coordinates: (u, v) with u to the right and v
// down, (0, 0) the CENTRE of the top-left pixel, so pixel (i, j) covers
// [i - 0.5, i + 0.5] x [j - 0.5, j + 0.5] (OpenCV's convention).
#pragma once

#include <optional>
#include <string>

#include "core/math.h"

namespace periskin {

struct CameraIntrinsics {
  // The iCub's eyes stream 320 x 240; calibrated focal lengths are about 220 px
  // (a horizontal field of view of about 72 degrees) with the principal point near the centre.
  int width = 320, height = 240;  // px
  double fx = 220, fy = 220;      // px
  double cx = 160, cy = 120;      // px
  double k1 = 0, k2 = 0;          // radial distortion
  double p1 = 0, p2 = 0;          // tangential distortion

  // Throws Error naming the field (`prefix` + ".fx", ...) for absurd values: sizes in
  // [16, 4096] px (core/limits.h), focal lengths in [1, 100000] px, the principal point
  // inside the image, distortion coefficients within +-10.
  void validate(const std::string& prefix = "camera") const;
  bool has_distortion() const { return k1 != 0 || k2 != 0 || p1 != 0 || p2 != 0; }

  // Pixel of a point in the camera frame (distortion applied); nullopt when the point is
  // not in front of the camera (z <= 0) or not finite. The pixel may lie outside the image.
  std::optional<Vec2> project(const Vec3& camera_point) const;
  // Normalised image coordinates (x / z, y / z) -> distorted normalised coordinates.
  Vec2 distort(const Vec2& normalised) const;
  // The inverse of distort() by fixed-point iteration (exact when there is no distortion).
  Vec2 undistort(const Vec2& distorted) const;
  bool in_image(const Vec2& pixel, double margin = 0) const;

  bool operator==(const CameraIntrinsics&) const = default;
};

// The two eyes' (icubEyes.ini's CAMERA_CALIBRATION_LEFT / _RIGHT).
struct StereoIntrinsics {
  CameraIntrinsics left, right;
  bool operator==(const StereoIntrinsics&) const = default;
};

}  // namespace periskin
