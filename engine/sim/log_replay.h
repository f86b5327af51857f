// Replaying what a robot's ports said, from dataDumper logs: the offline way to "connect".
// A directory is one log (data.log + info.log, e.g. ../shared/data/skin-events-log) or a folder
// of them, one per port (what RobotLink records). What a log carries is told by its port name:
//   .../state:o           joints (torso, left_arm, right_arm, head), as RobotLink reads them
//   .../skin/<part>_comp  skin frames
//   .../skin_events:o     skinManager contacts: each listed taxel is touched with the contact's
//                         pressure until the next line
//   any other port        objects, when its first record is visual events or a point
//                         (sim/robot_ports.h: parse_visual_events)
// All logs play in step on the tick's clock (speed, pause, seek), from the earliest first record.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "net/log_playback.h"
#include "sim/robot_link.h"

namespace periskin {

class LogReplay {
 public:
  // Throws Error (with file:line:col) when a log is malformed or names a port it cannot replay.
  LogReplay(const std::filesystem::path& directory, const SkinModel& skin);

  // Moves on by `dt` seconds of simulated time (times the speed) and hands over the newest state
  // of each log, as RobotLink::take() does. Skin-event logs give a pressure vector for every
  // part they know, every call.
  RobotSample advance(double dt, JointVector& q);

  void set_speed(double s);
  double speed() const;
  void pause(bool paused);
  bool paused() const;
  void seek(double seconds);
  double position() const;
  double duration() const;
  bool finished() const;
  std::vector<std::string> ports() const;
  // Taxel ids in skin events that the loaded skin layout does not have (a different skin version).
  std::size_t unmapped_taxels() const { return unmapped_; }

 private:
  enum class Kind { Joints, Skin, SkinEvents, Objects };
  struct Track {
    Kind kind;
    JointPart joint_part = JointPart::Torso;
    SkinPartId skin_part = SkinPartId::LeftForearm;
    std::string port;
    net::LogPlayback playback;
  };
  std::vector<Track> tracks_;
  std::vector<SkinPart> skin_;
  std::size_t unmapped_ = 0;
};

}  // namespace periskin
