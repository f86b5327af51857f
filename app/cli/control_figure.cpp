#include "app/cli/control_figure.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace periskin::app {

namespace {
// Distinct colours in the spirit of the paper's figures (tones per part would need
// more than a handful of taxels to read; one hue per taxel, up to ten, then repeats).
const plot::Color kPalette[] = {plot::Color::hex(0x1f77b4), plot::Color::hex(0xff7f0e),
                                plot::Color::hex(0x2ca02c), plot::Color::hex(0x9467bd),
                                plot::Color::hex(0x8c564b), plot::Color::hex(0xe377c2),
                                plot::Color::hex(0x17becf), plot::Color::hex(0xbcbd22),
                                plot::Color::hex(0x7f7f7f), plot::Color::hex(0xd62728)};

// [from, to) spans of the samples where pred holds.
template <typename Pred>
std::vector<std::pair<double, double>> spans(const std::vector<ControlTraceSample>& s, double dt,
                                             Pred pred) {
  std::vector<std::pair<double, double>> out;
  bool in = false;
  double start = 0;
  for (const auto& x : s) {
    if (pred(x) && !in) {
      in = true;
      start = x.time;
    } else if (!pred(x) && in) {
      in = false;
      out.emplace_back(start, x.time);
    }
  }
  if (in && !s.empty()) out.emplace_back(start, s.back().time + dt);
  return out;
}

// A module by its part and its virtual taxel (the triangle's centre), e.g. "l_forearm:207".
std::string module_name(const World& world, const TraceModule& m) {
  return world.skin().parts()[m.first].name + ":" +
         std::to_string(world.pps().virtual_ids(m.first)[m.second]);
}
}  // namespace

plot::Figure control_figure(const World& world, const ControlTrace& trace, const std::string& title,
                            std::optional<std::pair<double, double>> window) {
  plot::Figure fig(1400, 820, 2, 1);
  const auto& samples = trace.samples();
  std::vector<double> t;
  t.reserve(samples.size());
  for (const auto& s : samples) t.push_back(s.time);
  const bool reach = world.controller().mode() == ControlMode::Reach;
  fig.title = title + (trace.voters().empty() ? " (no taxel voted)" : "");

  plot::Panel& top = fig.panel(0, 0);
  top.title =
      "distance of the object from each voting taxel (triangle modules, by their centre taxel)";
  top.x_label = "time [s]";
  top.y_label = "D [cm]";
  top.y_range = plot::Range{-2, 22};
  plot::Panel& bottom = fig.panel(1, 0);
  bottom.title = "activation of the voting taxels";
  bottom.x_label = "time [s]";
  bottom.y_label = "activation";
  bottom.y_range = plot::Range{0, 1.05};
  if (window) {
    top.x_range = bottom.x_range = plot::Range{window->first, window->second};
  } else if (!t.empty()) {
    top.x_range = bottom.x_range = plot::Range{t.front(), t.back()};
  }

  bool first = true;
  for (const auto& [from, to] : spans(samples, trace.period(), [](const ControlTraceSample& s) {
         return s.commanded_speed > 1e-6;
       })) {
    top.add(plot::XSpan{from, to, plot::Color::hex(0x2ca02c, 45),
                        first ? (reach ? "reaching" : "avoiding") : ""});
    first = false;
  }
  first = true;
  for (const auto& [from, to] : spans(samples, trace.period(), [](const ControlTraceSample& s) {
         return s.max_pressure > 0;
       })) {
    bottom.add(plot::XSpan{from, to, plot::Color::hex(0xd62728, 70), first ? "touch" : ""});
    first = false;
  }
  bottom.add(plot::HLine{world.pps().params().threshold, plot::Color::hex(0x444444), 1.5, true,
                         "threshold"});

  // The modules that voted most often first; a legend entry for the first ten.
  std::vector<std::pair<TraceModule, std::uint64_t>> voters(trace.voters().begin(),
                                                            trace.voters().end());
  std::stable_sort(voters.begin(), voters.end(),
                   [](const auto& a, const auto& b) { return a.second > b.second; });
  int n = 0;
  for (const auto& [module, count] : voters) {
    const plot::Color c = kPalette[n % std::size(kPalette)];
    const std::string name = module_name(world, module);
    std::vector<double> d = trace.distance(module);
    for (double& v : d) v *= 100.0;  // cm (NaN stays NaN)
    const bool labelled = n < 10;    // more would cover the plot
    top.add(plot::Line{t, d, c, 1.6, false, labelled ? name : ""});
    bottom.add(plot::Line{t, trace.activation(module), c, 1.6, false, labelled ? name : ""});
    ++n;
  }
  const double threshold = world.pps().params().threshold;
  for (const ApproachActivation& a :
       trace.approach_activations(world.approach_outcomes(), threshold))
    if (a.crossed()) bottom.add(plot::PointMarker{a.crossing_time, threshold, plot::Color::hex(0x222222), ""});
  if (n > 10) {
    const double x0 = window ? window->first : (t.empty() ? 0.0 : t.front());
    top.add(plot::Text{x0, -1.5, "and " + std::to_string(n - 10) + " more modules"});
  }
  return fig;
}

std::string approach_activation_section(const World& world, const ControlTrace& trace) {
  const std::vector<ApproachOutcome>& approaches = world.approach_outcomes();
  if (approaches.empty()) return "";
  const double threshold = world.pps().params().threshold;
  const std::vector<ApproachActivation> rows = trace.approach_activations(approaches, threshold);
  std::ostringstream md;
  md << std::fixed << std::setprecision(1);
  md << "\n## Activation per approach (Fig. 10/11)\n\n"
     << "The module that reacted first: its activation when the object entered its field and "
        "the distance D at which it crossed the threshold ("
     << std::setprecision(2) << threshold << std::setprecision(1) << ").\n\n"
     << "| # | module | entered at D [cm] | activation on entry | "
     << std::setprecision(0) << 100 * ApproachActivation::kRiseDepth << std::setprecision(1)
     << " cm further in | threshold crossed at D [cm] | at [s] | peak activation | rose |\n"
     << "|---|---|---|---|---|---|---|---|---|\n";
  int crossed = 0, rose = 0;
  double entry_sum = 0;
  int entered = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const ApproachActivation& r = rows[i];
    md << "| " << i + 1 << " | ";
    if (!r.module) {
      md << "none | - | - | - | - | - | - | - |\n";
      continue;
    }
    ++entered;
    entry_sum += r.entry_activation;
    md << module_name(world, *r.module) << " | " << 100 * r.entry_distance << " | "
       << std::setprecision(2) << r.entry_activation << " | ";
    if (std::isnan(r.activation_inside))
      md << "- | ";
    else
      md << r.activation_inside << " | ";
    md << std::setprecision(1);
    if (r.crossed()) {
      ++crossed;
      md << 100 * r.crossing_distance << " | " << std::setprecision(2) << r.crossing_time
         << std::setprecision(1) << " | ";
    } else {
      md << "not crossed | - | ";
    }
    const bool r_rose = r.rose(threshold);
    rose += r_rose;
    md << std::setprecision(2) << r.peak_activation << std::setprecision(1) << " | "
       << (r_rose ? "yes" : "no") << " |\n";
  }
  md << "\nThe threshold was crossed in " << crossed << " of " << rows.size() << " approaches";
  if (entered > 0)
    md << "; the mean activation on entry was " << std::setprecision(2) << entry_sum / entered;
  md << ".\n\nThe activation rose as the object came closer (below the threshold on entry, "
        "crossed at least "
     << std::setprecision(0) << 100 * ApproachActivation::kRiseDepth << " cm further in) in "
     << rose << " of " << rows.size() << " approaches.\n";
  return md.str();
}

}  // namespace periskin::app
