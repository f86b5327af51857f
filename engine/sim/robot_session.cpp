// [SECTION] Outputs
// [SECTION] Session
#include "sim/robot_session.h"

#include <algorithm>
#include <chrono>

#include "core/error.h"
#include "sim/world.h"

namespace periskin {

// ---- [SECTION] Outputs ---------------------------------------------------------------------

std::vector<double> part_taxel_activations(const World& world, std::size_t p) {
  const SkinPart& part = world.skin().parts()[p];
  const auto& slots = world.skin_state()[p].activation;
  std::vector<double> out(part.taxels.size(), 0.0);
  for (std::size_t k = 0; k < part.taxels.size(); ++k) {
    const auto s = static_cast<std::size_t>(part.taxels[k].slot);
    if (s < slots.size()) out[k] = slots[s];
  }
  return out;
}

std::vector<PartActivationEvent> part_activation_events(const World& world, double threshold) {
  std::vector<PartActivationEvent> events;
  const auto& parts = world.skin().parts();
  for (std::size_t p = 0; p < parts.size(); ++p) {
    const SkinPart& part = parts[p];
    const std::vector<double> a = part_taxel_activations(world, p);
    double weight = 0, magnitude = 0;
    Vec3 point = Vec3::Zero(), normal = Vec3::Zero();
    for (std::size_t k = 0; k < a.size(); ++k) {
      if (!(a[k] > threshold)) continue;
      weight += a[k];
      magnitude = std::max(magnitude, a[k]);
      point += a[k] * part.taxels[k].position;
      normal += a[k] * part.taxels[k].normal;
    }
    if (weight <= 0) continue;
    PartActivationEvent e;
    e.part = part.id;
    e.link_point = point / weight;
    e.link_normal = normal.norm() > 0 ? Vec3(normal.normalized()) : Vec3::UnitZ();
    const Iso3 pose = world.believed_part_pose(part);
    e.root_point = pose * e.link_point;
    e.root_normal = pose.linear() * e.link_normal;
    e.magnitude = magnitude;
    events.push_back(e);
  }
  return events;
}

// ---- [SECTION] Session ---------------------------------------------------------------------

namespace {
// What a dataDumper writes in info.log: the wall clock.
double wall_seconds() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}
}  // namespace

RobotSession::RobotSession(std::shared_ptr<RobotFeed> feed, RobotSessionOptions options)
    : feed_(std::move(feed)), options_(std::move(options)) {}

RobotSession::~RobotSession() {
  stop_recording();
  outputs_.reset();  // unregisters the outputs before the readers go
  feed_->disconnect();
}

std::unique_ptr<RobotSession> RobotSession::connect(World& world, RobotLinkOptions link,
                                                    RobotSessionOptions options) {
  options.outputs.name_server = link.name_server;
  std::unique_ptr<RobotSession> s(
      new RobotSession(RobotFeed::live(std::move(link), world.skin()), std::move(options)));
  attach_robot(world, s->feed_);
  s->open_outputs();
  return s;
}

std::unique_ptr<RobotSession> RobotSession::replay(World& world, const std::filesystem::path& log,
                                                   RobotSessionOptions options) {
  std::unique_ptr<RobotSession> s(
      new RobotSession(RobotFeed::replay(log, world.skin()), std::move(options)));
  attach_robot(world, s->feed_);
  if (s->options_.outputs.name_server.port != 0) s->open_outputs();
  return s;
}

void RobotSession::open_outputs() {
  outputs_.reset();
  outputs_error_.clear();
  if (!options_.serve_outputs) return;
  try {
    outputs_ = std::make_unique<RobotOutputs>(options_.outputs);
  } catch (const Error& e) {
    // The name server is not there (yet): the readers keep trying on their own; the outputs
    // come with the next connect.
    outputs_error_ = std::string("outputs not served: ") + e.what();
  }
}

void RobotSession::publish(const World& world) {
  if (!outputs_ || world.time() + 1e-9 < next_publish_) return;
  next_publish_ = world.time() + options_.publish_period;
  outputs_->publish_events(part_activation_events(world, world.pps().params().threshold),
                           world.time());
  const auto& parts = world.skin().parts();
  for (std::size_t p = 0; p < parts.size(); ++p)
    outputs_->publish_skin_gui(parts[p], part_taxel_activations(world, p), world.time());
}

void RobotSession::disconnect() {
  outputs_.reset();
  feed_->disconnect();
}

void RobotSession::connect(std::optional<RobotLinkOptions> link) {
  if (!feed_->is_live()) return;
  outputs_.reset();
  feed_->connect(std::move(link));
  options_.outputs.name_server = feed_->link_options()->name_server;
  open_outputs();
}

void RobotSession::start_recording(const std::filesystem::path& directory) {
  if (RobotLink* link = feed_->link()) link->start_recording(directory, wall_seconds());
}

void RobotSession::stop_recording() {
  if (RobotLink* link = feed_->link()) link->stop_recording(wall_seconds());
}

bool RobotSession::recording() const {
  const RobotLink* link = feed_->link();
  return link && link->recording();
}

}  // namespace periskin
