#include "app/cli/control_figure.h"

#include <algorithm>
#include <cmath>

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
    const std::string name = world.skin().parts()[module.first].name + ":" +
                             std::to_string(world.pps().virtual_ids(module.first)[module.second]);
    std::vector<double> d = trace.distance(module);
    for (double& v : d) v *= 100.0;  // cm (NaN stays NaN)
    const bool labelled = n < 10;    // more would cover the plot
    top.add(plot::Line{t, d, c, 1.6, false, labelled ? name : ""});
    bottom.add(plot::Line{t, trace.activation(module), c, 1.6, false, labelled ? name : ""});
    ++n;
  }
  if (n > 10) {
    const double x0 = window ? window->first : (t.empty() ? 0.0 : t.front());
    top.add(plot::Text{x0, -1.5, "and " + std::to_string(n - 10) + " more modules"});
  }
  return fig;
}

}  // namespace periskin::app
