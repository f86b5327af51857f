// [SECTION] Feed
// [SECTION] Body
// [SECTION] Perception
// [SECTION] Plugging in
#include "sim/robot_source.h"

#include <cstdio>
#include <limits>

#include "core/error.h"
#include "sim/world.h"

namespace periskin {

namespace {
constexpr std::size_t kRecentErrors = 20;
}  // namespace

// ---- [SECTION] Feed ------------------------------------------------------------------------

RobotFeed::RobotFeed(const SkinModel& skin) : skin_(skin.parts()) {
  for (const SkinPart& part : skin_)
    slots_.emplace_back(static_cast<std::size_t>(part.num_slots), 0.0);
}

RobotFeed::~RobotFeed() = default;

std::shared_ptr<RobotFeed> RobotFeed::live(RobotLinkOptions options, const SkinModel& skin) {
  std::shared_ptr<RobotFeed> feed(new RobotFeed(skin));
  feed->live_options_ = std::move(options);
  feed->connect();
  return feed;
}

std::shared_ptr<RobotFeed> RobotFeed::replay(const std::filesystem::path& directory,
                                             const SkinModel& skin) {
  std::shared_ptr<RobotFeed> feed(new RobotFeed(skin));
  feed->replay_ = std::make_unique<LogReplay>(directory, skin);
  feed->replay_directory_ = directory;
  return feed;
}

void RobotFeed::advance(double dt, const JointVector& commanded) {
  time_ += dt;
  if (!has_joints_) joints_ = commanded;
  JointVector q = joints_;
  if (link_) {
    take(link_->take(q));
  } else if (replay_) {
    take(replay_->advance(dt, q));
  } else {
    return;
  }
  joints_ = q;
  if (!objects_.empty() && time_ - objects_time_ > params_.object_hold) {
    objects_.clear();
    ++object_updates_;
  }
}

void RobotFeed::take(const RobotSample& sample) {
  if (sample.joint_frames > 0) has_joints_ = true;
  joint_frames_ += static_cast<std::uint64_t>(sample.joint_frames);
  skin_frames_ += static_cast<std::uint64_t>(sample.skin_frames);
  for (const auto& [id, pressures] : sample.pressures) {
    for (std::size_t p = 0; p < skin_.size(); ++p) {
      if (skin_[p].id != id) continue;
      std::vector<double>& slots = slots_[p];
      std::fill(slots.begin(), slots.end(), 0.0);
      const auto& taxels = skin_[p].taxels;
      for (std::size_t k = 0; k < taxels.size() && k < pressures.size(); ++k)
        slots[static_cast<std::size_t>(taxels[k].slot)] = pressures[k];
    }
  }
  if (sample.objects) {
    ++object_messages_;
    objects_.clear();
    int id = 1;
    // The robot's visual events give a radius, never a shape: D goes to the centre
    // moved toward the skin by the radius, as the later code's.
    for (const VisualEvent& e : *sample.objects)
      objects_.push_back({id++, e.position, e.velocity, e.radius, time_, ObjectSurface{}});
    objects_time_ = time_;
    ++object_updates_;
  }
  for (const std::string& e : sample.errors) error(e);
}

void RobotFeed::error(const std::string& text) {
  ++errors_seen_;
  errors_.push_back(text);
  while (errors_.size() > kRecentErrors) errors_.pop_front();
}

void RobotFeed::disconnect() {
  link_.reset();
}

void RobotFeed::connect(std::optional<RobotLinkOptions> options) {
  if (!live_options_) return;
  if (options) live_options_ = std::move(*options);
  link_.reset();  // its readers stop (and unregister) before the new ones start
  SkinModel skin;
  skin.parts() = skin_;
  link_ = std::make_unique<RobotLink>(*live_options_, skin);
}

bool RobotFeed::all_connected() const {
  if (replay_) return true;
  return link_ && link_->all_connected();
}

std::string RobotFeed::summary() const {
  char text[256];
  if (replay_) {
    std::snprintf(text, sizeof text, "replay %s  %.1f / %.1f s%s%s",
                  replay_directory_.filename().c_str(), replay_->position(), replay_->duration(),
                  replay_->paused() ? " (paused)" : "", replay_->finished() ? " (ended)" : "");
    return text;
  }
  const std::string robot = live_options_ ? live_options_->robot : "";
  if (!link_) {
    std::snprintf(text, sizeof text, "robot /%s: disconnected", robot.c_str());
    return text;
  }
  std::size_t up = 0;
  const auto rows = link_->ports();
  for (const auto& r : rows) up += r.status.state == net::LinkState::Connected ? 1u : 0u;
  if (up == rows.size()) {
    std::snprintf(text, sizeof text, "robot /%s: %zu/%zu ports", robot.c_str(), up, rows.size());
  } else {
    std::snprintf(text, sizeof text, "robot /%s: %zu/%zu ports, %zu lost or not found (retrying)",
                  robot.c_str(), up, rows.size(), rows.size() - up);
  }
  return text;
}

// ---- [SECTION] Body ------------------------------------------------------------------------

RobotBody::RobotBody(std::shared_ptr<RobotFeed> feed, const WorldModel& model)
    : feed_(std::move(feed)), part_links_(model.part_links) {
  if (!feed_) throw Error("a robot body needs a feed");
  set_skin(model.skin);
}

std::string RobotBody::name() const {
  return feed_->is_live() ? "robot (YARP)" : "robot (replayed log)";
}

void RobotBody::command(const JointVector& q, std::span<const Iso3> link_poses, BodyMotion) {
  commanded_ = q;
  link_poses_.assign(link_poses.begin(), link_poses.end());
}

void RobotBody::advance(double dt) {
  feed_->advance(dt, commanded_);
  ++ticks_;
  const RobotTouchParams& params = feed_->params();
  const auto& values = feed_->slot_values();
  contacts_.clear();
  const auto& parts = skin_.parts();
  for (std::size_t p = 0; p < parts.size() && p < values.size(); ++p) {
    const SkinPart& part = parts[p];
    std::vector<double>& out = tactile_[p];
    SkinContact c;
    Vec3 sum_point = Vec3::Zero(), sum_normal = Vec3::Zero();
    const bool placed = p < part_links_.size() && part_links_[p] >= 0 &&
                        static_cast<std::size_t>(part_links_[p]) < link_poses_.size();
    const Iso3 pose = placed ? link_poses_[static_cast<std::size_t>(part_links_[p])]
                             : Iso3::Identity();
    for (std::size_t s = 0; s < out.size(); ++s) {
      const double v = s < values[p].size() ? values[p][s] : 0.0;
      out[s] = v > params.contact_threshold ? v : 0.0;
      if (out[s] <= 0) continue;
      const int k = part.slot_to_taxel[s];
      if (k < 0) continue;  // a value on a slot without a taxel shows nothing
      const Taxel& t = part.taxels[static_cast<std::size_t>(k)];
      c.slots.push_back(static_cast<int>(s));
      c.pressures.push_back(v);
      sum_point += pose * t.position;
      sum_normal += pose.linear() * t.normal;
    }
    if (static_cast<int>(c.slots.size()) < std::max(1, params.min_contact_taxels)) continue;
    c.part = part.id;
    c.link = placed ? part_links_[p] : -1;
    c.tick = ticks_;
    c.point = sum_point / static_cast<double>(c.slots.size());
    c.normal = sum_normal.norm() > 0 ? Vec3(sum_normal.normalized()) : Vec3::UnitZ();
    // Which object touched: the real skin cannot tell; the one seen nearest the contact
    // (the original learned from the one object its eyes tracked).
    double best = std::numeric_limits<double>::infinity();
    for (const TrackedObject& o : feed_->objects()) {
      const double d = (o.position - c.point).norm();
      if (d < best) {
        best = d;
        c.object = o.id;
      }
    }
    contacts_.push_back(std::move(c));
  }
}

std::optional<JointVector> RobotBody::measured_joints() const {
  if (!feed_->has_joints()) return std::nullopt;
  return feed_->joints();
}

void RobotBody::set_skin(const SkinModel& skin) {
  skin_ = skin;
  tactile_.clear();
  for (const SkinPart& part : skin_.parts())
    tactile_.emplace_back(static_cast<std::size_t>(part.num_slots), 0.0);
}

// ---- [SECTION] Perception ------------------------------------------------------------------

RobotPerception::RobotPerception(std::shared_ptr<RobotFeed> feed) : feed_(std::move(feed)) {
  if (!feed_) throw Error("a robot perception needs a feed");
}

void RobotPerception::update(double time, std::span<const TrueObject>, Rng&) {
  if (feed_->object_updates() == seen_updates_) return;
  seen_updates_ = feed_->object_updates();
  objects_ = feed_->objects();
  for (TrackedObject& o : objects_) o.stamp = time;
}

std::string RobotPerception::name() const {
  return feed_->is_live() ? "robot visual events (YARP)" : "robot visual events (replayed log)";
}

// ---- [SECTION] Plugging in -----------------------------------------------------------------

void attach_robot(World& world, std::shared_ptr<RobotFeed> feed) {
  // Periskin sends the robot no motor commands: the body is where its encoders say, so the
  // avoidance / reaching controller and the gaze are off (a reaction controller such as
  // demoAvoidance acts on /periskin/pps_events_aggreg:o instead).
  world.set_control_mode(ControlMode::Off);
  GazeParams gaze = world.gaze().params();
  gaze.enabled = false;
  world.set_gaze_params(gaze);
  world.set_body(std::make_unique<RobotBody>(feed, world.model()));
  world.set_perception(std::make_unique<RobotPerception>(std::move(feed)));
}

}  // namespace periskin
