// Playing a dataDumper log back on the simulation's clock: at real speed or faster, paused,
// sought. Driven by the tick's time step, never by the wall clock, so a replay is deterministic.
#pragma once

#include <optional>
#include <span>

#include "net/dumper_log.h"

namespace periskin::net {

class LogPlayback {
 public:
  // Positions count from `origin` (a time in the log's clock; default: its first record), so
  // that several logs recorded together play in step from the same origin.
  explicit LogPlayback(DumperLog log, std::optional<double> origin = std::nullopt);

  const DumperLog& log() const { return log_; }
  double duration() const;  // s from the origin to the last record
  double origin() const { return origin_; }
  double position() const { return position_; }  // s since the first record
  bool finished() const { return next_ >= log_.records.size(); }

  // 1 = the robot's own pace; 0.1 .. 100 (values outside are clamped).
  void set_speed(double speed);
  double speed() const { return speed_; }
  void pause() { paused_ = true; }
  void resume() { paused_ = false; }
  bool paused() const { return paused_; }
  // Moves to `seconds` since the first record (clamped to the log); the next advance() starts
  // there, and current() is the last record at or before it.
  void seek(double seconds);

  // Moves on by `dt` seconds of simulated time times the speed (nothing while paused) and
  // returns the records passed over, in order.
  std::span<const DumperRecord> advance(double dt);
  // The last record at or before the position (nullptr before the first).
  const DumperRecord* current() const;

 private:
  DumperLog log_;
  double origin_ = 0;
  double position_ = 0;
  double speed_ = 1;
  bool paused_ = false;
  std::size_t next_ = 0;  // first record not yet returned
};

}  // namespace periskin::net
