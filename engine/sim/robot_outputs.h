// Periskin's output on the robot's network, for the authors' demoAvoidance and later reaction
// controllers, and for the iCub skin GUI:
//   /periskin/pps_events_aggreg:o       one list per part over the threshold, visuoTactileRF's
//                                       format (sim/robot_ports.h: pps_events_aggreg)
//   /periskin/skinGui/<part>:o          per-part activation frames in skinGui's layout (num_slots
//                                       values, 255 x activation; connect a skinGui to it)
// Ports are registered in the name server and listen on loopback unless `host` says otherwise.
// Publishing never blocks: each reader has its own queue (net/port.h).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "net/port.h"
#include "sim/robot_ports.h"

namespace periskin {

struct RobotOutputsOptions {
  net::Endpoint name_server;
  std::string prefix = "/periskin";
  std::string host = "127.0.0.1";
  std::vector<SkinPartId> skin_gui_parts{std::begin(kAllSkinParts), std::end(kAllSkinParts)};
  // Each blocking step with the name server and the readers (registering, connecting, writing).
  net::Duration timeout = net::PortOptions{}.timeout;
};

class RobotOutputs {
 public:
  explicit RobotOutputs(RobotOutputsOptions options);

  // Writes one pps_events_aggreg Bottle (only when some part is over the threshold, as
  // visuoTactileRF did) with a Stamp envelope of `time`.
  void publish_events(const std::vector<PartActivationEvent>& events, double time);
  // Writes a part's activations (per taxel, part.taxels order, 0..1) in skinGui's layout.
  void publish_skin_gui(const SkinPart& part, std::span<const double> activations, double time);

  std::string events_port_name() const;
  std::string skin_gui_port_name(SkinPartId id) const;
  net::Port& events_port() { return *events_; }
  std::vector<const net::Port*> ports() const;

 private:
  RobotOutputsOptions options_;
  std::unique_ptr<net::Port> events_;
  std::vector<std::pair<SkinPartId, std::unique_ptr<net::Port>>> skin_gui_;
  std::int32_t sequence_ = 0;
};

}  // namespace periskin
