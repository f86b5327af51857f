#include "net/log_playback.h"

#include <algorithm>
#include <cmath>

namespace periskin::net {

LogPlayback::LogPlayback(DumperLog log, std::optional<double> origin) : log_(std::move(log)) {
  origin_ = origin ? *origin : log_.start_time();
  // A log whose times step back a little (allowed by the reader) plays in file order; the
  // cursor uses the running maximum so that it never returns a record twice.
  double t = log_.records.empty() ? 0 : log_.records.front().time;
  for (auto& r : log_.records) {
    t = std::max(t, r.time);
    r.time = t;
  }
}

double LogPlayback::duration() const { return std::max(0.0, log_.end_time() - origin_); }

void LogPlayback::set_speed(double speed) {
  speed_ = std::isfinite(speed) ? std::clamp(speed, 0.1, 100.0) : 1.0;
}

void LogPlayback::seek(double seconds) {
  position_ = std::isfinite(seconds) ? std::clamp(seconds, 0.0, duration()) : 0.0;
  const double t = origin_ + position_;
  // Records exactly at the position have been "passed": they are current().
  next_ = static_cast<std::size_t>(
      std::upper_bound(log_.records.begin(), log_.records.end(), t,
                       [](double v, const DumperRecord& r) { return v < r.time; }) -
      log_.records.begin());
}

std::span<const DumperRecord> LogPlayback::advance(double dt) {
  if (paused_ || !(dt > 0) || log_.records.empty()) return {};
  position_ = std::min(duration(), position_ + dt * speed_);
  const double t = origin_ + position_;
  const std::size_t from = next_;
  while (next_ < log_.records.size() && log_.records[next_].time <= t) ++next_;
  return std::span<const DumperRecord>(log_.records.data() + from, next_ - from);
}

const DumperRecord* LogPlayback::current() const { return next_ == 0 ? nullptr : &log_.records[next_ - 1]; }

}  // namespace periskin::net
