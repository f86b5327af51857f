#include "pps/representation.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "core/limits.h"

namespace periskin {

int BinAxis::index_of(double x) const {
  if (!(x >= min && x <= max)) return -1;  // also rejects NaN
  int i = static_cast<int>((x - min) / width());
  return std::clamp(i, 0, bins - 1);
}

namespace detail {

// Gaussian weights w[p][b] = exp(-(x_p - c_b)^2 / (2 s^2) - log_scale[p]) from the
// table points x_p to the bin centres c_b. Each row is scaled by its largest raw
// weight so that a tiny sigma cannot underflow a whole row to zero; the smoothed
// curve is a ratio of two sums over the same row, which cancels the scale.
// `beyond[p]`: the same weights summed over the bins past both ends of the axis (as many
// as the kernel reaches), where no sample is ever recorded; `inside[p]`: over the bins.
struct AxisKernels {
  int points = 1;
  int bins = 1;
  std::vector<double> w;  // points x bins
  std::vector<double> beyond, inside;

  AxisKernels(const BinAxis& axis, int table_points, double sigma, int beyond_bins)
      : points(table_points), bins(axis.bins) {
    w.resize(static_cast<std::size_t>(points) * bins);
    beyond.assign(points, 0.0);
    inside.assign(points, 0.0);
    const double step = points > 1 ? (axis.max - axis.min) / (points - 1) : 0.0;
    for (int p = 0; p < points; ++p) {
      const double x = points > 1 ? axis.min + p * step : axis.centre(0);
      double best = -std::numeric_limits<double>::infinity();
      for (int b = 0; b < bins; ++b) {
        const double u = (x - axis.centre(b)) / sigma;
        best = std::max(best, -0.5 * u * u);
      }
      for (int b = 0; b < bins; ++b) {
        const double u = (x - axis.centre(b)) / sigma;
        w[static_cast<std::size_t>(p) * bins + b] = std::exp(-0.5 * u * u - best);
        inside[p] += w[static_cast<std::size_t>(p) * bins + b];
      }
      for (int k = 0; k < beyond_bins; ++k)
        for (const int b : {bins + k, -1 - k}) {
          const double u = (x - axis.centre(b)) / sigma;
          beyond[p] += std::exp(-0.5 * u * u - best);
        }
    }
  }
};

}  // namespace detail

namespace {

// Bins past the end of an axis that the kernel still reaches (4 sigmas).
int bins_beyond(double sigma_bins) {
  return static_cast<int>(std::ceil(4.0 * sigma_bins)) + 1;
}

// Table points per axis: `per_sigma` points per kernel sigma, at least 2 per bin,
// and not more than `max_points` in all.
int table_points(int bins, double sigma_bins, int per_sigma, int max_points) {
  int per_bin = static_cast<int>(std::ceil(per_sigma / sigma_bins));
  per_bin = std::clamp(per_bin, 2, 64);
  while (per_bin > 1 && static_cast<long>(bins) * per_bin + 1 > max_points) --per_bin;
  return bins * per_bin + 1;
}

}  // namespace

Representation::Representation(const PpsParams& params) : params_(params) {
  params_.validate();
  d_axis_ = {params_.d_min, params_.d_max, params_.d_bins};
  if (params_.modality == Modality::D2)
    ttc_axis_ = {params_.ttc_min, params_.ttc_max, params_.ttc_bins};
  else
    ttc_axis_ = {params_.ttc_min, params_.ttc_max, 1};
  const int n = params_.bin_count();
  positive_.assign(n, 0);
  negative_.assign(n, 0);

  const bool two_d = params_.modality == Modality::D2;
  int dp = table_points(d_axis_.bins, params_.sigma_bins, two_d ? 4 : 8, two_d ? 2048 : 1 << 16);
  int tp = two_d ? table_points(ttc_axis_.bins, params_.sigma_bins, 4, 512) : 1;
  // The grid's size bounds the memory of every representation and the time of every
  // refresh: past the cap, the finer axis gets fewer points per bin.
  while (static_cast<long>(dp) * tp > limits::kMaxTablePoints2D) {
    const int d_per_bin = (dp - 1) / d_axis_.bins, t_per_bin = (tp - 1) / ttc_axis_.bins;
    if (d_per_bin >= t_per_bin && d_per_bin > 2)
      dp = d_axis_.bins * (d_per_bin - 1) + 1;
    else if (t_per_bin > 2)
      tp = ttc_axis_.bins * (t_per_bin - 1) + 1;
    else
      break;
  }
  const int beyond = bins_beyond(params_.sigma_bins);
  d_kernels_ = std::make_shared<detail::AxisKernels>(d_axis_, dp,
                                                     params_.sigma_bins * d_axis_.width(), beyond);
  ttc_kernels_ = std::make_shared<detail::AxisKernels>(
      ttc_axis_, tp, params_.sigma_bins * ttc_axis_.width(), two_d ? beyond : 0);

  table_.d_min = d_axis_.min;
  table_.d_max = d_axis_.max;
  table_.d_points = dp;
  table_.d_scale = (dp - 1) / (d_axis_.max - d_axis_.min);
  table_.t_min = ttc_axis_.min;
  table_.t_max = ttc_axis_.max;
  table_.t_points = tp;
  table_.t_scale = tp > 1 ? (tp - 1) / (ttc_axis_.max - ttc_axis_.min) : 0.0;
  table_.values.assign(static_cast<std::size_t>(dp) * tp, 0.0f);
  rebuild();
}

int Representation::bin_index(double d, double ttc) const {
  const int i = d_axis_.index_of(d);
  if (i < 0) return -1;
  if (params_.modality == Modality::D1) return i;
  const int j = ttc_axis_.index_of(ttc);
  if (j < 0) return -1;
  return i * ttc_axis_.bins + j;
}

std::uint64_t Representation::total_samples() const {
  std::uint64_t s = 0;
  for (std::size_t i = 0; i < positive_.size(); ++i)
    s += std::uint64_t{positive_[i]} + negative_[i];
  return s;
}

double Representation::frequency(int bin) const {
  const double p = positive_[bin], n = negative_[bin];
  const double total = p + n;
  if (total < std::max(1, params_.min_bin_samples)) return 0.0;
  return p / total;
}

std::vector<double> Representation::frequencies() const {
  std::vector<double> f(positive_.size());
  for (int b = 0; b < bin_count(); ++b) f[b] = frequency(b);
  return f;
}

bool Representation::add_sample(double d, double ttc, bool positive) {
  const int b = bin_index(d, ttc);
  if (b < 0) return false;
  auto& c = positive ? positive_[b] : negative_[b];
  if (c == std::numeric_limits<std::uint32_t>::max()) return false;
  ++c;
  rebuild();
  return true;
}

int Representation::add_samples(std::span<const LearningSample> samples) {
  int counted = 0;
  for (const auto& s : samples) {
    const int b = bin_index(s.distance, s.ttc);
    if (b < 0) continue;
    auto& c = s.positive ? positive_[b] : negative_[b];
    if (c == std::numeric_limits<std::uint32_t>::max()) continue;
    ++c;
    ++counted;
  }
  if (counted > 0) rebuild();
  return counted;
}

void Representation::set_counts(std::vector<std::uint32_t> positive,
                                std::vector<std::uint32_t> negative) {
  const auto n = static_cast<std::size_t>(bin_count());
  if (positive.size() != n || negative.size() != n)
    throw Error("expected " + std::to_string(n) + " positive and negative counts, got " +
                std::to_string(positive.size()) + " and " + std::to_string(negative.size()));
  positive_ = std::move(positive);
  negative_ = std::move(negative);
  rebuild();
}

void Representation::clear() {
  std::fill(positive_.begin(), positive_.end(), 0u);
  std::fill(negative_.begin(), negative_.end(), 0u);
  rebuild();
}

namespace {
// Gap (in kernel sigmas) from x to the interval [lo, hi] of a sampled bin.
double gap_in_sigmas(double x, double lo, double hi, double sigma) {
  const double g = x < lo ? lo - x : (x > hi ? x - hi : 0.0);
  return g / sigma;
}
}  // namespace

void Representation::rebuild() {
  f_ = frequencies();
  const auto& kd = *d_kernels_;
  const auto& kt = *ttc_kernels_;
  const int nd = d_axis_.bins, nt = ttc_axis_.bins;
  const int pd = kd.points, pt = kt.points;
  const int min_samples = std::max(1, params_.min_bin_samples);
  std::vector<std::uint8_t> sampled(static_cast<std::size_t>(nd) * nt);
  std::vector<int> sampled_bins;
  for (int b = 0; b < nd * nt; ++b) {
    sampled[b] = positive_[b] + std::uint64_t{negative_[b]} >= static_cast<std::uint64_t>(min_samples);
    if (sampled[b]) sampled_bins.push_back(b);
  }
  if (sampled_bins.empty()) {
    std::fill(table_.values.begin(), table_.values.end(), 0.0f);
    peak_ = 0.0;
    return;
  }

  // Separable kernels, the TTC axis first: tmp_num[i][q] = sum_j s_ij f_ij kt[q][j] and
  // tmp_den[i][q] = sum_j s_ij kt[q][j] (s = sampled), then the D axis.
  std::vector<double> tmp_num(static_cast<std::size_t>(nd) * pt), tmp_den(tmp_num.size());
  for (int i = 0; i < nd; ++i)
    for (int q = 0; q < pt; ++q) {
      double sn = 0, sd = 0;
      for (int j = 0; j < nt; ++j) {
        const int b = i * nt + j;
        if (!sampled[b]) continue;
        const double k = kt.w[static_cast<std::size_t>(q) * nt + j];
        sn += f_[b] * k;
        sd += k;
      }
      tmp_num[static_cast<std::size_t>(i) * pt + q] = sn;
      tmp_den[static_cast<std::size_t>(i) * pt + q] = sd;
    }
  const double sigma_d = params_.sigma_bins * d_axis_.width();
  const double sigma_t = params_.sigma_bins * ttc_axis_.width();
  const bool two_d = params_.modality == Modality::D2;
  const double step_d = (d_axis_.max - d_axis_.min) / (pd - 1);
  const double step_t = pt > 1 ? (ttc_axis_.max - ttc_axis_.min) / (pt - 1) : 0.0;
  std::vector<double> curve(static_cast<std::size_t>(pd) * pt);
  double peak = 0.0;
  for (int p = 0; p < pd; ++p)
    for (int q = 0; q < pt; ++q) {
      double num = 0, den = 0;
      for (int i = 0; i < nd; ++i) {
        const double k = kd.w[static_cast<std::size_t>(p) * nd + i];
        num += k * tmp_num[static_cast<std::size_t>(i) * pt + q];
        den += k * tmp_den[static_cast<std::size_t>(i) * pt + q];
      }
      // Past the ends of each axis nothing is ever recorded (the field ends at the end
      // of the D range): those bins count as f = 0, as in the original's kernel sum.
      den += kd.beyond[p] * (kt.inside[q] + kt.beyond[q]) + kd.inside[p] * kt.beyond[q];
      const double x = d_axis_.min + p * step_d;
      const double y = ttc_axis_.min + q * step_t;
      const double v = den > 0 ? num / den * reach_of_data(x, y, sampled_bins, sigma_d, sigma_t, two_d)
                               : 0.0;
      curve[static_cast<std::size_t>(p) * pt + q] = v;
      peak = std::max(peak, v);
    }
  if (params_.normalisation == Normalisation::Probability) {
    for (std::size_t k = 0; k < curve.size(); ++k)
      table_.values[k] = static_cast<float>(std::clamp(curve[k], 0.0, 1.0));
    peak_ = 1.0;
    return;
  }
  peak_ = peak;
  for (std::size_t k = 0; k < curve.size(); ++k)
    table_.values[k] = peak > 0 ? static_cast<float>(std::clamp(curve[k] / peak, 0.0, 1.0)) : 0.0f;
}

double Representation::reach_of_data(double d, double ttc, const std::vector<int>& sampled_bins,
                                     double sigma_d, double sigma_t, bool two_d) const {
  const int nt = ttc_axis_.bins;
  double best = std::numeric_limits<double>::infinity();
  for (int b : sampled_bins) {
    const int i = b / nt, j = b % nt;
    const double gd = gap_in_sigmas(d, d_axis_.left_edge(i), d_axis_.left_edge(i + 1), sigma_d);
    const double gt = two_d ? gap_in_sigmas(ttc, ttc_axis_.left_edge(j), ttc_axis_.left_edge(j + 1),
                                            sigma_t)
                            : 0.0;
    best = std::min(best, gd * gd + gt * gt);
    if (best == 0.0) break;
  }
  return std::exp(-0.5 * best);
}

double Representation::activation(double d, double ttc) const {
  if (!(d >= table_.d_min && d <= table_.d_max)) return 0.0;
  if (params_.modality == Modality::D1) return table_.lookup_1d(d);
  if (!(ttc >= table_.t_min && ttc <= table_.t_max)) return 0.0;
  return table_.lookup_2d(d, ttc);
}

double Representation::smoothed(double d, double ttc) const {
  if (!(d >= d_axis_.min && d <= d_axis_.max)) return 0.0;
  const bool two_d = params_.modality == Modality::D2;
  if (two_d && !(ttc >= ttc_axis_.min && ttc <= ttc_axis_.max)) return 0.0;
  const int nd = d_axis_.bins, nt = ttc_axis_.bins;
  const double sd = params_.sigma_bins * d_axis_.width();
  const double st = params_.sigma_bins * ttc_axis_.width();
  const int min_samples = std::max(1, params_.min_bin_samples);
  std::vector<int> sampled_bins;
  for (int b = 0; b < nd * nt; ++b)
    if (positive_[b] + std::uint64_t{negative_[b]} >= static_cast<std::uint64_t>(min_samples))
      sampled_bins.push_back(b);
  if (sampled_bins.empty()) return 0.0;
  const auto exponent = [&](int i, int j) {
    const double u = (d - d_axis_.centre(i)) / sd;
    const double w = two_d ? (ttc - ttc_axis_.centre(j)) / st : 0.0;
    return -0.5 * (u * u + w * w);
  };
  // Scaled by the largest kernel value so that a tiny sigma cannot underflow the sums.
  double best = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < nd; ++i)
    for (int j = 0; j < nt; ++j) best = std::max(best, exponent(i, j));
  double num = 0, den = 0;
  for (int b : sampled_bins) {
    const double k = std::exp(exponent(b / nt, b % nt) - best);
    num += f_[b] * k;
    den += k;
  }
  // The bins past both ends of each axis: f = 0 (nothing is ever recorded there).
  const int beyond = bins_beyond(params_.sigma_bins);
  const int t_beyond = two_d ? beyond : 0;
  for (int i = -beyond; i < nd + beyond; ++i)
    for (int j = -t_beyond; j < nt + t_beyond; ++j)
      if (i < 0 || i >= nd || j < 0 || j >= nt) den += std::exp(exponent(i, j) - best);
  const double v = den > 0 ? num / den * reach_of_data(d, ttc, sampled_bins, sd, st, two_d) : 0.0;
  if (params_.normalisation == Normalisation::Probability) return std::clamp(v, 0.0, 1.0);
  return peak_ > 0 ? std::min(1.0, v / peak_) : 0.0;
}

namespace {
PpsParams with_modality(PpsParams p, Modality m) {
  p.modality = m;
  return p;
}
}  // namespace

Representation1D::Representation1D(PpsParams params)
    : Representation(with_modality(std::move(params), Modality::D1)) {}

Representation2D::Representation2D(PpsParams params)
    : Representation(with_modality(std::move(params), Modality::D2)) {}

}  // namespace periskin
