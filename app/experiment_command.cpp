// `periskin experiment ...`: the paper's single-taxel Monte Carlo experiments
// (Roncone et al. 2015, section II-C and Figs. 6-8) from the command line.
//
//   periskin experiment single-taxel [flags]   one configuration: CSV + PNG
//   periskin experiment paper [--out DIR] [--seed N]
//                                              every configuration of Figs. 6, 7, 8,
//                                              the figures and a Markdown report
//   periskin experiment journal --data FILE [--out DIR]
//                                              the journal's real-robot events through
//                                              Periskin's learner, against its counts
//
// The Monte Carlo itself lives in engine/pps (single_taxel_model.h) so that it is
// unit-tested; this file parses flags, shows progress, and writes CSV, PNG and
// Markdown. Bad flags print a message and exit with code 2.
//
// [SECTION] CSV
// [SECTION] Figures   [SECTION] single-taxel  [SECTION] paper   [SECTION] threshold
// [SECTION] journal
// [SECTION] Registration

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "app/cli/args.h"
#include "app/cli/progress.h"
#include "app/command.h"
#include "core/error.h"
#include "core/file_io.h"
#include "core/json.h"
#include "core/limits.h"
#include "plot/figure.h"
#include "pps/ini_format.h"
#include "pps/journal_replay.h"
#include "pps/representation.h"
#include "pps/single_taxel_model.h"

namespace periskin::app {
namespace {

namespace fs = std::filesystem;

// ---- [SECTION] CSV -----------------------------------------------------------------------------
std::string num(double v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// Appends the cells of one CSV row (GCC 12 warns falsely on "," + std::string chains).
template <typename... T>
void row(std::string& s, const T&... cells) {
  bool first = true;
  const auto add = [&](const std::string& c) {
    if (!first) s.push_back(',');
    s.append(c);
    first = false;
  };
  (add(cells), ...);
  s.push_back('\n');
}

std::string counts_csv(const SingleTaxelResult& r) {
  const PpsParams p = r.config.effective_params();
  const double w = p.d_bin_width();
  std::string s = "trial,bin,d_left,d_right,d_centre,positive,negative,f\n";
  for (std::size_t t = 0; t < r.trials.size(); ++t)
    for (std::size_t b = 0; b < r.bin_centres.size(); ++b)
      row(s, std::to_string(t), std::to_string(b), num(p.d_min + b * w), num(p.d_min + (b + 1) * w),
          num(r.bin_centres[b]), std::to_string(r.trials[t].positive[b]),
          std::to_string(r.trials[t].negative[b]), num(r.trials[t].frequency[b]));
  return s;
}

std::string curves_csv(const SingleTaxelResult& r) {
  std::string s = "d,mean,std";
  for (std::size_t t = 0; t < r.trials.size(); ++t) {
    s.append(",trial_");
    s.append(std::to_string(t));
  }
  s.push_back('\n');
  for (std::size_t g = 0; g < r.grid.size(); ++g) {
    s.append(num(r.grid[g]));
    s.push_back(',');
    s.append(num(r.mean_curve[g]));
    s.push_back(',');
    s.append(num(r.std_curve[g]));
    for (const auto& t : r.trials) {
      s.push_back(',');
      s.append(num(t.curve[g]));
    }
    s.push_back('\n');
  }
  return s;
}

std::string trials_csv(const SingleTaxelResult& r) {
  std::string s = "trial,fired,contacts,central_contacts,rejected,peak_d\n";
  for (std::size_t t = 0; t < r.trials.size(); ++t) {
    const auto& tr = r.trials[t];
    row(s, std::to_string(t), std::to_string(tr.fired), std::to_string(tr.contacts),
        std::to_string(tr.central_contacts), std::to_string(tr.rejected),
        num(peak_position(r.grid, tr.curve)));
  }
  return s;
}

void write_csvs(const fs::path& dir, const std::string& prefix, const SingleTaxelResult& r) {
  write_file_atomic(dir / (prefix + "counts.csv"), counts_csv(r));
  write_file_atomic(dir / (prefix + "curves.csv"), curves_csv(r));
  write_file_atomic(dir / (prefix + "trials.csv"), trials_csv(r));
}

// ---- [SECTION] Figures -------------------------------------------------------------------------
constexpr plot::Color kBarFill = plot::Color::hex(0x4a78c2, 150);
constexpr plot::Color kBarEdge = plot::Color::hex(0x1f3f7a);
constexpr plot::Color kCurve = plot::Color::hex(0xd62728);
constexpr plot::Color kMean = plot::Color::hex(0x1f4fa0);
constexpr plot::Color kTrial = plot::Color::hex(0x6f9fd8, 150);
constexpr plot::Color kBand = plot::Color::hex(0x1f77b4, 55);

void activation_axes(plot::Panel& p, const SingleTaxelResult& r, const std::string& title) {
  const PpsParams params = r.config.effective_params();
  p.title = title;
  p.x_label = "D [m]";
  p.y_label = "activation";
  p.x_range = plot::Range{params.d_min, params.d_max};
  p.y_range = plot::Range{0.0, 1.05};
}

// Paper Figs. 6 and 7: f(D) as bars, the Parzen-window curve as a red line (one trial).
void bars_panel(plot::Panel& p, const SingleTaxelResult& r, std::size_t trial,
                const std::string& title) {
  activation_axes(p, r, title);
  const PpsParams params = r.config.effective_params();
  const double w = params.d_bin_width();
  plot::Bars bars;
  for (std::size_t b = 0; b < r.bin_centres.size(); ++b) {
    bars.left.push_back(params.d_min + b * w);
    bars.right.push_back(params.d_min + (b + 1) * w);
    bars.height.push_back(r.trials[trial].frequency[b]);
  }
  bars.fill = kBarFill;
  bars.edge = kBarEdge;
  bars.label = "f(D)";
  p.add(bars);
  p.add(plot::Line{r.grid, r.trials[trial].curve, kCurve, 2.5, false, "Parzen window"});
}

// Paper Fig. 8: every trial as a thin line, the mean thick, mean +- std shaded.
void trials_panel(plot::Panel& p, const SingleTaxelResult& r, const std::string& title) {
  activation_axes(p, r, title);
  std::vector<double> lo, hi;
  for (std::size_t g = 0; g < r.grid.size(); ++g) {
    lo.push_back(std::max(0.0, r.mean_curve[g] - r.std_curve[g]));
    hi.push_back(std::min(1.0, r.mean_curve[g] + r.std_curve[g]));
  }
  p.add(plot::Band{r.grid, lo, hi, kBand, "mean +- std"});
  for (std::size_t t = 0; t < r.trials.size(); ++t)
    p.add(plot::Line{r.grid, r.trials[t].curve, kTrial, 1.0, false, t == 0 ? "single trials" : ""});
  p.add(plot::Line{r.grid, r.mean_curve, kMean, 3.0, false,
                   "mean of " + std::to_string(r.trials.size()) + " trials"});
}

// ---- [SECTION] single-taxel --------------------------------------------------------------------
const char* kSingleHelp =
    "usage: periskin experiment single-taxel [flags]\n"
    "\n"
    "The single-taxel Monte Carlo of the paper (section II-C): a virtual taxel with a 2 cm\n"
    "positive radius and 3 neighbouring virtual taxels; objects start uniformly in a zone\n"
    "20-30 cm above, land Gaussian around the taxel (sigma 5 cm) at 5-15 cm/s, sampled every\n"
    "50 ms; contacts teach the central taxel positives, contacts on the neighbours negatives.\n"
    "\n"
    "flags:\n"
    "  --events N      objects fired per trial (default 100)\n"
    "  --trials N      independent trials (default 1)\n"
    "  --bins N        D bins over [-0.1, 0.2] m (default 20)\n"
    "  --sigma X       Parzen kernel sigma in bin widths (default 1)\n"
    "  --offset X      systematic error on measured positions along the normal, m (default 0)\n"
    "  --pos-noise X   Gaussian noise on every position component, m (default 0)\n"
    "  --vel-noise X   Gaussian noise on every velocity component, m/s (default 0)\n"
    "  --count MODE    'fired' (default): --events counts fired objects; 'contacts': objects\n"
    "                  that touched one of the virtual taxels\n"
    "  --seed N        random seed (default 1)\n"
    "  --out DIR       output directory (default experiment-single-taxel)\n"
    "  --help          this text\n"
    "\n"
    "writes DIR/counts.csv, curves.csv, trials.csv and single_taxel.png\n";

int run_single_taxel(const std::vector<std::string>& argv) {
  const Args args(argv,
                  {{"events", true, ""},
                   {"trials", true, ""},
                   {"bins", true, ""},
                   {"sigma", true, ""},
                   {"offset", true, ""},
                   {"pos-noise", true, ""},
                   {"vel-noise", true, ""},
                   {"seed", true, ""},
                   {"out", true, ""},
                   {"count", true, ""}},
                  /*allow_positional=*/false);
  if (args.help()) {
    std::fputs(kSingleHelp, stdout);
    return kExitOk;
  }
  SingleTaxelConfig c;
  if (auto v = args.integer("events", 1, 10'000'000)) c.events = static_cast<int>(*v);
  if (auto v = args.integer("trials", 1, 10'000)) c.trials = static_cast<int>(*v);
  if (auto v = args.integer("bins", 1, limits::kMaxDBins1D)) c.bins = static_cast<int>(*v);
  // Ranges of the real-valued flags are checked by SingleTaxelConfig::validate below.
  constexpr double kAny = 1e300;
  if (auto v = args.number("sigma", -kAny, kAny)) c.sigma_bins = *v;
  if (auto v = args.number("offset", -kAny, kAny)) c.offset = *v;
  if (auto v = args.number("pos-noise", -kAny, kAny)) c.position_noise = *v;
  if (auto v = args.number("vel-noise", -kAny, kAny)) c.velocity_noise = *v;
  if (auto v = args.integer("seed", 0, (1LL << 62))) c.seed = static_cast<std::uint64_t>(*v);
  if (auto v = args.value("count")) {
    if (*v != "fired" && *v != "contacts")
      throw UsageError("--count: expected 'fired' or 'contacts', got '" + *v + "'");
    c.count_contacts_only = *v == "contacts";
  }
  const fs::path out = args.value("out").value_or("experiment-single-taxel");
  try {
    c.validate();
  } catch (const Error& e) {
    std::string flag = e.where().field;
    if (flag.rfind("experiment.", 0) == 0) flag = flag.substr(11);
    if (flag == "sigma_bins") flag = "sigma";
    std::replace(flag.begin(), flag.end(), '_', '-');
    throw UsageError("--" + flag + ": " + e.message());
  }

  Progress progress("single-taxel", c.trials, "trials");
  const SingleTaxelResult r = run_single_taxel(c, [&](int done, int total) {
    (void)total;
    progress.update(done);
  });
  write_csvs(out, "", r);

  const bool many = r.trials.size() > 1;
  plot::Figure fig(many ? 1500 : 800, 560, 1, many ? 2 : 1);
  char title[200];
  std::snprintf(title, sizeof title,
                "Single-taxel model: %d events, %d bins, sigma = %g bin widths, offset %g m",
                c.events, c.bins, c.sigma_bins, c.offset);
  fig.title = title;
  bars_panel(fig.panel(0, 0), r, 0, "trial 1: f(D) and Parzen window");
  if (many) trials_panel(fig.panel(0, 1), r, std::to_string(r.trials.size()) + " trials");
  fig.save_png(out / "single_taxel.png");

  int fired = 0, contacts = 0, central = 0;
  for (const auto& t : r.trials) {
    fired += t.fired;
    contacts += t.contacts;
    central += t.central_contacts;
  }
  std::printf("fired %d objects, %d contacts, %d on the central taxel\n", fired, contacts, central);
  std::printf(
      "smoothed curve peaks at D = %.3f m (mean over trials), mean spread across trials %.3f\n",
      peak_position(r.grid, r.mean_curve), mean_spread(r));
  std::printf("wrote %s/{counts.csv, curves.csv, trials.csv, single_taxel.png}\n",
              out.string().c_str());
  return kExitOk;
}

// ---- [SECTION] paper ---------------------------------------------------------------------------
const char* kPaperHelp =
    "usage: periskin experiment paper [--out DIR] [--seed N]\n"
    "\n"
    "Runs every configuration of the paper's Figs. 6, 7 and 8 (single-taxel Monte Carlo),\n"
    "writes per-configuration CSV files, fig6.png, fig7.png, fig8.png and report.md with the\n"
    "quantitative checks (peak positions under a -8/+8 cm offset, spread for 1000 vs 10\n"
    "events, RMS difference between the noisy and the noise-free curves). Exits with 1 when\n"
    "a check fails.\n"
    "\n"
    "  --out DIR   output directory (default experiment-paper)\n"
    "  --seed N    random seed (default 1)\n";

struct Ran {
  PaperConfiguration pc;
  SingleTaxelResult result;
};

double f_peak_position(const SingleTaxelResult& r, std::size_t trial) {
  const auto& f = r.trials[trial].frequency;
  const auto it = std::max_element(f.begin(), f.end());
  return r.bin_centres[static_cast<std::size_t>(it - f.begin())];
}

std::string fixed(double v, int decimals = 3) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

// The shape of a smoothed curve, relative to its peak: its values at both ends of the
// range, how wide it stays above half the peak, and how many local maxima stand out.
struct BumpShape {
  double low_end = 0, high_end = 0, half_width = 0;
  int maxima = 0;
};

BumpShape bump_shape(const std::vector<double>& grid, const std::vector<double>& curve) {
  BumpShape b;
  if (curve.empty()) return b;
  const double peak = *std::max_element(curve.begin(), curve.end());
  if (!(peak > 0)) return b;
  b.low_end = curve.front() / peak;
  b.high_end = curve.back() / peak;
  const double step = grid.size() > 1 ? grid[1] - grid[0] : 0.0;
  for (double v : curve) b.half_width += v >= 0.5 * peak ? step : 0.0;
  // A local maximum counts when it rises 0.02 (of the peak) above the lowest point on
  // each side before the curve climbs higher again.
  constexpr double kProminence = 0.02;
  const std::size_t n = curve.size();
  for (std::size_t i = 0; i < n; ++i) {
    const bool top = (i == 0 || curve[i] >= curve[i - 1]) && (i + 1 == n || curve[i] > curve[i + 1]);
    if (!top) continue;
    double left = curve[i], right = curve[i];
    for (std::size_t j = i; j-- > 0 && curve[j] <= curve[i];) left = std::min(left, curve[j]);
    for (std::size_t j = i + 1; j < n && curve[j] <= curve[i]; ++j) right = std::min(right, curve[j]);
    const bool rises_left = i == 0 || curve[i] - left >= kProminence * peak;
    const bool rises_right = i + 1 == n || curve[i] - right >= kProminence * peak;
    if (rises_left && rises_right) ++b.maxima;
  }
  return b;
}

int run_paper(const std::vector<std::string>& argv) {
  const Args args(argv, {{"out", true, ""}, {"seed", true, ""}}, /*allow_positional=*/false);
  if (args.help()) {
    std::fputs(kPaperHelp, stdout);
    return kExitOk;
  }
  const std::uint64_t seed =
      static_cast<std::uint64_t>(args.integer("seed", 0, (1LL << 62)).value_or(1));
  const fs::path out = args.value("out").value_or("experiment-paper");

  const auto configs = paper_configurations(seed);
  int total = 0;
  for (const auto& pc : configs) total += pc.config.trials;
  Progress progress("paper", total, "trials");
  std::vector<Ran> ran;
  int done_before = 0;
  for (const auto& pc : configs) {
    ran.push_back({pc, run_single_taxel(pc.config, [&](int done, int) {
                     progress.update(done_before + done);
                   })});
    done_before += pc.config.trials;
    write_csvs(out, pc.key + "_", ran.back().result);
  }
  const auto find = [&](const std::string& key) -> const SingleTaxelResult& {
    for (const auto& r : ran)
      if (r.pc.key == key) return r.result;
    throw Error("internal: no configuration " + key);
  };

  // Fig. 6: 2 x 2 (rows: 8 and 48 bins; columns: sigma 4 and 0.25 bin widths).
  plot::Figure fig6(1500, 1000, 2, 2);
  fig6.title = "Fig. 6: bins and Parzen sigma (100 events)";
  {
    int k = 0;
    for (const auto& r : ran)
      if (r.pc.figure == "6") {
        bars_panel(fig6.panel(k / 2, k % 2), r.result, 0, r.pc.title);
        ++k;
      }
  }
  fig6.save_png(out / "fig6.png");

  plot::Figure fig7(1500, 560, 1, 2);
  fig7.title =
      "Fig. 7: systematic error on the measured distance (100 events, 20 bins, sigma = 1 bin, "
      "trial 1)";
  const SingleTaxelResult& minus8 = find("fig7_offset_minus8cm");
  const SingleTaxelResult& plus8 = find("fig7_offset_plus8cm");
  bars_panel(fig7.panel(0, 0), minus8, 0, "-8 cm error");
  bars_panel(fig7.panel(0, 1), plus8, 0, "+8 cm error");
  for (int c = 0; c < 2; ++c)
    fig7.panel(0, c).add(
        plot::VLine{c == 0 ? -0.08 : 0.08, plot::Color::hex(0x2a9d3a), 1.5, true, "offset"});
  fig7.save_png(out / "fig7.png");

  const SingleTaxelResult& a = find("fig8a_1000_events");
  const SingleTaxelResult& b = find("fig8b_10_events");
  const SingleTaxelResult& c = find("fig8c_1000_events_noise");
  plot::Figure fig8(1800, 560, 1, 3);
  fig8.title = "Fig. 8: number of events and noise (10 trials each, 20 bins, sigma = 1 bin)";
  trials_panel(fig8.panel(0, 0), a, "a) 1000 events");
  trials_panel(fig8.panel(0, 1), b, "b) 10 events");
  trials_panel(fig8.panel(0, 2), c, "c) 1000 events, noise 2 cm / 5 cm/s");
  fig8.save_png(out / "fig8.png");

  // ---- checks
  const auto trial_peaks = [](const SingleTaxelResult& r, double& mean, double& sd) {
    std::vector<double> v;
    for (const auto& t : r.trials) v.push_back(peak_position(r.grid, t.curve));
    mean = 0;
    for (double x : v) mean += x;
    mean /= static_cast<double>(v.size());
    sd = 0;
    for (double x : v) sd += (x - mean) * (x - mean);
    sd = v.size() > 1 ? std::sqrt(sd / static_cast<double>(v.size() - 1)) : 0.0;
  };
  double m_minus = 0, s_minus = 0, m_plus = 0, s_plus = 0;
  trial_peaks(minus8, m_minus, s_minus);
  trial_peaks(plus8, m_plus, s_plus);
  const double peak_minus = peak_position(minus8.grid, minus8.mean_curve);
  const double peak_plus = peak_position(plus8.grid, plus8.mean_curve);
  const double spread_a = mean_spread(a), spread_b = mean_spread(b);
  const double rms_ca = rms_difference(c.mean_curve, a.mean_curve);
  const double rms_ba = rms_difference(b.mean_curve, a.mean_curve);
  // Beyond 5 cm from the skin (where the noise does not move samples across the contact).
  std::vector<double> a_far, c_far;
  for (std::size_t g = 0; g < a.grid.size(); ++g)
    if (a.grid[g] >= 0.05) {
      a_far.push_back(a.mean_curve[g]);
      c_far.push_back(c.mean_curve[g]);
    }
  const double rms_ca_far = rms_difference(c_far, a_far);
  const double max_a = *std::max_element(a.mean_curve.begin(), a.mean_curve.end());
  const double max_c = *std::max_element(c.mean_curve.begin(), c.mean_curve.end());
  // Checks, with the tolerances stated in the report: peaks within one bin (1.5 cm) of
  // the offset; 10 events at least 3x more spread across trials than 1000; the noisy
  // 1000-event mean closer to the ideal than the noise-free 10-event mean.
  constexpr double kOneBin = 0.015;
  const bool ok_minus = std::abs(peak_minus + 0.08) <= kOneBin;
  const bool ok_plus = std::abs(peak_plus - 0.08) <= kOneBin;
  const bool ok_spread = spread_b >= 3.0 * spread_a;
  const bool ok_rms = rms_ca < rms_ba;

  std::string md;
  md +=
      "# Periskin: the paper's single-taxel Monte Carlo (Roncone et al., IROS 2015, Figs. 6-8)\n\n";
  md +=
      "Produced by `periskin experiment paper --seed " + std::to_string(seed) +
      "`. Model (section II-C): a virtual taxel with a 2 cm positive radius at the origin and 3 "
      "neighbouring virtual taxels 4 cm away; objects start uniformly in x, y in [-0.2, 0.2] m, "
      "z in [0.2, 0.3] m, land on the skin plane with a Gaussian spread of 5 cm around the taxel, "
      "at a constant speed uniform in [5, 15] cm/s, observed every 50 ms and buffered for 3 s. "
      "Objects that land on no virtual taxel teach nothing. The representation is Periskin's: "
      "kernels at the bin centres averaged over the sampled bins (no pull toward 0 from the "
      "empty bins beyond the contact), falling off like the kernel where the data end and toward "
      "the ends of the range (past them nothing is recorded: f = 0, as in the original's sum), "
      "and the paper's normalisation (the curve divided by its peak). The receptive field is the "
      "model's: a 40-degree cone, 20 cm long, 3 cm wide at the skin, continued below the skin "
      "as a cylinder of the same width (the paper does not give the MATLAB model's field; the "
      "2015 robot code's wider one is shown for Fig. 7 too). An \"event\" is one fired "
      "object.\n\n";

  md += "## Fig. 6: number of bins and Parzen sigma (100 events)\n\n![Fig. 6](fig6.png)\n\n";
  md +=
      "With sigma = 4 bin widths the paper shows one broad bump. Check: the curve has a single "
      "maximum (no other local maximum higher than 0.02 above its surroundings), falls on both "
      "sides of it (both ends of the range at most 0.95 of the peak) and stays above half its "
      "peak over at least three kernel sigmas (or 10 cm, a third of the range, when that is "
      "less).\n\n";
  md +=
      "| configuration | fired | contacts | on the taxel | smoothed peak D [m] | at -0.1 m | at "
      "0.2 m | width above half the peak [m] | local maxima | check: one broad bump "
      "|\n|---|---|---|---|---|---|---|---|---|---|\n";
  bool ok_bump = true;
  for (const auto& r : ran)
    if (r.pc.figure == "6") {
      const auto& t = r.result.trials[0];
      const BumpShape shape = bump_shape(r.result.grid, t.curve);
      const bool broad = r.pc.config.sigma_bins >= 4.0;
      // Broad: wider than three kernel sigmas (or 10 cm, a third of the range).
      const double sigma_m = r.pc.config.sigma_bins * r.pc.config.effective_params().d_bin_width();
      const bool ok = !broad || (shape.maxima == 1 && shape.low_end <= 0.95 &&
                                 shape.high_end <= 0.95 &&
                                 shape.half_width >= std::min(0.10, 3 * sigma_m));
      ok_bump &= ok;
      md += "| " + r.pc.title + " | " + std::to_string(t.fired) + " | " +
            std::to_string(t.contacts) + " | " + std::to_string(t.central_contacts) + " | " +
            fixed(peak_position(r.result.grid, t.curve)) + " | " + fixed(shape.low_end, 2) +
            " | " + fixed(shape.high_end, 2) + " | " + fixed(shape.half_width) + " | " +
            std::to_string(shape.maxima) + " | " + (broad ? (ok ? "yes" : "NO") : "-") + " |\n";
    }
  md += "\n## Fig. 7: systematic error of -8 cm and +8 cm\n\n![Fig. 7](fig7.png)\n\n";
  md +=
      "The figure shows trial 1; the peaks below are also taken over 10 trials of 100 events.\n\n";
  md +=
      "| offset | peak of f (trial 1) [m] | smoothed peak (trial 1) [m] | peak of the 10-trial "
      "mean [m] | per-trial peaks, mean +- std [m] | check: within one bin (1.5 cm) of the offset "
      "|\n|---|---|---|---|---|---|\n";
  md += "| -8 cm | " + fixed(f_peak_position(minus8, 0)) + " | " +
        fixed(peak_position(minus8.grid, minus8.trials[0].curve)) + " | " + fixed(peak_minus) +
        " | " + fixed(m_minus) + " +- " + fixed(s_minus) + " | " + (ok_minus ? "yes" : "NO") +
        " |\n";
  md += "| +8 cm | " + fixed(f_peak_position(plus8, 0)) + " | " +
        fixed(peak_position(plus8.grid, plus8.trials[0].curve)) + " | " + fixed(peak_plus) + " | " +
        fixed(m_plus) + " +- " + fixed(s_plus) + " | " + (ok_plus ? "yes" : "NO") + " |\n";
  {
    const SingleTaxelResult& om = find("fig7_offset_minus8cm_original_rf");
    const SingleTaxelResult& op = find("fig7_offset_plus8cm_original_rf");
    const double pm = peak_position(om.grid, om.mean_curve), pp = peak_position(op.grid, op.mean_curve);
    md += "\nWith the 2015 robot code's field (`original`: 50 degrees from the normal, mirrored "
          "below the skin, 7 cm wide at the skin) the peaks of the 10-trial means lie at " +
          fixed(pm) + " m (-8 cm offset; within one bin: " +
          (std::abs(pm + 0.08) <= kOneBin ? "yes" : "no") + ") and " + fixed(pp) +
          " m (+8 cm; within one bin: " + (std::abs(pp - 0.08) <= kOneBin ? "yes" : "no") +
          "): below the skin that field reaches the neighbouring taxels 4 cm away, whose "
          "contacts land in the central taxel's field at D = -sqrt(0.04^2 + 0.08^2) = -8.9 cm "
          "as negatives. Informational, not a check.\n";
  }
  md += "\n## Fig. 8: number of events and noise (10 trials each)\n\n![Fig. 8](fig8.png)\n\n";
  md +=
      "| configuration | mean std across trials | max std | peak of the mean [m] | RMS difference "
      "to a) |\n|---|---|---|---|---|\n";
  md += "| a) 1000 events | " + fixed(spread_a) + " | " + fixed(max_spread(a)) + " | " +
        fixed(peak_position(a.grid, a.mean_curve)) + " | 0 |\n";
  md += "| b) 10 events | " + fixed(spread_b) + " | " + fixed(max_spread(b)) + " | " +
        fixed(peak_position(b.grid, b.mean_curve)) + " | " + fixed(rms_ba) + " |\n";
  md += "| c) 1000 events + noise | " + fixed(mean_spread(c)) + " | " + fixed(max_spread(c)) +
        " | " + fixed(peak_position(c.grid, c.mean_curve)) + " | " + fixed(rms_ca) + " |\n\n";
  md += "- spread, 10 vs 1000 events: " + fixed(spread_b / std::max(spread_a, 1e-12), 1) +
        " times larger (check: at least 3x): " + (ok_spread ? "yes" : "NO") + "\n";
  md += "- noisy vs noise-free mean curve: RMS difference " + fixed(rms_ca) +
        " over the whole range, " + fixed(rms_ca_far) + " for D >= 5 cm; peak " + fixed(max_a, 2) +
        " at " + fixed(peak_position(a.grid, a.mean_curve)) + " m without noise, " +
        fixed(max_c, 2) + " at " + fixed(peak_position(c.grid, c.mean_curve)) +
        " m with noise (check: closer to a) than b) is, " + fixed(rms_ca) + " < " + fixed(rms_ba) +
        "): " + (ok_rms ? "yes" : "NO") + "\n\n";
  md +=
      "Data: `<configuration>_counts.csv` (counts and f per trial and bin), `_curves.csv` "
      "(smoothed "
      "curves on a 1 mm grid, mean and std), `_trials.csv` (contacts and peak per trial).\n";
  write_file_atomic(out / "report.md", md);

  std::printf("Fig. 7 peaks: %.3f m (-8 cm offset), %.3f m (+8 cm offset)%s\n", peak_minus,
              peak_plus, ok_bump ? "" : "; Fig. 6: a sigma-4 curve is not one broad bump");
  std::printf("Fig. 8 spread: %.3f (1000 events) vs %.3f (10 events); RMS noisy - clean: %.3f\n",
              spread_a, spread_b, rms_ca);
  std::printf("wrote %s/report.md and fig6.png, fig7.png, fig8.png\n", out.string().c_str());
  return ok_minus && ok_plus && ok_spread && ok_rms && ok_bump ? kExitOk : kExitFailure;
}

// ---- [SECTION] threshold -----------------------------------------------------------------------
const char* kThresholdHelp =
    "usage: periskin experiment threshold [--out PNG] [--seed N] [--events N]\n"
    "                                     [--ini FILE --taxel PART:ID]\n"
    "\n"
    "Two meanings of 0.4: the single-taxel Monte Carlo's counts (20 bins, sigma 1 bin, the 2015\n"
    "code's receptive field) smoothed into the probability curve and the peak-one curve (the\n"
    "original's), with the threshold 0.4 and where an approaching object crosses it on each.\n"
    "\n"
    "  --out PNG     the figure (default two-meanings-of-0.4.png)\n"
    "  --seed N      random seed (default 1)\n"
    "  --events N    objects fired (default 1000)\n"
    "  --ini FILE    take the counts of one taxel of an original .ini file instead\n"
    "  --taxel P:ID  that taxel, e.g. r_hand:101 (with --ini)\n";

// The largest D (nearest to where an approach starts) at which `curve` reaches `level`.
double first_crossing(const std::vector<double>& grid, const std::vector<double>& curve,
                      double level) {
  for (std::size_t g = grid.size(); g-- > 0;)
    if (curve[g] >= level) return grid[g];
  return std::numeric_limits<double>::quiet_NaN();
}

int run_threshold(const std::vector<std::string>& argv) {
  const Args args(argv,
                  {{"out", true, ""},
                   {"seed", true, ""},
                   {"events", true, ""},
                   {"ini", true, ""},
                   {"taxel", true, ""}},
                  /*allow_positional=*/false);
  if (args.help()) {
    std::fputs(kThresholdHelp, stdout);
    return kExitOk;
  }
  SingleTaxelConfig c;
  c.events = static_cast<int>(args.integer("events", 10, 1'000'000).value_or(1000));
  c.seed = static_cast<std::uint64_t>(args.integer("seed", 0, (1LL << 62)).value_or(1));
  // The 2015 code's field: 7 cm wide at the skin, it sees the neighbours' approaches too.
  c.pps.rf.preset = RfPreset::Original;
  const fs::path out = args.value("out").value_or("two-meanings-of-0.4.png");
  const auto ini = args.value("ini");
  const auto taxel = args.value("taxel");
  if (ini.has_value() != taxel.has_value()) throw UsageError("--ini and --taxel go together");

  // The counts, their bins and where they come from.
  SingleTaxelResult r;
  std::vector<std::uint32_t> positive, negative;
  std::string source;
  PpsParams p = c.effective_params();
  if (ini) {
    const auto colon = taxel->find(':');
    if (colon == std::string::npos) throw UsageError("--taxel: expected PART:ID, e.g. r_hand:101");
    const std::string part_name = taxel->substr(0, colon);
    int id = -1;
    try {
      id = std::stoi(taxel->substr(colon + 1));
    } catch (const std::exception&) {
      throw UsageError("--taxel: expected PART:ID, e.g. r_hand:101");
    }
    const BodyRepresentation body = import_ini_file(*ini, p);
    const PartRepresentation* part = body.find(part_name);
    if (!part || part->index_of(id) < 0)
      throw UsageError("--taxel: " + *taxel + " is not in " + *ini);
    const Representation& rep = part->by_id(id);
    if (rep.modality() != Modality::D1) throw UsageError("--taxel: a 1D representation is needed");
    p = rep.params();
    positive = rep.positive_counts();
    negative = rep.negative_counts();
    source = "taxel " + *taxel + " of " + fs::path(*ini).filename().string();
    c.bins = p.d_bins;
    c.pps = p;
    const BinAxis axis{p.d_min, p.d_max, p.d_bins};
    for (int b = 0; b < p.d_bins; ++b) r.bin_centres.push_back(axis.centre(b));
    for (int g = 0; g <= 300; ++g)  // the last point exactly d_max (inside the range)
      r.grid.push_back(g == 300 ? p.d_max : p.d_min + (p.d_max - p.d_min) * g / 300.0);
    r.config = c;
    SingleTaxelTrial t;
    t.positive = positive;
    t.negative = negative;
    t.frequency = rep.frequencies();
    t.curve.assign(r.grid.size(), 0.0);
    r.trials.push_back(t);
  } else {
    r = run_single_taxel(c);
    positive = r.trials.front().positive;
    negative = r.trials.front().negative;
    source = "single-taxel Monte Carlo (" + std::to_string(c.events) + " objects), the 2015 field";
  }
  p.normalisation = Normalisation::Probability;
  Representation1D prob(p);
  prob.set_counts(positive, negative);
  p.normalisation = Normalisation::PeakOne;
  Representation1D peak(p);
  peak.set_counts(positive, negative);
  std::vector<double> a, b;
  for (double d : r.grid) {
    a.push_back(prob.activation(d));
    b.push_back(peak.activation(d));
  }
  const double cross_a = first_crossing(r.grid, a, 0.4), cross_b = first_crossing(r.grid, b, 0.4);

  plot::Figure fig(1000, 620, 1, 1);
  fig.title = "Two meanings of 0.4: the same counts, two normalisations";
  plot::Panel& panel = fig.panel(0, 0);
  bars_panel(panel, r, 0, source + ", sigma = 1 bin");
  panel.series.pop_back();  // bars_panel's curve: both are drawn below
  panel.add(plot::Line{r.grid, b, kCurve, 2.5, false, "peak one (the original's): 0.4 of the peak"});
  panel.add(plot::Line{r.grid, a, kMean, 2.5, false, "probability: a 40% chance of contact"});
  panel.add(plot::HLine{0.4, plot::Color::hex(0x444444), 1.5, true, "threshold 0.4"});
  // 0.4 on the peak-one curve, read on the probability scale: 0.4 of this taxel's peak.
  const double peak_probability = *std::max_element(a.begin(), a.end());
  char level[120];
  std::snprintf(level, sizeof level, "0.4 of the peak on the probability scale: %.2f",
                0.4 * peak_probability);
  panel.add(plot::HLine{0.4 * peak_probability, kMean, 1.2, true, level});
  // Where an approaching object crosses 0.4 on each curve (when not already at the far end).
  const double far = p.d_max - 0.25 * p.d_bin_width();
  const auto crossing = [&](double x, plot::Color color, const char* what) {
    char label[96];
    if (std::isfinite(x) && x < far) {
      std::snprintf(label, sizeof label, "%s crosses 0.4 at D = %.1f cm", what, x * 100);
      panel.add(plot::VLine{x, color, 1.2, true, label});
    }
  };
  crossing(cross_b, kCurve, "peak one");
  crossing(cross_a, kMean, "probability");
  fig.save_png(out);
  std::printf("peak one crosses 0.4 at D = %.3f m, probability at D = %.3f m; wrote %s\n",
              cross_b, cross_a, out.string().c_str());
  return kExitOk;
}

// ---- [SECTION] journal -------------------------------------------------------------------------
const char* kJournalHelp =
    "usage: periskin experiment journal --data FILE [--out DIR]\n"
    "\n"
    "The journal follow-up's real-robot learning (PLoS ONE 2016; the data in\n"
    "../shared/data/margin-of-safety/learning_process.json): the stored events of the four\n"
    "inner-forearm taxels go through Periskin's learner in the journal's convention (2D, 8 x 4\n"
    "bins over [-0.1, 0.2] m x [0, 1.2] s; D and TTC from the object's position at contact;\n"
    "the 2015 field with the file's angle; every recorded sample), session by session (E53:\n"
    "all 53 events; E4 and E1: the runs of stored events whose outcomes give their posEv and\n"
    "negEv), and the counts are compared with the journal's posH and negH taxel by taxel.\n"
    "\n"
    "  --data FILE  the JSON file (required)\n"
    "  --out DIR    output directory (default experiment-journal)\n"
    "\n"
    "writes DIR/report.md, counts.csv (every bin: stored and replayed counts) and fig9.png\n"
    "(D x TTC maps of the file's taxels 2 and 4, the journal's \"taxel 3\" and \"taxel 4\",\n"
    "after 1, 4 and 53 events: stored, replayed)\n";

struct JournalComparison {
  std::string session;
  JournalSelection selection;
  std::vector<JournalTaxel> stored;
  std::vector<JournalReplayTaxel> replayed;        // the journal's convention
  std::vector<JournalReplayTaxel> replayed_taxel;  // D and TTC from the taxel (Periskin's)
  std::vector<JournalTrackStarts> starts;          // uncounted track starts per D row
  PpsParams params;
};

std::uint64_t sum_counts(const std::vector<std::uint32_t>& v) {
  std::uint64_t s = 0;
  for (auto x : v) s += x;
  return s;
}

// Bin by bin: the sum of |a - b|, and how many bins hold more in a than b and fewer.
struct CountDifference {
  std::uint64_t sum = 0;
  int more = 0, fewer = 0;       // bins where the stored counts exceed the replay's, and not
  std::uint64_t missing = 0;     // samples the replay lacks (sum over the "more" bins)
  void add(const std::vector<std::uint32_t>& stored, const std::vector<std::uint32_t>& replayed) {
    for (std::size_t i = 0; i < std::min(stored.size(), replayed.size()); ++i) {
      if (stored[i] > replayed[i]) {
        sum += stored[i] - replayed[i];
        missing += stored[i] - replayed[i];
        ++more;
      } else if (stored[i] < replayed[i]) {
        sum += replayed[i] - stored[i];
        ++fewer;
      }
    }
  }
};

CountDifference difference(const JournalTaxel& st, const JournalReplayTaxel& rp) {
  CountDifference d;
  d.add(st.positive, rp.positive);
  d.add(st.negative, rp.negative);
  return d;
}

// A D x TTC panel of the smoothed, peak-one curve of these counts (the journal's view).
// The journal's plots left out bins with fewer than 10-60 samples; with that much data
// (10 per bin on average) the panel leaves out bins under 10, so that a bin of one or two
// samples does not decide the peak-one map; sparser sessions keep every bin.
constexpr int kJournalPlotMinBinSamples = 10;

void journal_panel(plot::Panel& p, const PpsParams& params, const std::vector<std::uint32_t>& pos,
                   const std::vector<std::uint32_t>& neg, const std::string& title) {
  const std::uint64_t n = sum_counts(pos) + sum_counts(neg);
  PpsParams shown = params;
  const bool cut = n >= static_cast<std::uint64_t>(kJournalPlotMinBinSamples) *
                            static_cast<std::uint64_t>(params.bin_count());
  shown.min_bin_samples = cut ? kJournalPlotMinBinSamples : 0;
  Representation r(shown);
  r.set_counts(pos, neg);
  p.title = title;
  p.x_label = "D [m]";
  p.y_label = "TTC [s]";
  p.x_range = plot::Range{params.d_min, params.d_max};
  p.y_range = plot::Range{params.ttc_min, params.ttc_max};
  p.legend = plot::LegendPlace::None;
  p.grid = false;
  plot::Heatmap map;
  map.x = plot::Range{params.d_min, params.d_max};
  map.y = plot::Range{params.ttc_min, params.ttc_max};
  map.cols = 48;
  map.rows = 24;
  for (int j = 0; j < map.rows; ++j)
    for (int i = 0; i < map.cols; ++i) {
      const double d = params.d_min + (params.d_max - params.d_min) * (i + 0.5) / map.cols;
      const double t = params.ttc_min + (params.ttc_max - params.ttc_min) * (j + 0.5) / map.rows;
      map.values.push_back(static_cast<float>(r.activation(d, t)));
    }
  p.add(map);
  p.add(plot::Text{params.d_min + 0.01, params.ttc_max - 0.08,
                   std::to_string(n) + " samples" +
                       (cut ? "; bins < " + std::to_string(kJournalPlotMinBinSamples) + " left out"
                            : std::string()),
                   plot::Color::hex(0xffffff), 13, plot::HAlign::Left});
}

// What report.md says about the conventions (also in the README, "The journal's
// real-robot learning").
const char* kJournalFindings =
    "## What the journal counted\n\n"
    "Found by scoring candidate rules against the stored histograms (the sum of |stored - "
    "replayed| over every bin of every taxel of the three sessions); the journal's learning "
    "script is not published, so these are read from the data:\n\n"
    "1. **D and TTC from the object's position at contact.** A sample's displacement is "
    "d = p - p_contact in the taxel's frame, p_contact the event's last filtered sample; "
    "D = sgn(d . z)|d|, TTC = -|d|^2 / (d . v) with the stored velocity. Measured from the "
    "taxel instead (Periskin's own convention), the differences are the last column's, over "
    "20 times larger. This is why the four histograms of a session are nearly one: |d| does not "
    "depend on the taxel's frame. The authors' Monte Carlo file (Fig2.json) points the same "
    "way: its histograms follow the distance to each event's landing point far better "
    "than the distance to the taxel (sums of differences 454 and 2679 over 29,570 "
    "samples).\n"
    "2. **The contact sample is not counted.** There d = 0, so TTC = 0/0, MATLAB's NaN, "
    "which no bin counts (counting it adds one sample per event at D = 0, TTC = 0).\n"
    "3. **The 2015 receptive field with the file's angle**, on d: x^2 + y^2 < (z / tan a)^2, "
    "or |z| <= 2 D bins (7.5 cm) and x^2 + y^2 < (7.5 cm / tan a)^2, with a = `angl` = "
    "41.41 degrees from the skin plane (cos = 0.75). It removes 16 in-range samples, 15 of "
    "them ones the journal did not count (the sum of differences falls by 14); the 2015 "
    "code's 40 degrees removes 11, all of them, and leaves the sum 3 higher.\n"
    "4. **Every recorded sample of the event**, not the last 3 s (a 3 s buffer leaves the sum "
    "at 99 instead of 75): the filter's first sample (the object seen from the moment "
    "tracking starts, up to 25 s before contact) counts when it falls in range. Out of "
    "range is dropped, not clamped to the edge bins (clamping: 12095); no sample lies "
    "within 0.05 mm or 0.1 ms of a bin edge, so which side an edge belongs to does not "
    "matter.\n"
    "5. **The sessions are snapshots of one learning.** E53 learned all 53 events (its 16 "
    "and the 37 stored with E1). E4 learned E1's 15th to 18th events: the only run of 4 "
    "stored events whose outcomes give its posEv / negEv on every taxel. E1 learned the one "
    "event of that run that touched taxels 1 and 4, the 18th.\n\n"
    "## What is left\n\n"
    "Every remaining difference is a sample the replay lacks (the journal's count is the "
    "larger), but one bin per taxel of E53 where the replay has one more. No rule on the "
    "stored rows removes them: every other candidate convention tested scores worse than "
    "the replay's (`scripts/journal-candidates` prints them all, the README lists them: "
    "resampling the tracks at 8 to 20 Hz, filling the dump's gaps by interpolation or at "
    "constant velocity, raw or clocked positions, differenced velocities, other contact "
    "points, the last row counted twice...). They fall in two classes, both of the journal's "
    "tracking, upstream of its learning rule; the table's \"at track starts / between the "
    "rows\" column counts them per taxel (a missing sample counts as a track start when a "
    "track start the replay leaves out lies in its D row, so that column is an upper "
    "bound).\n\n"
    "1. **Track starts: the journal's tracks started their filter with other detections.** "
    "Every stored track begins where its filter starts from zero: the first filtered "
    "position is 0.362% of the first detection (the object at the taxel) and its velocity "
    "25 times that position, on every track of the file; the next three or four rows are "
    "the filter's transient. At that first row d = -p_contact, so its D row is set by the "
    "contact point alone, whatever the velocity, while its TTC comes from the start-up "
    "velocity and is out of range on most tracks, so the replay leaves it out. The journal "
    "counted some of them with another TTC: E4's two samples beyond E1's are E1's 15th track "
    "on taxel 3 (D 5.6 cm; stored TTC 13.3 s, the journal's 0.3 to 0.6 s) and its 17th on "
    "taxel 4 (D 4.8 cm; 5.7 s against 0.6 to 0.9 s), and about half of E53's lie behind or "
    "near the skin (D under 1.25 cm), where d = -p_contact falls when the contact is above "
    "the taxel. The one "
    "bin where the replay counts more is of this class too: the 4th row of E1's 8th track "
    "(D 12.6 cm, TTC 0.57 s), inside its filter's transient and before a 0.3 s gap in the "
    "dump, a sample the journal does not hold.\n"
    "2. **Samples between the dump's rows: the journal's learner saw the tracks at times "
    "the 10 Hz dump does not hold.** E1 is one event, E1's 18th, and the journal holds two "
    "samples more: D 5 to 8.75 cm with TTC 0.6 to 0.9 s (all four taxels) and D 12.5 to "
    "16.25 cm with TTC 0.9 to 1.2 s (taxels 1 to 3). Taxel 4 lacks the second: its field "
    "leaves out rows 37 to 48 of the event's 70, which with that D places the sample at rows "
    "41 to 48 (2.9 to 2.2 s before the contact), whose stored TTCs are 2.3 to 26 s; the "
    "first lies among rows 59 to 64. Neither is at the event's gap in the dump (0.31 s "
    "before the contact, at D 3 to 4 cm): filling the dump's gaps at 10 Hz puts this event's "
    "added samples under 5 cm (by interpolation) or out of range (at constant velocity), "
    "and raises the sum (119, 79).\n\n"
    "Given the stored rows, the replay counts each one the way the journal counted the rest: "
    "what is left is data the journal's learner received and the stored dump does not "
    "hold.\n";

int run_journal(const std::vector<std::string>& argv) {
  const Args args(argv, {{"data", true, ""}, {"out", true, ""}}, /*allow_positional=*/false);
  if (args.help()) {
    std::fputs(kJournalHelp, stdout);
    return kExitOk;
  }
  const auto data = args.value("data");
  if (!data) throw UsageError("--data FILE is required");
  const fs::path out = args.value("out").value_or("experiment-journal");
  const std::vector<JournalSession> sessions = read_journal_sessions(read_json_file(*data));
  const std::vector<JournalSelection> selections = select_learned_events(sessions);

  std::vector<JournalComparison> runs;
  for (std::size_t i = 0; i < sessions.size(); ++i) {
    const JournalSession& s = sessions[i];
    JournalComparison c;
    c.session = s.name;
    c.selection = selections[i];
    c.stored = s.taxels;
    const auto events = learned_events(sessions, c.selection);
    c.params = journal_params(s, events);
    c.replayed = replay_journal(events, c.params, journal_convention(s));
    JournalConvention from_taxel;
    from_taxel.origin = JournalOrigin::Taxel;
    c.replayed_taxel = replay_journal(events, c.params, from_taxel);
    c.starts = journal_track_starts(events, c.params, journal_convention(s));
    runs.push_back(std::move(c));
  }

  // counts.csv
  std::string csv = "session,taxel,d_bin,ttc_bin,stored_pos,stored_neg,replayed_pos,replayed_neg\n";
  for (const auto& r : runs)
    for (std::size_t k = 0; k < r.stored.size(); ++k)
      for (int i = 0; i < r.params.d_bins; ++i)
        for (int j = 0; j < r.params.ttc_bins; ++j) {
          const std::size_t b = static_cast<std::size_t>(i * r.params.ttc_bins + j);
          row(csv, r.session, std::to_string(k + 1), std::to_string(i), std::to_string(j),
              std::to_string(r.stored[k].positive[b]), std::to_string(r.stored[k].negative[b]),
              std::to_string(r.replayed[k].positive[b]), std::to_string(r.replayed[k].negative[b]));
        }
  write_file_atomic(out / "counts.csv", csv);

  // fig9.png: the journal's Fig. 9 columns, its "taxel 3" and "taxel 4" (the second and
  // fourth of the file), after each session.
  const std::size_t shown_taxels[2] = {1, 3};
  plot::Figure fig(1700, 1250, static_cast<int>(runs.size()), 4);
  fig.title = "Journal Fig. 9: D x TTC after 1, 4 and 53 events, stored counts vs Periskin's "
              "replay (peak one, sigma 0.75 bin; dark 0, green, yellow 1)";
  for (std::size_t r = 0; r < runs.size(); ++r)
    for (int c = 0; c < 2; ++c) {
      const std::size_t k = std::min(shown_taxels[c], runs[r].stored.size() - 1);
      const std::string name = runs[r].session + " taxel " + std::to_string(k + 1);
      journal_panel(fig.panel(static_cast<int>(r), 2 * c), runs[r].params, runs[r].stored[k].positive,
                    runs[r].stored[k].negative, name + ": journal");
      journal_panel(fig.panel(static_cast<int>(r), 2 * c + 1), runs[r].params,
                    runs[r].replayed[k].positive, runs[r].replayed[k].negative,
                    name + ": Periskin");
    }
  fig.save_png(out / "fig9.png");

  // report.md
  std::string md = "# The journal's real-robot learning through Periskin's learner\n\n";
  md += "Produced by `periskin experiment journal --data " + *data +
        "`. The events each session learned go through `PartLearner` in the journal's "
        "convention: 2D, 8 x 4 bins over [-0.1, 0.2] m x [0, 1.2] s; each taxel on its own, "
        "with its own trajectory (the data give the object in each taxel's frame), the taxel "
        "placed at the object's position at contact so that D and TTC are measured from it; "
        "the 2015 field with the file's angle; every recorded sample but the contact one; a "
        "contact on the taxel makes positives, a contact elsewhere negatives.\n\n";
  md += "![Fig. 9](fig9.png)\n\n";
  md += "| session | events learned (stored #) | taxel | samples: journal | Periskin | equal | "
        "positive / negative events: journal | Periskin | sum of abs. bin differences | bins "
        "where the journal has more (samples missing) / fewer | samples missing: at track "
        "starts / between the rows | D from the taxel: sum of abs. differences |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  bool all_equal = true;
  std::uint64_t total_diff = 0, total_taxel_diff = 0;
  for (const auto& r : runs)
    for (std::size_t k = 0; k < r.stored.size(); ++k) {
      const auto& st = r.stored[k];
      const auto& rp = r.replayed[k];
      const CountDifference diff = difference(st, rp);
      const CountDifference from_taxel = difference(st, r.replayed_taxel[k]);
      const JournalMissing split = split_missing(st, rp, r.starts[k], r.params);
      const bool equal = diff.sum == 0 && st.positive_events == rp.positive_events &&
                         st.negative_events == rp.negative_events;
      all_equal &= equal;
      total_diff += diff.sum;
      total_taxel_diff += from_taxel.sum;
      md += "| " + r.session + " | " + std::to_string(r.selection.events.size()) + " (" +
            r.selection.describe() + ") | " + std::to_string(k + 1) + " | " +
            std::to_string(sum_counts(st.positive) + sum_counts(st.negative)) + " | " +
            std::to_string(sum_counts(rp.positive) + sum_counts(rp.negative)) + " | " +
            (equal ? "yes" : "no") + " | " + std::to_string(st.positive_events) + " / " +
            std::to_string(st.negative_events) + " | " + std::to_string(rp.positive_events) +
            " / " + std::to_string(rp.negative_events) + " | " + std::to_string(diff.sum) +
            " | " + std::to_string(diff.more) + " (" + std::to_string(diff.missing) + ") / " +
            std::to_string(diff.fewer) + " | " + std::to_string(split.track_starts) + " / " +
            std::to_string(split.between_rows) + " | " + std::to_string(from_taxel.sum) + " |\n";
    }
  md += "\nCounts equal for every taxel: " + std::string(all_equal ? "yes" : "**no**") +
        ". Sum of absolute differences over every bin: " + std::to_string(total_diff) +
        " in the journal's convention, " + std::to_string(total_taxel_diff) +
        " with D and TTC from the taxel.\n\n";
  for (std::size_t i = 0; i < runs.size(); ++i)
    if (runs[i].selection.candidates != 1)
      md += "- " + runs[i].session + ": " +
            (runs[i].selection.candidates == 0
                 ? std::string("no run of stored events carries its outcome counts; the first "
                               "ones were taken.")
                 : std::to_string(runs[i].selection.candidates) +
                       " runs of stored events carry its outcome counts; the first was taken.") +
            "\n";
  if (md.back() != '\n' || md[md.size() - 2] != '\n') md += "\n";
  md += kJournalFindings;
  write_file_atomic(out / "report.md", md);
  std::printf("wrote %s/{report.md, counts.csv, fig9.png}; counts equal: %s; sum of absolute "
              "differences %llu (%llu with D from the taxel)\n",
              out.string().c_str(), all_equal ? "yes" : "no",
              static_cast<unsigned long long>(total_diff),
              static_cast<unsigned long long>(total_taxel_diff));
  return kExitOk;
}

// ---- [SECTION] Registration --------------------------------------------------------------------
const char* kHelp =
    "usage: periskin experiment <single-taxel|paper|threshold|journal> [flags]   ('--help' after "
    "any for its flags)\n";

int experiment(const std::vector<std::string>& args) {
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    std::fputs(kHelp, args.empty() ? stderr : stdout);
    return args.empty() ? kExitBadInput : kExitOk;
  }
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  try {
    if (args[0] == "single-taxel") return run_single_taxel(rest);
    if (args[0] == "paper") return run_paper(rest);
    if (args[0] == "journal") return run_journal(rest);
    if (args[0] == "threshold") return run_threshold(rest);
    std::fprintf(stderr, "periskin experiment: unknown experiment '%s'\n%s", args[0].c_str(),
                 kHelp);
    return kExitBadInput;
  } catch (const UsageError& b) {
    std::fprintf(stderr, "periskin experiment %s: %s (see 'periskin experiment %s --help')\n",
                 args[0].c_str(), b.what(), args[0].c_str());
    return kExitBadInput;
  }
}

const CommandRegistration kRegistration{
    {"experiment", "the paper's experiments (single-taxel, paper, journal)", experiment}};

}  // namespace
}  // namespace periskin::app
