// A World on a robot, as `periskin connect` / `periskin replay` and the Connect panel run it:
// the feed plugged in as the World's body and perception (sim/robot_source.h), Periskin's
// outputs served on the robot's network (sim/robot_outputs.h) while connected, and recording.
//
// [SECTION] Outputs   what a World publishes: pps_events_aggreg lists, skinGui frames
// [SECTION] Session   RobotSession
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sim/robot_outputs.h"
#include "sim/robot_source.h"

namespace periskin {

class World;

// ---- [SECTION] Outputs ---------------------------------------------------------------------

// One event per part with a taxel over `threshold` (the PPS threshold), as visuoTactileRF's
// pps_events_aggreg: the activation-weighted mean of those taxels' positions and normals, in
// the part's link frame and in the root frame (the BELIEVED body: where Periskin thinks the
// skin is), magnitude = the part's largest activation.
std::vector<PartActivationEvent> part_activation_events(const World& world, double threshold);
// A part's activations per taxel (part.taxels order), from the World's per-slot state.
std::vector<double> part_taxel_activations(const World& world, std::size_t part);

// ---- [SECTION] Session ---------------------------------------------------------------------

struct RobotSessionOptions {
  // Serve /periskin/pps_events_aggreg:o and /periskin/skinGui/<part>:o (at the name server of
  // the link, or of `outputs.name_server` on a replay; none: not served).
  bool serve_outputs = true;
  RobotOutputsOptions outputs;
  double publish_period = 0.02;  // s of World time between publications (50 Hz)
};

class RobotSession {
 public:
  // Plugs the live robot into `world` (its readers start connecting on their own threads).
  static std::unique_ptr<RobotSession> connect(World& world, RobotLinkOptions link,
                                               RobotSessionOptions options);
  // Plugs a dataDumper log into `world`; throws Error (file:line:col) on a malformed log.
  static std::unique_ptr<RobotSession> replay(World& world, const std::filesystem::path& log,
                                              RobotSessionOptions options);
  ~RobotSession();

  RobotFeed& feed() { return *feed_; }
  const RobotFeed& feed() const { return *feed_; }
  // Null when not served (disconnected, a replay without a name server, or the name server
  // refused: outputs_error() says why).
  const RobotOutputs* outputs() const { return outputs_.get(); }
  const std::string& outputs_error() const { return outputs_error_; }

  // After the World stepped: publishes when a publication is due (World time). Never blocks
  // (each reader of an output has its own queue).
  void publish(const World& world);

  // Live robot: closes / opens the readers and the outputs.
  void disconnect();
  void connect(std::optional<RobotLinkOptions> link = std::nullopt);
  // Live robot: one dataDumper log per port under `directory` (RobotLink::start_recording).
  void start_recording(const std::filesystem::path& directory);
  void stop_recording();
  bool recording() const;

 private:
  RobotSession(std::shared_ptr<RobotFeed> feed, RobotSessionOptions options);
  void open_outputs();

  std::shared_ptr<RobotFeed> feed_;
  RobotSessionOptions options_;
  std::unique_ptr<RobotOutputs> outputs_;
  std::string outputs_error_;
  double next_publish_ = 0;
};

}  // namespace periskin
