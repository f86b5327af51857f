// The parameters of the stereo pipeline's stages (no OpenCV here, so the
// simulation and scene files can hold them). Each validate() throws Error
// naming the field ("perception.stereo.<stage>.<key>").
//
//   motion     independent-motion detection (perception/independent_motion.h)
//   tracker    the colour particle filter of each eye (perception/colour_tracker.h)
//   stereo     triangulation and the rejection of bad measurements (perception/stereo_triangulation.h)
//   filter     the Kalman filter in the root frame (perception/object_filter.h)
#pragma once

namespace periskin {

struct MotionParams {
  int grid_step = 8;             // px between sampled points
  int window = 15;               // px, side of the LK window (odd)
  int pyramid_levels = 3;        // LK pyramid levels above the image
  double min_eigen = 1e-3;       // LK's minimum-eigenvalue threshold (textureless points dropped)
  // The smaller eigenvalue of a grid point's structure tensor (cv::cornerMinEigenVal, 5 x 5
  // block, of the 8-bit image) below which it is no corner and is not followed.
  double min_corner = 1e-4;
  double max_round_trip = 0.5;   // px: followed forward then back, a point must come home
  int lag = 3;                   // images between the two compared
  double residual = 1.5;         // px: flow beyond the predicted ego flow that counts as motion
  int min_points = 4;            // moving points a blob needs
  double cluster_distance = 14;  // px: moving points this close join one blob

  void validate() const;
};

struct ColourTrackerParams {
  int particles = 200;
  int hue_bins = 16;             // over OpenCV's 0..179 hue
  int saturation_bins = 8;       // over 0..255
  int min_saturation = 60;       // 0..255: below, a pixel counts as grey
  int min_value = 35;            // 0..255: below, a pixel counts as grey (too dark for a hue)
  int min_chroma = 40;           // 0..255, max - min of R, G, B: below, a pixel counts as grey
  double position_noise = 3.0;   // px, diffusion per image
  double velocity_noise = 1.0;   // px per image, diffusion of the velocity
  double sharpness = 20.0;       // likelihood exp(-sharpness * (1 - similarity))
  double min_similarity = 0.55;  // the best window must be this similar for a measurement
  double redetect_share = 0.15;  // of the particles thrown anywhere while the object is unseen
  double min_radius = 2.0;       // px: smaller blobs are not measured
  double max_radius = 100.0;     // px
  int max_unseen = 60;           // images without the object before the track is dropped
  double min_colourful = 0.5;    // share of non-grey pixels a reference region needs
  // The likelihood compares the windows' colours with the object's in a shading-tolerant
  // profile: saturation summed out (a face in shade is more saturated, a lit one less, the
  // renderer's shoulder and the bluish ambient move it by bins) and the hue smoothed over
  // its neighbouring bins, round the circle (a shaded red face's hue drifts across 0/180).
  // False compares the raw hue-saturation histograms, as before 2026-12-25: the tracker
  // lost a cube whose visible face turned into shade (ColourTracker::profile).
  bool shading_tolerant = true;
  // A blob is partly hidden when its centroid lies farther than this share of its
  // enclosing circle's radius from the circle's centre.
  double partial_shift = 0.06;

  void validate() const;
  int bins() const { return hue_bins * saturation_bins + 1; }  // + the grey bin
};

struct StereoCheckParams {
  double min_disparity = 1.0;     // px: the rays' parallax angle times f; less is too far to tell
  double max_reprojection = 3.0;  // px: the two blobs must be one point (epipolar consistency)
  double min_depth = 0.03;        // m in front of each camera
  double max_range = 3.0;         // m from the root
  double pixel_noise = 0.5;       // px, sigma of a blob centroid (the filter's measurement noise)
  // px, sigma of the centre of a partly hidden blob's enclosing circle (the outline is
  // pixel-jagged, and its cut edge may reach the circle)
  double partial_pixel_noise = 1.5;
  // The object's size from the two eyes may differ by this share, and may shrink by it from
  // its average, before the blob counts as partly hidden.
  double size_tolerance = 0.1;
  // The same for a partly hidden blob, whose size is its enclosing circle's (the cut edge's
  // anti-aliased pixels widen it a little): more than half of it must show in both eyes.
  double partial_size_tolerance = 0.2;
  // A partly hidden blob must fill this share of its enclosing circle (a half disc fills
  // 0.5, a whole one about 0.8 as its shaded rim is lost: below, about half of it is hidden).
  // 0.5 until the shading-tolerant likelihood (tracker.shading_tolerant) measured blobs that
  // fill 0.51 of their circle, whose outline centre was 2.3 cm off (StereoGLTest's ball behind
  // the arm): the raw histograms had lost them before.
  double min_partial_fill = 0.55;

  void validate() const;
};

enum class MotionModel { ConstantVelocity, ConstantAcceleration };

struct FilterParams {
  MotionModel model = MotionModel::ConstantVelocity;
  // Spectral density of the white acceleration (constant velocity) or jerk (constant
  // acceleration) that the model allows, m/s^2/sqrt(s) (m/s^3/sqrt(s)).
  double process_noise = 0.05;
  double gate = 16.27;    // squared Mahalanobis distance (chi-square, 3 dof, 99.9%)
  int max_outliers = 3;   // gated measurements in a row, then the filter restarts on the next
  // s without a measurement during which the prediction is reported, while the colour
  // trackers still follow the object. An object about to touch the arm is often hidden
  // by it in its last centimetres (it comes from the side the eyes do not see): at 5 to
  // 15 cm/s, half a second of constant-velocity prediction carries the track to the
  // contact (process_noise alone grows its sigma to about 1 cm by then), so the touch
  // finds the object it learns from.
  double max_coast = 0.5;
  double radius_smoothing = 0.2;  // weight of a new radius measurement (exponential average)

  void validate() const;
};

struct StereoParams {
  MotionParams motion;
  ColourTrackerParams tracker;
  StereoCheckParams stereo;
  FilterParams filter;
  double seed_similarity = 0.5;  // the two eyes' moving blobs must look alike to start a track

  void validate() const;
};

}  // namespace periskin
