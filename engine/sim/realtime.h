// Running the fixed-step World against the wall clock: pause, single step and
// a speed factor from 0.1x to 10x, reporting the speed actually achieved
// (MuJoCo simulate's "target / achieved" readout).
#pragma once

#include <functional>

namespace periskin {

class World;

class RealtimeStepper {
 public:
  static constexpr double kMinSpeed = 0.1;
  static constexpr double kMaxSpeed = 10.0;

  double speed() const { return speed_; }
  void set_speed(double s);  // clamped to [0.1, 10]
  void faster();             // the next step of 0.1, 0.2, 0.5, 1, 2, 5, 10
  void slower();
  bool paused() const { return paused_; }
  void set_paused(bool p) { paused_ = p; }
  void toggle_pause() { paused_ = !paused_; }
  void request_step(int ticks = 1) { pending_ticks_ += ticks; }  // works while paused

  // Advances `world` for `wall_dt` seconds of wall time at the target speed,
  // spending at most `budget` seconds of wall time on it, whatever the frame rate
  // (frames up to 1 s apart are caught up in full). Returns the ticks run. `after_tick`,
  // when given, runs after each tick (what a host tallies tick by tick, as a headless run).
  int advance(World& world, double wall_dt, double budget = 0.03,
              const std::function<void()>& after_tick = {});
  // Smoothed simulated seconds per wall second over the recent frames (0 when paused).
  double achieved_speed() const { return achieved_; }

 private:
  double speed_ = 1.0;
  bool paused_ = false;
  int pending_ticks_ = 0;
  double debt_ = 0;  // simulated seconds owed to the wall clock
  double achieved_ = 0;
};

}  // namespace periskin
