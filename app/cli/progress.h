// Progress of a long command on stderr: a bar redrawn in place on a terminal,
// a plain line every 10% otherwise (logs, CI).
#pragma once

#include <string>

namespace periskin::app {

class Progress {
 public:
  // `unit` names what is counted ("trials", "s simulated").
  Progress(std::string label, double total, std::string unit);
  void update(double done);

 private:
  std::string label_, unit_;
  double total_;
  bool tty_ = false;
  int last_percent_ = -1;
};

}  // namespace periskin::app
