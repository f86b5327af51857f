// The paper's Figs. 10 and 11 for a run: the taxels that voted, over time.
//   top:    distance D of the object from each voting taxel (cm), with the time
//           the controller commanded a motion shaded;
//   bottom: their activations with the threshold line, with touches shaded red.
#pragma once

#include <string>

#include "plot/figure.h"
#include "sim/control_trace.h"
#include "sim/world.h"

namespace periskin::app {

// Empty optional-like figure (no panels drawn) is never returned: with no voter
// the figure says so in its title.
plot::Figure control_figure(const World& world, const ControlTrace& trace, const std::string& title);

}  // namespace periskin::app
