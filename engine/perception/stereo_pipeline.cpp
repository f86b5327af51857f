#include "perception/stereo_pipeline.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "core/validation.h"
#include "perception/colour_tracker.h"
#include "perception/cv_bridge.h"
#include "perception/independent_motion.h"
#include "perception/object_filter.h"
#include "perception/stereo_triangulation.h"

namespace periskin {

void StereoParams::validate() const {
  motion.validate();
  tracker.validate();
  stereo.validate();
  filter.validate();
  FieldCheck("perception.stereo")
      .in_range("seed_similarity", seed_similarity, Interval::closed(0, 1));
}

namespace {
// A seed's colour sample: the inner part of the coloured region (its rim mixes with
// the background).
constexpr double kSeedRadiusShare = 0.7;
}  // namespace

struct StereoPipeline::Impl {
  struct EyeStages {
    IndependentMotion motion;
    ColourTracker tracker;
    cv::Mat gray, bins;
    std::optional<ColourMeasurement> seen;
  };
  std::array<EyeStages, 2> eyes;
  ObjectFilter filter;
  int track_id = 0;
  double radius = -1;  // m, smoothed; negative until measured

  Impl(const StereoParams& p, std::uint64_t seed)
      : eyes{EyeStages{IndependentMotion(p.motion), ColourTracker(p.tracker, 2 * seed + 1), {}, {},
                       {}},
             EyeStages{IndependentMotion(p.motion), ColourTracker(p.tracker, 2 * seed + 2), {}, {},
                       {}}},
        filter(p.filter) {}
};

StereoPipeline::StereoPipeline(const StereoParams& params, std::uint64_t seed)
    : params_(params) {
  params_.validate();
  impl_ = std::make_unique<Impl>(params_, seed);
}

StereoPipeline::~StereoPipeline() = default;
StereoPipeline::StereoPipeline(StereoPipeline&&) noexcept = default;
StereoPipeline& StereoPipeline::operator=(StereoPipeline&&) noexcept = default;

void StereoPipeline::reset() {
  for (auto& e : impl_->eyes) {
    e.motion.reset();
    e.tracker.stop();
  }
  impl_->filter.reset();
  impl_->radius = -1;
  objects_.clear();
  last_measurement_.reset();
  flow_pending_[0] = flow_pending_[1] = false;
}

namespace {
void copy_motion(const IndependentMotion& motion, EyeOverlay& o) {
  o.flow.clear();
  for (const FlowVector& f : motion.flow()) o.flow.push_back({f.from, f.to, f.independent});
  o.motion_blobs.clear();
  for (const MotionBlob& b : motion.blobs()) o.motion_blobs.push_back(b.centre);
}
}  // namespace

const EyeOverlay& StereoPipeline::overlay(Eye eye) const {
  const int i = static_cast<int>(eye);
  if (flow_pending_[i]) {
    IndependentMotion& motion = impl_->eyes[std::size_t(i)].motion;
    motion.follow(last_intrinsics_[i]);
    copy_motion(motion, overlays_[i]);
    flow_pending_[i] = false;
  }
  return overlays_[i];
}

void StereoPipeline::process(double time, const EyeFrame& left, const EyeFrame& right) {
  const EyeFrame* frames[2] = {&left, &right};
  for (int i = 0; i < 2; ++i) {
    const EyeFrame& f = *frames[i];
    const char* name = i == 0 ? "left" : "right";
    if (!f.image) throw Error(std::string("no ") + name + " eye image");
    f.intrinsics.validate(std::string("perception.") + name + "_camera");
    if (f.image->width != f.intrinsics.width || f.image->height != f.intrinsics.height ||
        f.image->rgba.size() != std::size_t(f.image->width) * std::size_t(f.image->height) * 4)
      throw Error(std::string("the ") + name + " eye image is " + std::to_string(f.image->width) +
                  "x" + std::to_string(f.image->height) + ", its camera's intrinsics say " +
                  std::to_string(f.intrinsics.width) + "x" + std::to_string(f.intrinsics.height));
  }
  ++counters_.pairs;
  Impl& im = *impl_;
  if (!left.pose.matrix().allFinite() || !right.pose.matrix().allFinite() ||
      !std::isfinite(time)) {
    // Nothing can be related to the root frame: the pair is dropped whole.
    ++counters_.rejected_non_finite;
    return;
  }

  // ---- 1. motion and colour bins, per eye --------------------------------------------------
  // Motion only seeds a track (the paper's pipeline too): while both colour trackers follow
  // one, the image is kept for later comparisons and no flow is computed (the flow is most
  // of the pipeline's cost; the Eyes panel shows none meanwhile).
  const bool tracking = im.eyes[0].tracker.tracking() && im.eyes[1].tracker.tracking();
  for (int i = 0; i < 2; ++i) {
    Impl::EyeStages& e = im.eyes[std::size_t(i)];
    const cv::Mat rgba = rgba_header(*frames[i]->image);
    cv::cvtColor(rgba, e.gray, cv::COLOR_RGBA2GRAY);
    if (tracking)
      e.motion.remember(e.gray, frames[i]->pose.linear());
    else
      e.motion.process(e.gray, frames[i]->intrinsics, frames[i]->pose.linear());
    e.tracker.bin_image(rgba, e.bins);
  }

  // ---- seeding: a coloured moving blob in both eyes that look alike ------------------------
  if (!tracking) {
    for (auto& e : im.eyes) e.tracker.stop();
    const auto& bl = im.eyes[0].motion.blobs();
    const auto& br = im.eyes[1].motion.blobs();
    if (!bl.empty() && !br.empty()) {
      // Motion says where, colour says what: the largest coloured region inside the moving
      // blob's box (its moving points include the background the object uncovers).
      struct Seed {
        ColourRegion region;
        cv::Mat histogram;
      };
      auto seed = [&](Impl::EyeStages& e, const MotionBlob& b) -> std::optional<Seed> {
        const auto region = e.tracker.colour_region(e.bins, b.box);
        if (!region) return std::nullopt;
        auto h = e.tracker.reference_histogram(e.bins, region->centre,
                                               kSeedRadiusShare * region->radius);
        if (!h) return std::nullopt;
        return Seed{*region, *h};
      };
      const auto sl = seed(im.eyes[0], bl.front());
      const auto sr = seed(im.eyes[1], br.front());
      if (!sl || !sr) {
        ++counters_.seeds_grey;
      } else if (im.eyes[0].tracker.similarity(sl->histogram, sr->histogram) <
                 params_.seed_similarity) {
        ++counters_.seeds_mismatched;
      } else {
        const cv::Mat reference = 0.5 * (sl->histogram + sr->histogram);
        im.eyes[0].tracker.start(reference, sl->region.centre, sl->region.radius);
        im.eyes[1].tracker.start(reference, sr->region.centre, sr->region.radius);
        im.filter.reset();
        im.radius = -1;
        ++im.track_id;
        ++counters_.tracks_started;
      }
    }
  }

  // ---- 2. colour trackers ------------------------------------------------------------------
  bool both_seen = true;
  for (auto& e : im.eyes) {
    e.seen = e.tracker.update(e.bins);
    both_seen = both_seen && e.seen.has_value();
  }
  const bool lost = !im.eyes[0].tracker.tracking() || !im.eyes[1].tracker.tracking();
  if (tracking && lost) {
    for (auto& e : im.eyes) e.tracker.stop();
    im.filter.reset();
    ++counters_.tracks_lost;
  }

  // ---- 3. stereo and 4. filter -------------------------------------------------------------
  if (!lost && !both_seen) ++counters_.unseen;
  if (!lost && both_seen) {
    // A blob cut by something in front (the arm it is about to touch) has its area
    // centroid pulled toward the visible part; while more than half of it shows, the
    // smallest circle around it is still the object's outline, and its centre is used.
    // Whether that is so, the checks below tell (how much of its circle the blob fills,
    // the circle's size in both eyes and against the object's).
    const bool partial = im.eyes[0].seen->partial || im.eyes[1].seen->partial;
    auto centre_of = [](const ColourMeasurement& m) {
      return m.partial ? m.circle_centre : m.centre;
    };
    StereoView views[2];
    for (int i = 0; i < 2; ++i) {
      views[i].pixel = centre_of(*im.eyes[std::size_t(i)].seen);
      views[i].touches_border = im.eyes[std::size_t(i)].seen->touches_border;
      views[i].pose = frames[i]->pose;
      views[i].intrinsics = frames[i]->intrinsics;
    }
    StereoPoint p = triangulate(views[0], views[1], params_.stereo);
    switch (p.reject) {
      case StereoReject::None:
        break;
      case StereoReject::NonFinite:
        ++counters_.rejected_non_finite;
        break;
      case StereoReject::OutOfView:
        ++counters_.rejected_out_of_view;
        break;
      case StereoReject::BehindCamera:
        ++counters_.rejected_behind;
        break;
      case StereoReject::SmallDisparity:
        ++counters_.rejected_small_disparity;
        break;
      case StereoReject::Reprojection:
        ++counters_.rejected_reprojection;
        break;
      case StereoReject::OutOfRange:
        ++counters_.rejected_out_of_range;
        break;
      case StereoReject::Occluded:
        break;  // triangulate() never says so: the sizes are compared below
    }
    // The object's size as each eye sees it (its blob's angular radius at its distance):
    // a blob partly hidden (behind an arm, cut by the hand) is smaller in one eye than in
    // the other, or than it was, and its centroid is off; it is not measured.
    double size[2] = {0, 0};
    if (p.reject == StereoReject::None) {
      for (int i = 0; i < 2; ++i) {
        const CameraIntrinsics& k = frames[i]->intrinsics;
        const double f = 0.5 * (k.fx + k.fy);
        const double distance = (p.position - frames[i]->pose.translation()).norm();
        const ColourMeasurement& m = *im.eyes[std::size_t(i)].seen;
        size[i] = distance * std::sin(std::atan((partial ? m.circle_radius : m.radius) / f));
      }
      const double small = std::min(size[0], size[1]), large = std::max(size[0], size[1]);
      const double tolerance =
          partial ? params_.stereo.partial_size_tolerance : params_.stereo.size_tolerance;
      const bool disagree = small < (1 - tolerance) * large;
      const bool shrank = im.radius > 0 && 0.5 * (small + large) < (1 - tolerance) * im.radius;
      // Less than half of it showing, the circle is no longer the object's outline.
      const bool too_little = partial && std::min(im.eyes[0].seen->fill, im.eyes[1].seen->fill) <
                                             params_.stereo.min_partial_fill;
      if (disagree || shrank || too_little) {
        ++counters_.rejected_occluded;
        p.reject = StereoReject::Occluded;
      } else if (partial) {
        const double scale = params_.stereo.partial_pixel_noise / params_.stereo.pixel_noise;
        p.covariance *= scale * scale;
      }
    }
    if (p.reject == StereoReject::None) {
      // After a long gap the old state says nothing: start again where it is now.
      if (im.filter.started() && time - im.filter.last_update() > params_.filter.max_coast)
        im.filter.reset();
      const ObjectFilter::Update u = im.filter.update(time, p.position, p.covariance);
      if (u == ObjectFilter::Update::Gated) {
        ++counters_.rejected_gate;
      } else {
        ++counters_.measurements;
        last_measurement_ = p.position;
        last_measurement_time_ = time;
        if (partial) {
          // Its enclosing circle is not the object's size: the radius is kept.
          ++counters_.partial_measurements;
        } else {
          const double r = 0.5 * (size[0] + size[1]);
          const double a = params_.filter.radius_smoothing;
          im.radius = im.radius < 0 ? r : (1 - a) * im.radius + a * r;
        }
      }
    }
  }

  // ---- what the robot believes ------------------------------------------------------------
  objects_.clear();
  if (im.filter.started() && time - im.filter.last_update() <= params_.filter.max_coast) {
    TrackedObject o;
    o.id = im.track_id;
    o.position = im.filter.position(time);
    o.velocity = im.filter.velocity(time);
    o.radius = im.radius;
    o.stamp = time;
    if (o.position.allFinite() && o.velocity.allFinite()) objects_.push_back(o);
  }

  // ---- overlays ---------------------------------------------------------------------------
  for (int i = 0; i < 2; ++i) {
    const Impl::EyeStages& e = im.eyes[std::size_t(i)];
    EyeOverlay& o = overlays_[i];
    flow_pending_[i] = tracking;
    last_intrinsics_[i] = frames[i]->intrinsics;
    copy_motion(e.motion, o);
    o.particles.clear();
    for (const Particle& p : e.tracker.particles())
      o.particles.emplace_back(double(p.x), double(p.y), double(p.weight));
    o.tracking = e.tracker.tracking();
    o.seen = e.seen.has_value();
    o.blob = e.seen ? e.seen->centre : e.tracker.estimate();
    o.blob_radius = e.seen ? e.seen->radius : e.tracker.radius();
    o.reprojected.reset();
    if (!objects_.empty()) {
      const Vec3 c = frames[i]->pose.inverse() * objects_.front().position;
      o.reprojected = frames[i]->intrinsics.project(c);
    }
  }
}

}  // namespace periskin
