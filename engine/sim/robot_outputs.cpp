#include "sim/robot_outputs.h"

#include "net/wire.h"

namespace periskin {

namespace {
net::PortOptions port_options(const RobotOutputsOptions& o, const std::string& name) {
  net::PortOptions p;
  p.name = name;
  p.host = o.host;
  p.name_server = o.name_server;
  p.timeout = o.timeout;
  return p;
}
}  // namespace

RobotOutputs::RobotOutputs(RobotOutputsOptions options) : options_(std::move(options)) {
  events_ = std::make_unique<net::Port>(port_options(options_, events_port_name()));
  for (SkinPartId id : options_.skin_gui_parts) {
    skin_gui_.emplace_back(id, std::make_unique<net::Port>(port_options(options_, skin_gui_port_name(id))));
  }
}

std::string RobotOutputs::events_port_name() const { return options_.prefix + "/pps_events_aggreg:o"; }

std::string RobotOutputs::skin_gui_port_name(SkinPartId id) const {
  return options_.prefix + "/skinGui/" + std::string(skin_port_part_name(id)) + ":o";
}

void RobotOutputs::publish_events(const std::vector<PartActivationEvent>& events, double time) {
  if (events.empty()) return;
  events_->write(pps_events_aggreg(events), net::stamp_envelope(sequence_++, time));
}

void RobotOutputs::publish_skin_gui(const SkinPart& part, std::span<const double> activations, double time) {
  for (auto& [id, port] : skin_gui_) {
    if (id == part.id) port->write_vector(skin_gui_frame(part, activations), net::stamp_envelope(sequence_, time));
  }
}

std::vector<const net::Port*> RobotOutputs::ports() const {
  std::vector<const net::Port*> out{events_.get()};
  for (const auto& [id, port] : skin_gui_) out.push_back(port.get());
  return out;
}

}  // namespace periskin
