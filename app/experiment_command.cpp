// `periskin experiment ...`: the paper's single-taxel Monte Carlo experiments
// (Roncone et al. 2015, section II-C and Figs. 6-8) from the command line.
//
//   periskin experiment single-taxel [flags]   one configuration: CSV + PNG
//   periskin experiment paper [--out DIR] [--seed N]
//                                              every configuration of Figs. 6, 7, 8,
//                                              the figures and a Markdown report
//
// The Monte Carlo itself lives in engine/pps (single_taxel_model.h) so that it is
// unit-tested; this file parses flags, shows progress, and writes CSV, PNG and
// Markdown. Bad flags print a message and exit with code 2.
//
// [SECTION] CSV
// [SECTION] Figures   [SECTION] single-taxel  [SECTION] paper   [SECTION] Registration

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "app/cli/args.h"
#include "app/cli/progress.h"
#include "app/command.h"
#include "core/error.h"
#include "core/file_io.h"
#include "core/limits.h"
#include "plot/figure.h"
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
  // Checks, with the tolerances stated in the report: peaks within 3 cm of the offset;
  // 10 events at least 3x more spread across trials than 1000; the noisy 1000-event
  // mean closer to the ideal than the noise-free 10-event mean.
  const bool ok_minus = std::abs(peak_minus + 0.08) <= 0.03;
  const bool ok_plus = std::abs(peak_plus - 0.08) <= 0.03;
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
      "kernels at the bin centres and the probability normalisation (activation in [0, 1]); the "
      "receptive field is a 40-degree cone, 20 cm long, 3 cm wide at the skin, continued below the "
      "skin as a cylinder of the same width. An \"event\" is one fired object.\n\n";

  md += "## Fig. 6: number of bins and Parzen sigma (100 events)\n\n![Fig. 6](fig6.png)\n\n";
  md +=
      "| configuration | fired | contacts | on the taxel | smoothed peak D [m] "
      "|\n|---|---|---|---|---|\n";
  for (const auto& r : ran)
    if (r.pc.figure == "6") {
      const auto& t = r.result.trials[0];
      md += "| " + r.pc.title + " | " + std::to_string(t.fired) + " | " +
            std::to_string(t.contacts) + " | " + std::to_string(t.central_contacts) + " | " +
            fixed(peak_position(r.result.grid, t.curve)) + " |\n";
    }
  md += "\n## Fig. 7: systematic error of -8 cm and +8 cm\n\n![Fig. 7](fig7.png)\n\n";
  md +=
      "The figure shows trial 1; the peaks below are also taken over 10 trials of 100 events.\n\n";
  md +=
      "| offset | peak of f (trial 1) [m] | smoothed peak (trial 1) [m] | peak of the 10-trial "
      "mean [m] | per-trial peaks, mean +- std [m] | check: within 3 cm of the offset "
      "|\n|---|---|---|---|---|---|\n";
  md += "| -8 cm | " + fixed(f_peak_position(minus8, 0)) + " | " +
        fixed(peak_position(minus8.grid, minus8.trials[0].curve)) + " | " + fixed(peak_minus) +
        " | " + fixed(m_minus) + " +- " + fixed(s_minus) + " | " + (ok_minus ? "yes" : "NO") +
        " |\n";
  md += "| +8 cm | " + fixed(f_peak_position(plus8, 0)) + " | " +
        fixed(peak_position(plus8.grid, plus8.trials[0].curve)) + " | " + fixed(peak_plus) + " | " +
        fixed(m_plus) + " +- " + fixed(s_plus) + " | " + (ok_plus ? "yes" : "NO") + " |\n";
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

  std::printf("Fig. 7 peaks: %.3f m (-8 cm offset), %.3f m (+8 cm offset)\n", peak_minus,
              peak_plus);
  std::printf("Fig. 8 spread: %.3f (1000 events) vs %.3f (10 events); RMS noisy - clean: %.3f\n",
              spread_a, spread_b, rms_ca);
  std::printf("wrote %s/report.md and fig6.png, fig7.png, fig8.png\n", out.string().c_str());
  return ok_minus && ok_plus && ok_spread && ok_rms ? kExitOk : kExitFailure;
}

// ---- [SECTION] Registration --------------------------------------------------------------------
const char* kHelp =
    "usage: periskin experiment <single-taxel|paper> [flags]   ('--help' after either for its "
    "flags)\n";

int experiment(const std::vector<std::string>& args) {
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    std::fputs(kHelp, args.empty() ? stderr : stdout);
    return args.empty() ? kExitBadInput : kExitOk;
  }
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  try {
    if (args[0] == "single-taxel") return run_single_taxel(rest);
    if (args[0] == "paper") return run_paper(rest);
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
    {"experiment", "the paper's Monte Carlo experiments (single-taxel, paper)", experiment}};

}  // namespace
}  // namespace periskin::app
