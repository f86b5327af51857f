// One taxel's learned representation of the space around it: per-bin counts of
// positive and negative examples, the frequency f = pos / (pos + neg) (paper
// eq. 2), and the Parzen-window smoothed curve (eqs. 3-4) precomputed into a
// lookup table whenever the counts change.
//
// [SECTION] BinAxis            equal bins over a closed range
// [SECTION] ActivationTable    the smoothed curve on a regular grid (hot-path view)
// [SECTION] Representation     counts, f, smoothing, activation (1D or 2D)
// [SECTION] Representation1D / Representation2D   typed conveniences
//
// Smoothing (paper eqs. 3-4): Gaussian kernels at the bin CENTRES (the original
// code put them at the left edges), sigma = PpsParams::sigma_bins bin widths per
// axis, averaged over the SAMPLED bins only (those holding at least
// max(1, min_bin_samples) samples):
//
//   s(x) = [sum_b K(x - c_b) f_b / (sum_b K(x - c_b) + sum_e K(x - c_e))] * exp(-g(x)^2 / 2),
//
// b over the sampled bins, e over the bins past both ends of each axis (as far as the
// kernel reaches), where nothing is ever recorded and which count as f = 0 as in the
// original's kernel sum, so that the curve falls off toward the ends of the range (an
// object entering the field at its far end meets a rising activation, not a step);
// g(x) is the distance, in kernel sigmas, from x to the nearest sampled bin.
// Inside the data the curve is the kernel-weighted average of f, with no pull
// toward 0 from the empty bins beyond the data's edge (every learning trajectory
// ends at contact, so the bins nearer than the contact are empty: counting them as
// f = 0, as the original's kernel sum did, moved a +8 cm offset's peak to +10 cm);
// beyond the data it falls off like the kernel, to 0 where the data do not reach.
// Normalisation::Probability keeps s as it is, a probability of contact in [0, 1];
// Normalisation::PeakOne (the original code's) divides it by its maximum, so the
// curve peaks at 1 whatever the data say and the threshold 0.4 means "40% of this
// taxel's own peak" (README, "Two meanings of 0.4"). Queries interpolate the table
// linearly (bilinearly in 2D) and never re-evaluate the kernel sum; the table is
// fine enough (8 points per sigma in 1D, 4 in 2D) that it stays within about 0.01 of
// the exact curve (smoothed()).
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "pps/params.h"

namespace periskin {

// ---- [SECTION] BinAxis -------------------------------------------------------------------------
struct BinAxis {
  double min = 0.0;
  double max = 1.0;
  int bins = 1;

  double width() const { return (max - min) / bins; }
  double centre(int i) const { return min + (i + 0.5) * width(); }
  double left_edge(int i) const { return min + i * width(); }
  // The bin holding x, or -1 when x is outside [min, max] or not finite. x == max
  // belongs to the last bin (the original code indexed one past the end there).
  int index_of(double x) const;
};

// ---- [SECTION] ActivationTable -----------------------------------------------------------------
// values[id * t_points + it] is the curve at (d_min + id / d_scale, t_min + it / t_scale).
struct ActivationTable {
  std::vector<float> values;
  double d_min = 0, d_max = 0, d_scale = 0;  // scale = 1 / grid step
  int d_points = 0;
  double t_min = 0, t_max = 0, t_scale = 0;
  int t_points = 1;  // 1 in 1D

  // The interpolated curve; the caller has checked that d (and t) are in range.
  double lookup_1d(double d) const {
    const double u = (d - d_min) * d_scale;
    int i = static_cast<int>(u);
    if (i > d_points - 2) i = d_points - 2;
    const double a = u - i;
    return values[i] + a * (values[i + 1] - values[i]);
  }
  double lookup_2d(double d, double t) const {
    const double u = (d - d_min) * d_scale;
    const double w = (t - t_min) * t_scale;
    int i = static_cast<int>(u);
    int j = static_cast<int>(w);
    if (i > d_points - 2) i = d_points - 2;
    if (j > t_points - 2) j = t_points - 2;
    const double a = u - i, b = w - j;
    const float* r0 = &values[static_cast<std::size_t>(i) * t_points + j];
    const float* r1 = r0 + t_points;
    const double v0 = r0[0] + b * (r0[1] - r0[0]);
    const double v1 = r1[0] + b * (r1[1] - r1[0]);
    return v0 + a * (v1 - v0);
  }
};

// One learning example: a sample of D (and TTC) that becomes a positive or negative count.
struct LearningSample {
  double distance = 0;
  double ttc = 0;
  bool positive = false;
};

namespace detail {
struct AxisKernels;  // Gaussian weights from table points to bin centres (shared between copies)
}

// ---- [SECTION] Representation ------------------------------------------------------------------
class Representation {
 public:
  // Throws Error when params do not validate.
  explicit Representation(const PpsParams& params);

  const PpsParams& params() const { return params_; }
  Modality modality() const { return params_.modality; }
  const BinAxis& d_axis() const { return d_axis_; }
  const BinAxis& ttc_axis() const { return ttc_axis_; }  // one bin in 1D
  int bin_count() const { return static_cast<int>(positive_.size()); }

  // Row-major bin index (D rows x TTC columns, as in the .ini files), -1 when out of range.
  // 1D ignores ttc.
  int bin_index(double d, double ttc = 0.0) const;

  const std::vector<std::uint32_t>& positive_counts() const { return positive_; }
  const std::vector<std::uint32_t>& negative_counts() const { return negative_; }
  std::uint64_t total_samples() const;
  // f of one bin: pos / (pos + neg), 0 when the bin holds fewer than
  // max(1, min_bin_samples) samples.
  double frequency(int bin) const;
  std::vector<double> frequencies() const;

  // Counts one sample and refreshes the table. False (nothing changes) when the
  // sample is out of range or not finite.
  bool add_sample(double d, double ttc, bool positive);
  // Counts many samples and refreshes the table once. Returns how many were counted.
  int add_samples(std::span<const LearningSample> samples);
  // Replaces the counts (e.g. from a file). Throws Error when a size is not bin_count().
  void set_counts(std::vector<std::uint32_t> positive, std::vector<std::uint32_t> negative);
  void clear();

  // The smoothed activation in [0, 1] from the table; 0 outside the range. 1D ignores ttc.
  double activation(double d, double ttc = 0.0) const;
  // The same curve evaluated exactly from the kernel sum (slow: tests and plots).
  double smoothed(double d, double ttc = 0.0) const;
  const ActivationTable& table() const { return table_; }

 private:
  void rebuild();
  // exp(-g^2 / 2), g the distance in kernel sigmas from (d, ttc) to the nearest sampled bin.
  double reach_of_data(double d, double ttc, const std::vector<int>& sampled_bins, double sigma_d,
                       double sigma_t, bool two_d) const;

  PpsParams params_;
  BinAxis d_axis_, ttc_axis_;
  std::vector<std::uint32_t> positive_, negative_;
  std::vector<double> f_;  // frequencies, refreshed with the table
  std::shared_ptr<const detail::AxisKernels> d_kernels_, ttc_kernels_;
  double peak_ = 0.0;  // PeakOne: maximum of the smoothed curve over the table grid
  ActivationTable table_;
};

// ---- [SECTION] Representation1D / Representation2D ---------------------------------------------
// A Representation whose modality is fixed, with the natural signatures.
class Representation1D : public Representation {
 public:
  explicit Representation1D(PpsParams params = {});
  using Representation::activation;
  using Representation::add_sample;
  double activation(double d) const { return Representation::activation(d, 0.0); }
  bool add_sample(double d, bool positive) { return Representation::add_sample(d, 0.0, positive); }
};

class Representation2D : public Representation {
 public:
  explicit Representation2D(PpsParams params = PpsParams::two_dimensional());
};

}  // namespace periskin
