// The paper's Figs. 10 and 11 for a run: the taxels that voted, over time.
//   top:    distance D of the object from each voting taxel (cm), with the time
//           the controller commanded a motion shaded;
//   bottom: their activations with the threshold line, with touches shaded red.
#pragma once

#include <optional>
#include <string>
#include <utility>

#include "plot/figure.h"
#include "sim/control_trace.h"
#include "sim/world.h"

namespace periskin::app {

// Lines are triangle modules (virtual taxels) one of whose taxels voted, named by
// the module's virtual taxel; with no voter the title says so.
// `window`: the time span to show (s); the whole trace when empty.
// The activation's rise is what the figure shows; the threshold crossings are ringed.
plot::Figure control_figure(const World& world, const ControlTrace& trace, const std::string& title,
                            std::optional<std::pair<double, double>> window = std::nullopt);

// summary.md's section of the same, per approach: the module that reacted first, the
// activation when the object entered its field and D when the threshold was crossed
// (ControlTrace::approach_activations). Empty without approaches.
std::string approach_activation_section(const World& world, const ControlTrace& trace);

}  // namespace periskin::app
