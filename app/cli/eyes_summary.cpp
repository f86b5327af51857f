#include "app/cli/eyes_summary.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include "perception/stereo_perception.h"

namespace periskin::app {

void EyesTally::after_tick(const World& world) {
  const std::uint64_t pairs = world.counters().eye_pairs;
  if (pairs == pairs_) return;
  pairs_ = pairs;
  for (const ObjectState& o : world.objects()) {
    double best = std::numeric_limits<double>::infinity();
    for (const TrackedObject& t : world.perceived_objects())
      best = std::min(best, (t.position - o.pose.translation()).norm());
    if (std::isfinite(best))
      errors_.push_back({world.time(), best});
    else
      ++untracked_;
  }
}

std::string EyesTally::section(const World& world) const {
  const auto* looking = dynamic_cast<const StereoPerception*>(&world.perception());
  if (!looking) return {};
  const StereoCounters& k = looking->pipeline().counters();
  std::ostringstream md;
  md << "\n## Perception: the robot's eyes\n\n"
     << "- eye pairs: " << pairs_ << " rendered, " << looking->missed_pairs()
     << " missed; measurements: " << k.measurements << " (" << k.partial_measurements
     << " of a partly hidden object's outline); tracks: " << k.tracks_started << " started, "
     << k.tracks_lost << " lost\n"
     << "- rejected: " << k.rejected() << " (not finite " << k.rejected_non_finite
     << ", out of view " << k.rejected_out_of_view << ", behind " << k.rejected_behind
     << ", disparity too small " << k.rejected_small_disparity << ", reprojection "
     << k.rejected_reprojection << ", out of range " << k.rejected_out_of_range
     << ", partly hidden " << k.rejected_occluded << ", gate " << k.rejected_gate << ")\n";
  double sum = 0, worst = 0;
  for (const Sample& e : errors_) {
    sum += e.error;
    worst = std::max(worst, e.error);
  }
  md << "- perception error (each object to the nearest perceived one, every pair): ";
  if (errors_.empty())
    md << "nothing perceived";
  else
    md << "mean " << std::setprecision(3) << 100 * sum / static_cast<double>(errors_.size())
       << " cm, max " << 100 * worst << " cm over " << errors_.size() << " samples";
  md << "; " << untracked_ << " samples without a perceived object\n";
  if (world.approach_outcomes().empty()) return md.str();
  md << "\n| # | target | perception error, mean [cm] | max [cm] | samples |\n"
     << "|---|---|---|---|---|\n";
  int i = 0;
  for (const ApproachOutcome& a : world.approach_outcomes()) {
    double s = 0, m = 0;
    int n = 0;
    for (const Sample& e : errors_)
      if (e.time >= a.start && e.time <= a.end) {
        s += e.error;
        m = std::max(m, e.error);
        ++n;
      }
    md << "| " << ++i << " | " << skin_part_name(a.part) << ":" << a.slot << " | ";
    if (n > 0)
      md << std::setprecision(3) << 100 * s / n << " | " << 100 * m << " | " << n << " |\n";
    else
      md << "- | - | 0 |\n";
  }
  return md.str();
}

}  // namespace periskin::app
