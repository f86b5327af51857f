#include "sim/realtime.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "sim/world.h"

namespace periskin {

namespace {
constexpr double kSteps[] = {0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0};
}

void RealtimeStepper::set_speed(double s) {
  if (!std::isfinite(s)) return;
  speed_ = std::clamp(s, kMinSpeed, kMaxSpeed);
}

void RealtimeStepper::faster() {
  for (double s : kSteps)
    if (s > speed_ + 1e-9) {
      speed_ = s;
      return;
    }
}

void RealtimeStepper::slower() {
  for (auto it = std::rbegin(kSteps); it != std::rend(kSteps); ++it)
    if (*it < speed_ - 1e-9) {
      speed_ = *it;
      return;
    }
}

int RealtimeStepper::advance(World& world, double wall_dt, double budget,
                             const std::function<void()>& after_tick) {
  using clock = std::chrono::steady_clock;
  int ticks = 0;
  const auto start = clock::now();
  while (pending_ticks_ > 0) {
    world.step();
    if (after_tick) after_tick();
    --pending_ticks_;
    ++ticks;
  }
  if (paused_ || !(wall_dt > 0)) {
    debt_ = 0;
    achieved_ = paused_ ? 0.0 : achieved_;
    return ticks;
  }
  // The simulation keeps its speed at any frame rate, slow frames included (software GL
  // may take half a second a frame): a frame of up to 1 s is owed in full, a longer
  // stall (a window dragged) only 1 s of it.
  const double owed = std::clamp(wall_dt, 0.25, 1.0);
  debt_ = std::min(debt_ + wall_dt * speed_, owed * speed_ + World::kTimeStep);
  int run = 0;
  while (debt_ >= World::kTimeStep * (1 - 1e-9)) {
    world.step();
    if (after_tick) after_tick();
    debt_ -= World::kTimeStep;
    ++run;
    if ((run & 15) == 0 && std::chrono::duration<double>(clock::now() - start).count() > budget) {
      debt_ = 0;  // could not keep up: the achieved speed shows it
      break;
    }
  }
  ticks += run;
  const double sim_rate = run * World::kTimeStep / wall_dt;
  achieved_ = achieved_ <= 0 ? sim_rate : 0.9 * achieved_ + 0.1 * sim_rate;
  return ticks;
}

}  // namespace periskin
