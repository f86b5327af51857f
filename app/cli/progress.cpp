#include "app/cli/progress.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace periskin::app {

Progress::Progress(std::string label, double total, std::string unit)
    : label_(std::move(label)), unit_(std::move(unit)), total_(total > 0 ? total : 1.0) {
  tty_ = ::isatty(STDERR_FILENO) == 1;
}

void Progress::update(double done) {
  const int percent = std::clamp(static_cast<int>(100.0 * done / total_ + 1e-9), 0, 100);
  if (percent == last_percent_) return;
  if (tty_) {
    constexpr int kWidth = 30;
    const int filled = kWidth * percent / 100;
    std::fprintf(stderr, "\r%s [%s%s] %3d%% (%g/%g %s)", label_.c_str(),
                 std::string(filled, '#').c_str(), std::string(kWidth - filled, '.').c_str(),
                 percent, done, total_, unit_.c_str());
    if (percent >= 100) std::fputc('\n', stderr);
    std::fflush(stderr);
  } else if (percent / 10 != last_percent_ / 10 || percent == 100) {
    std::fprintf(stderr, "%s: %g/%g %s (%d%%)\n", label_.c_str(), done, total_, unit_.c_str(),
                 percent);
  }
  last_percent_ = percent;
}

}  // namespace periskin::app
