#include "pps/original_parzen.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace periskin {

OriginalParzenEvaluator::OriginalParzenEvaluator(const PpsParams& params,
                                                 std::vector<std::uint32_t> positive,
                                                 std::vector<std::uint32_t> negative)
    : params_(params), positive_(std::move(positive)), negative_(std::move(negative)) {
  params_.validate();
  const auto n = static_cast<std::size_t>(params_.bin_count());
  if (positive_.size() != n || negative_.size() != n)
    throw Error("OriginalParzenEvaluator: expected " + std::to_string(n) + " counts per sign");
}

double OriginalParzenEvaluator::kernel_sum(double d, double ttc) const {
  const int nd = params_.d_bins;
  const int nt = params_.ttc_bins_used();
  const double wd = params_.d_bin_width();
  const double sd = params_.sigma_bins * wd;
  double sum = 0;
  if (params_.modality == Modality::D1) {
    for (int i = 0; i < nd; ++i) {
      const double p = positive_[i], n = negative_[i];
      const double f = p + n > 0 ? p / (p + n) : 0.0;
      const double u = (d - (params_.d_min + i * wd)) / sd;
      sum += f * std::exp(-0.5 * u * u) / (std::sqrt(2 * kPi) * sd);
    }
    return sum;
  }
  const double wt = params_.ttc_bin_width();
  const double st = params_.sigma_bins * wt;
  for (int i = 0; i < nd; ++i)
    for (int j = 0; j < nt; ++j) {
      const double p = positive_[i * nt + j], n = negative_[i * nt + j];
      const double f = p + n > 0 ? p / (p + n) : 0.0;
      const double u = (d - (params_.d_min + i * wd)) / sd;
      const double v = (ttc - (params_.ttc_min + j * wt)) / st;
      sum += f * std::exp(-0.5 * (u * u + v * v)) / std::sqrt(2 * kPi * sd * st);
    }
  return sum;
}

double OriginalParzenEvaluator::activation(double d, double ttc) const {
  if (d < params_.d_min || d > params_.d_max || std::isnan(d)) return 0.0;
  const bool two_d = params_.modality == Modality::D2;
  if (two_d && (ttc < params_.ttc_min || ttc > params_.ttc_max || std::isnan(ttc))) return 0.0;
  double max = 0;
  if (!two_d) {
    constexpr int kGranularity = 10;
    const double step = params_.d_bin_width() / kGranularity;
    for (int i = 0; i < params_.d_bins * kGranularity; ++i)
      max = std::max(max, kernel_sum(params_.d_min + i * step, 0.0));
  } else {
    constexpr int kGranularity = 2;
    const double sd = params_.d_bin_width() / kGranularity;
    const double st = params_.ttc_bin_width() / kGranularity;
    for (int i = 0; i < params_.d_bins * kGranularity; ++i)
      for (int j = 0; j < params_.ttc_bins * kGranularity; ++j)
        max = std::max(max, kernel_sum(params_.d_min + i * sd, params_.ttc_min + j * st));
  }
  if (max == 0) return 0.0;
  return std::min(1.0, kernel_sum(d, ttc) / max);
}

void evaluate_activations_original(const PpsParams& params,
                                   std::span<const OriginalParzenEvaluator> evaluators,
                                   const TaxelBatch& taxels,
                                   std::span<const PerceivedObject> objects, std::span<float> out) {
  const ReceptiveField rf(params);
  for (std::size_t i = 0; i < taxels.size(); ++i) {
    const int rep = taxels.representation(i);
    double best = 0;
    if (rep >= 0) {
      const TaxelFrame frame = TaxelFrame::from_pose(taxels.pose(i));
      const Vec3 normal = frame.rotation.col(2);
      for (const PerceivedObject& o : objects) {
        if (!is_finite(o)) continue;
        const Vec3 centre = point_in_taxel_frame(frame, o.position);
        // membership on the centre (receptive_field.h)
        if (!rf.contains(centre, extent_toward_skin(o, normal, params.use_object_radius)))
          continue;
        const ObjectDisplacement m =
            measure_object(frame.position, normal, o, params.use_object_radius);
        const Vec3 taxel_velocity(taxels.vx()[i], taxels.vy()[i], taxels.vz()[i]);
        const double ttc = time_to_contact(m.d, o.velocity - taxel_velocity);
        best = std::max(best, evaluators[rep].activation(m.distance, ttc));
      }
    }
    out[i] = static_cast<float>(best);
  }
}

}  // namespace periskin
