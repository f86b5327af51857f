// The live link to a real iCub (or iCub_SIM): one reader thread per port, and a take() that the
// tick calls to hand the newest frames over at a point of its choosing. Nothing here blocks the
// caller: the readers connect, lose the robot and find it again on their own threads.
//
// Ports read (robot prefix "icub" by default, "icubSim" for the simulator):
//   /<robot>/{torso,left_arm,right_arm,head}/state:o     joints (degrees, port order)
//   /<robot>/skin/<part>_comp                             skin (0..255 per slot)
//   an events port (visuoTactileWrapper) and / or a point port ("x y z")   objects
// Recording writes every message of every port, as it is taken, to a dataDumper log per port.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "net/dumper_log.h"
#include "net/remote_reader.h"
#include "sim/robot_ports.h"

namespace periskin {

struct RobotLinkOptions {
  net::Endpoint name_server;
  std::string robot = "icub";
  std::string local_prefix = "/periskin";  // our reader names: /periskin/icub/torso/state:o:i ...
  bool joints = true;
  std::vector<SkinPartId> skin_parts{std::begin(kAllSkinParts), std::end(kAllSkinParts)};
  std::string events_port;  // visuoTactileWrapper's events (empty: none)
  std::string point_port;   // a plain "x y z" point (empty: none)
  net::Carrier carrier = net::Carrier::FastTcp;
  bool lossless = false;    // readers wait rather than drop when the tick falls behind
  net::Duration first_backoff{100};
  net::Duration max_backoff{2000};
};

// What one take() hands over: the newest frame of each port that sent something since the last.
struct RobotSample {
  int joint_frames = 0;  // frames taken from the joint ports (all, not only the newest)
  int skin_frames = 0;
  std::vector<std::pair<SkinPartId, std::vector<double>>> pressures;  // per taxel, part.taxels order
  std::optional<std::vector<VisualEvent>> objects;
  std::vector<std::string> errors;  // frames that did not decode (port: what is wrong)
};

class RobotLink {
 public:
  RobotLink(RobotLinkOptions options, const SkinModel& skin);
  ~RobotLink();

  // Drains every port (in a fixed order: joints, skin, objects), applies the newest joint frames
  // to `q` and returns the rest. Never blocks.
  RobotSample take(JointVector& q);

  struct PortRow {
    std::string port;
    std::string kind;  // "joints", "skin", "events", "point"
    net::ReaderStatus status;
    std::size_t waiting = 0;  // messages received and not yet taken: the next take() gets them
  };
  std::vector<PortRow> ports() const;
  // True when every port is connected.
  bool all_connected() const;
  const RobotLinkOptions& options() const { return options_; }

  // One dataDumper log per port under `directory` (a folder per port, named after it).
  void start_recording(const std::filesystem::path& directory, double now);
  void stop_recording(double now);
  bool recording() const { return !recorders_.empty(); }
  std::filesystem::path recording_directory() const { return recording_dir_; }

 private:
  enum class Kind { Joints, Skin, Events, Point };
  struct Link {
    Kind kind;
    JointPart joint_part = JointPart::Torso;
    SkinPartId skin_part = SkinPartId::LeftForearm;
    std::unique_ptr<net::RemoteReader> reader;
  };
  RobotLinkOptions options_;
  std::vector<SkinPart> skin_;
  std::vector<Link> links_;
  std::vector<std::unique_ptr<net::DumperLogWriter>> recorders_;  // parallel to links_ when recording
  std::filesystem::path recording_dir_;
};

// "/icub/skin/left_forearm_comp" -> "icub_skin_left_forearm_comp" (a folder name).
std::string port_folder_name(const std::string& port);

}  // namespace periskin
