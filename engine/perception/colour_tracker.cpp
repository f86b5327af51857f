#include "perception/colour_tracker.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "core/validation.h"

namespace periskin {

void ColourTrackerParams::validate() const {
  const FieldCheck check("perception.stereo.tracker");
  check.count("particles", particles, 10, 5000);
  check.count("hue_bins", hue_bins, 2, 30);
  check.count("saturation_bins", saturation_bins, 1, 8);
  check.count("min_saturation", min_saturation, 0, 250);
  check.count("min_value", min_value, 0, 250);
  check.count("min_chroma", min_chroma, 0, 250);
  check.in_range("position_noise", position_noise, Interval::closed(0, 50), "px");
  check.in_range("velocity_noise", velocity_noise, Interval::closed(0, 20), "px");
  check.in_range("sharpness", sharpness, Interval::closed(0.1, 1000));
  check.in_range("min_similarity", min_similarity, Interval::closed(0, 1));
  check.in_range("redetect_share", redetect_share, Interval::closed(0, 0.9));
  check.in_range("min_radius", min_radius, Interval::closed(0.5, 50), "px");
  check.in_range("max_radius", max_radius, Interval::closed(std::max(min_radius, 0.5), 1000), "px");
  check.count("max_unseen", max_unseen, 1, 10000);
  check.in_range("min_colourful", min_colourful, Interval::closed(0, 1));
  check.in_range("partial_shift", partial_shift, Interval::closed(0, 1));
}

ColourTracker::ColourTracker(const ColourTrackerParams& params, std::uint64_t seed)
    : params_(params), rng_(seed == 0 ? 0x9e3779b97f4a7c15ULL : seed) {
  params_.validate();
}

void ColourTracker::bin_image(const cv::Mat& rgba, cv::Mat& bins) const {
  cv::Mat hsv;
  cv::cvtColor(rgba, hsv, cv::COLOR_RGBA2RGB);
  cv::cvtColor(hsv, hsv, cv::COLOR_RGB2HSV);  // H 0..179, S and V 0..255
  bins.create(rgba.size(), CV_8UC1);
  const int grey = params_.bins() - 1;
  const int hb = params_.hue_bins, sb = params_.saturation_bins;
  const int s0 = params_.min_saturation, v0 = params_.min_value;
  const int c0 = params_.min_chroma * 255;
  for (int y = 0; y < hsv.rows; ++y) {
    const cv::Vec3b* in = hsv.ptr<cv::Vec3b>(y);
    std::uint8_t* out = bins.ptr<std::uint8_t>(y);
    for (int x = 0; x < hsv.cols; ++x) {
      const int h = in[x][0], s = in[x][1], v = in[x][2];
      // Chroma (max - min of R, G, B) is S * V / 255: dark greys have a high saturation
      // but no colour to speak of.
      if (s < s0 || v < v0 || s * v < c0) {
        out[x] = std::uint8_t(grey);
        continue;
      }
      const int hi = std::min(hb - 1, h * hb / 180);
      const int si = std::min(sb - 1, (s - s0) * sb / (256 - s0));
      out[x] = std::uint8_t(hi * sb + si);
    }
  }
}

std::optional<cv::Mat> ColourTracker::reference_histogram(const cv::Mat& bins, const Vec2& centre,
                                                          double radius) const {
  if (!centre.allFinite() || !std::isfinite(radius) || radius < params_.min_radius) return {};
  cv::Mat hist = cv::Mat::zeros(1, params_.bins(), CV_32F);
  const int grey = params_.bins() - 1;
  const double r2 = radius * radius;
  int total = 0, colourful = 0;
  const int x0 = std::max(0, int(std::floor(centre.x() - radius)));
  const int x1 = std::min(bins.cols - 1, int(std::ceil(centre.x() + radius)));
  const int y0 = std::max(0, int(std::floor(centre.y() - radius)));
  const int y1 = std::min(bins.rows - 1, int(std::ceil(centre.y() + radius)));
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const double dx = x - centre.x(), dy = y - centre.y();
      if (dx * dx + dy * dy > r2) continue;
      const int b = bins.at<std::uint8_t>(y, x);
      hist.at<float>(0, b) += 1;
      ++total;
      if (b != grey) ++colourful;
    }
  if (total == 0 || colourful < params_.min_colourful * total) return {};
  hist /= double(total);
  return hist;
}

std::optional<ColourRegion> ColourTracker::colour_region(const cv::Mat& bins,
                                                         const cv::Rect& box) const {
  const cv::Rect r = box & cv::Rect(0, 0, bins.cols, bins.rows);
  if (r.width < 2 || r.height < 2) return {};
  const std::uint8_t grey = std::uint8_t(params_.bins() - 1);
  cv::Mat mask;
  cv::compare(bins(r), cv::Scalar(grey), mask, cv::CMP_NE);
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  int best = 0, best_area = 0;
  for (int c = 1; c < n; ++c) {
    const int a = stats.at<int>(c, cv::CC_STAT_AREA);
    if (a > best_area) {
      best = c;
      best_area = a;
    }
  }
  if (best == 0) return {};
  ColourRegion out;
  out.radius = std::sqrt(best_area / kPi);
  if (out.radius < params_.min_radius) return {};
  out.centre = Vec2(centroids.at<double>(best, 0) + r.x, centroids.at<double>(best, 1) + r.y);
  return out;
}

namespace {
// Bhattacharyya coefficient of two histograms of the same size (0..1). OpenCV's
// Bhattacharyya "distance" is sqrt(1 - coefficient); it normalises both itself.
double bhattacharyya(const cv::Mat& a, const cv::Mat& b) {
  const double d = cv::compareHist(a, b, cv::HISTCMP_BHATTACHARYYA);
  return std::isfinite(d) ? std::clamp(1.0 - d * d, 0.0, 1.0) : 0.0;
}

// The hue profile of per-bin counts (hue-major, saturation-minor, the grey bin last) into
// `out` (hue_bins + 1).
void hue_profile(const float* counts, int hue_bins, int saturation_bins, float* out) {
  float summed[32];  // hue_bins is at most 30 (ColourTrackerParams::validate)
  for (int h = 0; h < hue_bins; ++h) {
    float s = 0;
    for (int k = 0; k < saturation_bins; ++k) s += counts[h * saturation_bins + k];
    summed[h] = s;
  }
  for (int h = 0; h < hue_bins; ++h)
    out[h] = 0.5f * summed[h] + 0.25f * (summed[(h + hue_bins - 1) % hue_bins] +
                                         summed[(h + 1) % hue_bins]);
  out[hue_bins] = counts[hue_bins * saturation_bins];
}
}  // namespace

cv::Mat ColourTracker::profile(const cv::Mat& histogram) const {
  if (!params_.shading_tolerant) return histogram;
  cv::Mat h;
  histogram.convertTo(h, CV_32F);
  h = h.reshape(1, 1);
  if (h.cols != params_.bins())
    throw Error("a colour histogram has " + std::to_string(h.cols) + " bins, the tracker " +
                std::to_string(params_.bins()));
  cv::Mat out(1, params_.hue_bins + 1, CV_32F);
  hue_profile(h.ptr<float>(0), params_.hue_bins, params_.saturation_bins, out.ptr<float>(0));
  return out;
}

double ColourTracker::similarity(const cv::Mat& a, const cv::Mat& b) const {
  return bhattacharyya(profile(a), profile(b));
}

void ColourTracker::start(const cv::Mat& reference, const Vec2& centre, double radius) {
  reference_ = reference.clone();
  reference_profile_ = profile(reference_).clone();
  // The object's colours: its bins and their neighbours in hue and saturation (shading
  // moves a pixel's saturation, the hue of a small blob spreads a little).
  const int hb = params_.hue_bins, sb = params_.saturation_bins;
  const int grey = params_.bins() - 1;
  double peak = 0;
  for (int b = 0; b < grey; ++b) peak = std::max(peak, double(reference_.at<float>(0, b)));
  object_bins_.assign(std::size_t(params_.bins()), 0.0f);
  for (int b = 0; b < grey; ++b) {
    if (reference_.at<float>(0, b) < 0.02 * peak) continue;
    const int h = b / sb, s = b % sb;
    for (int dh = -1; dh <= 1; ++dh)
      for (int ds = -1; ds <= 1; ++ds) {
        const int hh = (h + dh + hb) % hb, ss = s + ds;
        if (ss >= 0 && ss < sb) object_bins_[std::size_t(hh * sb + ss)] = 1.0f;
      }
  }
  radius_ = std::clamp(radius, params_.min_radius, params_.max_radius);
  estimate_ = centre;
  velocity_ = Vec2::Zero();
  particles_.assign(std::size_t(params_.particles), Particle{});
  for (Particle& p : particles_) {
    p.x = float(centre.x() + rng_.gaussian(params_.position_noise));
    p.y = float(centre.y() + rng_.gaussian(params_.position_noise));
    p.weight = 1.0f / float(params_.particles);
  }
  unseen_ = 0;
  tracking_ = true;
}

void ColourTracker::stop() {
  tracking_ = false;
  particles_.clear();
  unseen_ = 0;
}

double ColourTracker::window_similarity(const cv::Mat& bins, float x, float y, float r,
                                        std::vector<float>& counts) const {
  const int x0 = std::max(0, int(std::floor(x - r))), x1 = std::min(bins.cols - 1, int(x + r));
  const int y0 = std::max(0, int(std::floor(y - r))), y1 = std::min(bins.rows - 1, int(y + r));
  if (x1 < x0 || y1 < y0) return 0;
  // Windows mostly off the image say little: they must hold a quarter of their area.
  const double area = double(x1 - x0 + 1) * double(y1 - y0 + 1);
  if (area < 0.25 * (2 * r) * (2 * r)) return 0;
  // About 16 x 16 samples whatever the size.
  const int step = std::max(1, int(2 * r / 16));
  std::fill(counts.begin(), counts.end(), 0.0f);
  for (int yy = y0; yy <= y1; yy += step) {
    const std::uint8_t* row = bins.ptr<std::uint8_t>(yy);
    for (int xx = x0; xx <= x1; xx += step) counts[row[xx]] += 1.0f;
  }
  if (!params_.shading_tolerant) {
    const cv::Mat hist(1, int(counts.size()), CV_32F, counts.data());
    return bhattacharyya(hist, reference_);
  }
  float folded[33];
  hue_profile(counts.data(), params_.hue_bins, params_.saturation_bins, folded);
  const cv::Mat hist(1, params_.hue_bins + 1, CV_32F, folded);
  return bhattacharyya(hist, reference_profile_);
}

std::optional<ColourMeasurement> ColourTracker::segment(const cv::Mat& bins,
                                                        const Vec2& around) const {
  double half = std::max(3.0 * radius_, 12.0);
  for (int attempt = 0; attempt < 3; ++attempt, half *= 2) {
    const int x0 = std::max(0, int(std::floor(around.x() - half)));
    const int y0 = std::max(0, int(std::floor(around.y() - half)));
    const int x1 = std::min(bins.cols, int(std::ceil(around.x() + half)) + 1);
    const int y1 = std::min(bins.rows, int(std::ceil(around.y() + half)) + 1);
    if (x1 - x0 < 3 || y1 - y0 < 3) return {};
    const cv::Rect box(x0, y0, x1 - x0, y1 - y0);
    cv::Mat mask(box.size(), CV_8UC1);
    for (int y = 0; y < box.height; ++y) {
      const std::uint8_t* in = bins.ptr<std::uint8_t>(y + y0) + x0;
      std::uint8_t* out = mask.ptr<std::uint8_t>(y);
      for (int x = 0; x < box.width; ++x) out[x] = object_bins_[in[x]] > 0 ? 255 : 0;
    }
    cv::Mat labels, stats, centroids;
    const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
    // The component under the estimate, else the largest one near it.
    const int ax = int(std::lround(around.x())) - x0, ay = int(std::lround(around.y())) - y0;
    int best = 0;
    if (ax >= 0 && ay >= 0 && ax < box.width && ay < box.height) best = labels.at<int>(ay, ax);
    if (best == 0) {
      int best_area = 0;
      const double reach2 = 4 * radius_ * radius_ + 16;
      for (int c = 1; c < n; ++c) {
        const double dx = centroids.at<double>(c, 0) + x0 - around.x();
        const double dy = centroids.at<double>(c, 1) + y0 - around.y();
        const int a = stats.at<int>(c, cv::CC_STAT_AREA);
        if (dx * dx + dy * dy <= reach2 && a > best_area) {
          best = c;
          best_area = a;
        }
      }
    }
    if (best == 0) return {};
    const int area = stats.at<int>(best, cv::CC_STAT_AREA);
    const int bx = stats.at<int>(best, cv::CC_STAT_LEFT) + x0;
    const int by = stats.at<int>(best, cv::CC_STAT_TOP) + y0;
    const int bw = stats.at<int>(best, cv::CC_STAT_WIDTH);
    const int bh = stats.at<int>(best, cv::CC_STAT_HEIGHT);
    const bool at_image_edge = bx == 0 || by == 0 || bx + bw == bins.cols || by + bh == bins.rows;
    const bool at_window_edge = (bx == x0 && x0 > 0) || (by == y0 && y0 > 0) ||
                                (bx + bw == x1 && x1 < bins.cols) ||
                                (by + bh == y1 && y1 < bins.rows);
    if (at_window_edge && attempt < 2) continue;  // larger than we thought: look wider
    ColourMeasurement m;
    m.radius = std::sqrt(area / kPi);
    if (m.radius < params_.min_radius || m.radius > params_.max_radius) return {};
    m.centre = Vec2(centroids.at<double>(best, 0) + x0, centroids.at<double>(best, 1) + y0);
    m.touches_border = at_image_edge;
    // Something in front cuts the blob: its area centroid moves toward the visible part
    // (a pixel of disparity is centimetres of depth), away from the centre of the
    // smallest circle around it, and its area shrinks from what it was. Either flags
    // the measurement as partial (the pipeline does not triangulate it).
    cv::Mat component = labels == best;
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(component, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
    std::vector<cv::Point> outline;
    for (const auto& c : contours) outline.insert(outline.end(), c.begin(), c.end());
    if (outline.size() >= 3) {
      cv::Point2f centre;
      float radius = 0;
      cv::minEnclosingCircle(outline, centre, radius);
      // The outline runs through the centres of the edge pixels: half a pixel inside.
      m.circle_centre = Vec2(centre.x + x0, centre.y + y0);
      m.circle_radius = double(radius) + 0.5;
      m.partial = (m.circle_centre - m.centre).norm() > params_.partial_shift * m.circle_radius;
      m.fill = area / (kPi * m.circle_radius * m.circle_radius);
    }
    return m;
  }
  return {};
}

void ColourTracker::resample() {
  // Systematic resampling: one uniform draw, evenly spaced pointers.
  const std::size_t n = particles_.size();
  double total = 0;
  for (const Particle& p : particles_) total += p.weight;
  if (!(total > 0)) {
    for (Particle& p : particles_) p.weight = 1.0f / float(n);
    return;
  }
  std::vector<Particle> next;
  next.reserve(n);
  const double step = total / double(n);
  double pointer = rng_.uniform(0.0, step);
  double cumulative = particles_[0].weight;
  std::size_t i = 0;
  for (std::size_t k = 0; k < n; ++k) {
    while (cumulative < pointer && i + 1 < n) cumulative += particles_[++i].weight;
    next.push_back(particles_[i]);
    next.back().weight = 1.0f / float(n);
    pointer += step;
  }
  particles_ = std::move(next);
}

std::optional<ColourMeasurement> ColourTracker::update(const cv::Mat& bins) {
  if (!tracking_) return {};
  const float r = float(radius_);
  // Unseen: wider steps every image, and some particles anywhere.
  const double spread = std::min(params_.position_noise * (1.0 + 0.5 * unseen_), 40.0);
  const int thrown = unseen_ > 0 ? int(params_.redetect_share * double(particles_.size())) : 0;
  std::vector<float> counts(std::size_t(params_.bins()));
  double best_similarity = -1;
  std::size_t best_index = 0;
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    Particle& p = particles_[i];
    if (int(i) < thrown) {
      p.x = float(rng_.uniform(0.0, double(bins.cols)));
      p.y = float(rng_.uniform(0.0, double(bins.rows)));
    } else {
      p.vx += float(rng_.gaussian(params_.velocity_noise));
      p.vy += float(rng_.gaussian(params_.velocity_noise));
      p.x += p.vx + float(rng_.gaussian(spread));
      p.y += p.vy + float(rng_.gaussian(spread));
    }
    const double s = window_similarity(bins, p.x, p.y, r, counts);
    p.weight = float(std::exp(-params_.sharpness * (1.0 - s)));
    if (s > best_similarity) {
      best_similarity = s;
      best_index = i;
    }
  }
  // The estimate: the weighted mean of the particles around the best one (the thrown
  // particles make the cloud multimodal while the object is unseen).
  const Particle& best = particles_[best_index];
  double sw = 0, sx = 0, sy = 0, svx = 0, svy = 0;
  for (const Particle& p : particles_) {
    const float dx = p.x - best.x, dy = p.y - best.y;
    if (dx * dx + dy * dy > 2.25f * r * r) continue;
    sw += p.weight;
    sx += p.weight * p.x;
    sy += p.weight * p.y;
    svx += p.weight * p.vx;
    svy += p.weight * p.vy;
  }
  if (sw > 0) {
    estimate_ = Vec2(sx / sw, sy / sw);
    velocity_ = Vec2(svx / sw, svy / sw);
  } else {
    estimate_ += velocity_;
  }

  std::optional<ColourMeasurement> m;
  if (best_similarity >= params_.min_similarity) m = segment(bins, estimate_);

  if (m) {
    // After it was out of sight its size may have changed: it starts again from here.
    if (unseen_ > 0) radius_ = m->radius;
    m->similarity = best_similarity;
    estimate_ = m->centre;
    // A partial blob moves the size slowly (its size is not the object's).
    const double a = m->partial ? 0.1 : 0.3;
    radius_ = std::clamp((1 - a) * radius_ + a * m->radius, params_.min_radius, params_.max_radius);
    unseen_ = 0;
  } else {
    ++unseen_;
  }
  resample();
  if (unseen_ > params_.max_unseen) stop();
  return m;
}

}  // namespace periskin
