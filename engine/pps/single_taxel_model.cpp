#include "pps/single_taxel_model.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "core/limits.h"
#include "core/rng.h"
#include "core/validation.h"
#include "pps/event_learner.h"
#include "pps/part_representation.h"
#include "pps/text_support.h"

namespace periskin {

PpsParams SingleTaxelConfig::effective_params() const {
  PpsParams p = pps;
  p.modality = Modality::D1;
  p.d_bins = bins;
  p.sigma_bins = sigma_bins;
  return p;
}

void SingleTaxelConfig::validate() const {
  const FieldCheck check("experiment");
  check.count("events", events, 1, 10'000'000);
  check.count("trials", trials, 1, 10'000);
  check.count("bins", bins, 1, limits::kMaxDBins1D);
  check.in_range("sigma", sigma_bins, Interval::closed(1e-3, 100.0), "bin widths");
  check.in_range("offset", offset, Interval::closed(-1.0, 1.0), "m");
  check.in_range("pos_noise", position_noise, Interval::closed(0.0, 1.0), "m");
  check.in_range("vel_noise", velocity_noise, Interval::closed(0.0, 10.0), "m/s");
  check.in_range("taxel_radius", taxel_radius, Interval::closed(0.0, 1.0), "m");
  check.in_range("positive_radius", positive_radius, Interval::closed(1e-6, 1.0), "m");
  check.count("neighbours", neighbours, 0, 12);
  check.in_range("neighbour_distance", neighbour_distance, Interval::closed(0.0, 2.0), "m");
  check.in_range("landing_sigma", landing_sigma, Interval::closed(0.0, 2.0), "m");
  check.in_range("speed_min", speed_min, Interval::closed(1e-4, 100.0), "m/s");
  check.in_range("speed_max", speed_max, Interval::closed(speed_min, 100.0), "m/s");
  check.in_range("start_half_width", start_half_width, Interval::closed(0.0, 10.0), "m");
  check.in_range("start_z_min", start_z_min, Interval::closed(1e-3, 10.0), "m");
  check.in_range("start_z_max", start_z_max, Interval::closed(start_z_min, 10.0), "m");
  effective_params().validate({"", 0, 0, ""});
}

namespace {

struct Model {
  std::vector<TaxelPose> poses;  // central first
  std::vector<Vec3> centres;
};

Model make_model(const SingleTaxelConfig& c) {
  Model m;
  m.centres.push_back(Vec3::Zero());
  for (int k = 0; k < c.neighbours; ++k) {
    const double a = 2 * kPi * k / c.neighbours;
    m.centres.emplace_back(c.neighbour_distance * std::cos(a), c.neighbour_distance * std::sin(a),
                           0);
  }
  for (const Vec3& p : m.centres) m.poses.push_back({p, Vec3::UnitZ()});
  return m;
}

// The virtual taxel a landing point touches, or -1.
int touched_taxel(const Model& m, const Vec3& landing, double radius) {
  int best = -1;
  double best_d = std::numeric_limits<double>::infinity();
  for (int k = 0; k < static_cast<int>(m.centres.size()); ++k) {
    const double d = (landing - m.centres[k]).norm();
    if (d <= radius && d < best_d) {
      best = k;
      best_d = d;
    }
  }
  return best;
}

SingleTaxelTrial run_trial(const SingleTaxelConfig& c, const Model& model, const PpsParams& params,
                           const std::vector<double>& grid, std::uint64_t trial) {
  const Rng base(c.seed);
  Rng paths = base.fork(2 * trial);      // the same trajectories with and without noise,
  Rng noise = base.fork(2 * trial + 1);  // so that noisy and clean runs compare directly

  std::vector<int> mapping(model.centres.size());
  std::vector<int> ids(model.centres.size());
  for (std::size_t k = 0; k < ids.size(); ++k) mapping[k] = ids[k] = static_cast<int>(k);
  PartRepresentation part("single_taxel", params, mapping, ids);
  PartLearner learner(part);

  SingleTaxelTrial t;
  const long long max_fired =
      c.count_contacts_only ? static_cast<long long>(c.events) * 10000 : c.events;
  int counted = 0;
  for (long long e = 0; e < max_fired && counted < c.events; ++e) {
    const Vec3 start(paths.uniform(-c.start_half_width, c.start_half_width),
                     paths.uniform(-c.start_half_width, c.start_half_width),
                     paths.uniform(c.start_z_min, c.start_z_max));
    const double lx = paths.gaussian(0.0, c.landing_sigma);
    const double ly = paths.gaussian(0.0, c.landing_sigma);
    const Vec3 landing(lx, ly, 0.0);
    const double speed = paths.uniform(c.speed_min, c.speed_max);
    const Vec3 path = landing - start;
    const double length = path.norm();
    const Vec3 velocity = path / length * speed;
    const double duration = length / speed;
    ++t.fired;
    const int touched = touched_taxel(model, landing, c.positive_radius);
    if (touched >= 0) ++t.contacts;
    if (touched == 0) ++t.central_contacts;
    if (!c.count_contacts_only || touched >= 0) ++counted;

    learner.clear();
    const int object_id = static_cast<int>(e % 1000000);
    const int steps = static_cast<int>(std::floor(duration / c.pps.sample_step + 1e-9));
    for (int k = 0; k <= steps; ++k) {
      const double time = k * c.pps.sample_step;
      PerceivedObject measured;
      measured.id = object_id;
      measured.position = start + velocity * time + Vec3(0, 0, c.offset);
      measured.velocity = velocity;
      if (c.position_noise > 0)
        for (int a = 0; a < 3; ++a) measured.position[a] += noise.gaussian(0.0, c.position_noise);
      if (c.velocity_noise > 0)
        for (int a = 0; a < 3; ++a) measured.velocity[a] += noise.gaussian(0.0, c.velocity_noise);
      const PerceivedObject one[1] = {measured};
      learner.observe(time, model.poses, one);
    }
    if (touched >= 0) {
      const int touched_ids[1] = {touched};
      learner.learn_contact(duration, object_id, touched_ids, part);
    }
  }
  t.rejected = static_cast<int>(learner.rejected_non_finite());
  const Representation& central = part.representation(0);
  t.positive = central.positive_counts();
  t.negative = central.negative_counts();
  t.frequency = central.frequencies();
  t.curve.reserve(grid.size());
  for (double d : grid) t.curve.push_back(central.activation(d));
  return t;
}

void mean_std(const std::vector<std::vector<double>>& rows, std::vector<double>& mean,
              std::vector<double>& sd) {
  const std::size_t n = rows.empty() ? 0 : rows[0].size();
  mean.assign(n, 0.0);
  sd.assign(n, 0.0);
  if (rows.empty()) return;
  for (const auto& r : rows)
    for (std::size_t i = 0; i < n; ++i) mean[i] += r[i];
  for (auto& v : mean) v /= static_cast<double>(rows.size());
  if (rows.size() < 2) return;
  for (const auto& r : rows)
    for (std::size_t i = 0; i < n; ++i) sd[i] += (r[i] - mean[i]) * (r[i] - mean[i]);
  for (auto& v : sd) v = std::sqrt(v / static_cast<double>(rows.size() - 1));  // sample std
}

}  // namespace

SingleTaxelResult run_single_taxel(const SingleTaxelConfig& config,
                                   const std::function<void(int, int)>& progress) {
  config.validate();
  const PpsParams params = config.effective_params();
  const Model model = make_model(config);

  SingleTaxelResult r;
  r.config = config;
  const BinAxis axis{params.d_min, params.d_max, params.d_bins};
  for (int b = 0; b < params.d_bins; ++b) r.bin_centres.push_back(axis.centre(b));
  const int grid_points = static_cast<int>(std::lround((params.d_max - params.d_min) / 0.001)) + 1;
  for (int g = 0; g < grid_points; ++g)  // the last point is exactly d_max (inside the range)
    r.grid.push_back(g + 1 == grid_points
                         ? params.d_max
                         : params.d_min + (params.d_max - params.d_min) * g / (grid_points - 1));

  for (int trial = 0; trial < config.trials; ++trial) {
    r.trials.push_back(run_trial(config, model, params, r.grid, static_cast<std::uint64_t>(trial)));
    if (progress) progress(trial + 1, config.trials);
  }
  std::vector<std::vector<double>> curves, freqs;
  for (const auto& t : r.trials) {
    curves.push_back(t.curve);
    freqs.push_back(t.frequency);
  }
  mean_std(curves, r.mean_curve, r.std_curve);
  mean_std(freqs, r.mean_frequency, r.std_frequency);
  return r;
}

double peak_position(const std::vector<double>& grid, const std::vector<double>& curve) {
  if (grid.empty() || grid.size() != curve.size()) return std::numeric_limits<double>::quiet_NaN();
  const auto it = std::max_element(curve.begin(), curve.end());
  return grid[static_cast<std::size_t>(it - curve.begin())];
}

double rms_difference(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size() || a.empty()) return std::numeric_limits<double>::quiet_NaN();
  double s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(s / static_cast<double>(a.size()));
}

double mean_spread(const SingleTaxelResult& r) {
  if (r.std_curve.empty()) return 0.0;
  double s = 0;
  for (double v : r.std_curve) s += v;
  return s / static_cast<double>(r.std_curve.size());
}

double max_spread(const SingleTaxelResult& r) {
  return r.std_curve.empty() ? 0.0 : *std::max_element(r.std_curve.begin(), r.std_curve.end());
}

PpsParams paper_model_params() {
  PpsParams p;  // the default curve: peak one, as the paper's figures
  p.rf.preset = RfPreset::Custom;  // the Monte Carlo model's cone (single_taxel_model.h)
  return p;
}

std::vector<PaperConfiguration> paper_configurations(std::uint64_t seed) {
  std::vector<PaperConfiguration> out;
  const auto fmt = [](double v) {
    std::string s = std::to_string(v);
    s.erase(s.find_last_not_of('0') + 1);
    if (!s.empty() && s.back() == '.') s.pop_back();
    return s;
  };
  for (int bins : {8, 48})
    for (double sigma : {4.0, 0.25}) {
      PaperConfiguration p;
      p.figure = "6";
      p.key = "fig6_bins" + std::to_string(bins) + "_sigma" + (sigma == 4.0 ? "4" : "0.25");
      p.title = "nbins = " + std::to_string(bins) + ", sigma = " + fmt(sigma) + " bin widths";
      p.config.pps = paper_model_params();
      p.config.events = 100;
      p.config.bins = bins;
      p.config.sigma_bins = sigma;
      p.config.seed = seed;
      out.push_back(p);
    }
  for (double offset : {-0.08, 0.08}) {
    PaperConfiguration p;
    p.figure = "7";
    p.key = offset < 0 ? "fig7_offset_minus8cm" : "fig7_offset_plus8cm";
    p.title = std::string(offset < 0 ? "-8" : "+8") + " cm systematic error";
    p.config.pps = paper_model_params();
    p.config.events = 100;
    p.config.trials = 10;
    p.config.offset = offset;
    p.config.seed = seed + 1;
    out.push_back(p);
    // The same with the 2015 robot code's wider field, for comparison (report.md).
    PaperConfiguration o = p;
    o.figure = "7o";
    o.key += "_original_rf";
    o.title += ", the 2015 code's field";
    o.config.pps.rf.preset = RfPreset::Original;
    out.push_back(o);
  }
  {
    PaperConfiguration a;
    a.figure = "8";
    a.key = "fig8a_1000_events";
    a.title = "a) 1000 events, no noise";
    a.config.pps = paper_model_params();
    a.config.events = 1000;
    a.config.trials = 10;
    a.config.seed = seed + 2;
    PaperConfiguration b = a;
    b.key = "fig8b_10_events";
    b.title = "b) 10 events, no noise";
    b.config.events = 10;
    b.config.seed = seed + 3;
    PaperConfiguration c = a;  // same trajectories as a), plus noise
    c.key = "fig8c_1000_events_noise";
    c.title = "c) 1000 events, noise 2 cm, 5 cm/s";
    c.config.position_noise = 0.02;
    c.config.velocity_noise = 0.05;
    out.push_back(a);
    out.push_back(b);
    out.push_back(c);
  }
  return out;
}

}  // namespace periskin
