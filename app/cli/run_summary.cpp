#include "app/cli/run_summary.h"

#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

namespace periskin::app {

std::string run_summary(const World& world, const RunDescription& run) {
  const World::Counters& c = world.counters();
  std::ostringstream md;
  md << "# periskin run: " << run.name << "\n\n"
     << "- scene: `" << run.scene_file << "`, seed " << run.seed << "\n"
     << "- simulated: " << world.time() << " s (" << world.ticks() << " ticks of 1 ms) in "
     << std::setprecision(3) << run.wall << " s wall: " << std::setprecision(3)
     << (run.wall > 0 ? world.time() / run.wall : 0) << "x real time\n"
     << "- approaches: " << c.approaches << " (" << c.approach_touches << " pressed the skin, "
     << c.approach_misses << " did not); throws: " << c.throws << "; refusals: " << c.refusals
     << "\n"
     << "- contact onsets: " << c.contacts << "; learned events: " << c.learned_events << "\n\n"
     << "| part | virtual taxels | samples learned | contacts |\n|---|---|---|---|\n";
  for (std::size_t p = 0; p < world.skin().parts().size(); ++p) {
    const SkinPart& part = world.skin().parts()[p];
    const auto it = c.part_contacts.find(part.id);
    md << "| " << part.name << " | " << world.pps().part(p).size() << " | "
       << world.pps().part(p).total_samples() << " | "
       << (it == c.part_contacts.end() ? 0 : it->second) << " |\n";
  }
  if (!world.approach_outcomes().empty()) {
    const ApproachTally t = tally(world.approach_outcomes());
    md << "\n## Approaches\n\n| # | target | start [s] | end [s] | pressed the skin | hit the body "
          "| closest [cm] |\n"
       << "|---|---|---|---|---|---|---|\n";
    int i = 0;
    for (const ApproachOutcome& a : world.approach_outcomes()) {
      md << "| " << ++i << " | " << skin_part_name(a.part) << ":" << a.slot << " | "
         << std::setprecision(4) << a.start << " | " << a.end << " | "
         << (a.touched ? std::string(skin_part_name(*a.touched_part)) : std::string("no")) << " | "
         << (a.bumped ? a.bumped_link : std::string("no")) << " | " << std::setprecision(3)
         << 100 * a.min_distance << " |\n";
    }
    md << "\n"
       << t.touched << " of " << t.approaches << " approaches pressed the skin, " << t.bumped
       << " hit the body elsewhere";
    if (std::isfinite(t.closest))
      md << "; the smallest distance kept by the others: " << std::setprecision(3)
         << 100 * t.closest << " cm";
    md << ".\n";
  }
  md << run.perception;
  if (run.controlled) md << "\n![control](control.png)\n";
  md << "\nRun completed: every output this run writes is in place.\n";
  return md.str();
}

}  // namespace periskin::app
