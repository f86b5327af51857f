// The 2D colour tracker of one eye (paper II-A.4, after Tikhanoff et al. 2013):
// a particle filter whose likelihood compares the hue-saturation histogram of
// a window around each particle with the object's reference histogram
// (Bhattacharyya coefficient, cv::compareHist), followed by a segmentation of
// the object's colours around the estimate that measures the blob's centroid
// (sub-pixel) and size (cv::connectedComponentsWithStats).
//
// Shading changes a face's saturation and moves a dark red face's hue across 0/180 (the
// bluish ambient): the likelihood compares a shading-tolerant profile of the histograms
// (ColourTracker::profile), so a cube that turns a face into shade is still found.
//
// Pixels too grey or too dark to have a reliable hue (the robot's body, the
// background, deep shade) fall in one "grey" bin. The object is lost while no
// window resembles it (an occlusion): the particles keep their velocities and
// spread wider every image, and a share of them is thrown anywhere in the image,
// so the object is found again where it reappears.
//
// Internal to perception (OpenCV types).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include "core/math.h"
#include "perception/stereo_params.h"

namespace periskin {


struct Particle {
  float x = 0, y = 0;    // px
  float vx = 0, vy = 0;  // px per image
  float weight = 0;
};

// What one image says about the object.
struct ColourMeasurement {
  Vec2 centre = Vec2::Zero();  // px, centroid of the segmented blob
  double radius = 0;           // px, of the disc with the blob's area
  double similarity = 0;       // Bhattacharyya coefficient of the best window, 0..1
  bool touches_border = false; // the blob reaches the image edge: its centroid is biased
  // The smallest circle around the blob (px). The blob is partly hidden (`partial`) when
  // the circle's centre and the centroid disagree.
  Vec2 circle_centre = Vec2::Zero();
  double circle_radius = 0;
  bool partial = false;
  double fill = 1;  // the blob's area over its enclosing circle's: near 1 when whole
};

// A coloured region of an image: where a moving blob's colour is.
struct ColourRegion {
  Vec2 centre = Vec2::Zero();  // px, centroid
  double radius = 0;           // px, of the disc with its area
};

class ColourTracker {
 public:
  ColourTracker(const ColourTrackerParams& params, std::uint64_t seed);

  // Per-pixel bin indices (CV_8UC1) of an RGBA image, for histogram() and update().
  void bin_image(const cv::Mat& rgba, cv::Mat& bins) const;
  // The normalised histogram (1 x bins(), CV_32F) of the pixels of `bins` inside the disc;
  // nullopt when fewer than min_colourful of them have a colour (a grey region).
  std::optional<cv::Mat> reference_histogram(const cv::Mat& bins, const Vec2& centre,
                                             double radius) const;
  // The largest connected region of non-grey pixels inside `box` (clipped to the image);
  // nullopt when there is none of at least min_radius.
  std::optional<ColourRegion> colour_region(const cv::Mat& bins, const cv::Rect& box) const;
  // Similarity (Bhattacharyya coefficient, 0..1) of two histograms (1 x bins(), CV_32F), as
  // the likelihood compares them: of their profiles.
  double similarity(const cv::Mat& a, const cv::Mat& b) const;
  // What the likelihood compares of a histogram (1 x bins(), CV_32F): with shading_tolerant,
  // its hue profile (1 x hue_bins + 1: saturation summed out, each hue bin smoothed with
  // its two neighbours by 1/4, 1/2, 1/4 round the hue circle, the grey bin last); else
  // the histogram itself.
  cv::Mat profile(const cv::Mat& histogram) const;

  // A new track from a reference histogram at a position.
  void start(const cv::Mat& reference, const Vec2& centre, double radius);
  void stop();
  bool tracking() const { return tracking_; }

  // One image (bin indices from bin_image). A measurement when the object is seen.
  std::optional<ColourMeasurement> update(const cv::Mat& bins);

  int unseen() const { return unseen_; }  // images since the object was last seen
  Vec2 estimate() const { return estimate_; }  // px, also while unseen (predicted)
  double radius() const { return radius_; }    // px
  const std::vector<Particle>& particles() const { return particles_; }
  const cv::Mat& reference() const { return reference_; }
  const ColourTrackerParams& params() const { return params_; }

 private:
  double window_similarity(const cv::Mat& bins, float x, float y, float r,
                           std::vector<float>& scratch) const;
  std::optional<ColourMeasurement> segment(const cv::Mat& bins, const Vec2& around) const;
  void resample();

  ColourTrackerParams params_;
  cv::RNG rng_;
  bool tracking_ = false;
  cv::Mat reference_;
  cv::Mat reference_profile_;  // profile(reference_)
  std::vector<float> object_bins_;  // per bin: 1 when the bin is part of the object's colours
  std::vector<Particle> particles_;
  Vec2 estimate_ = Vec2::Zero();
  Vec2 velocity_ = Vec2::Zero();  // px per image
  double radius_ = 10;
  int unseen_ = 0;
};

}  // namespace periskin
