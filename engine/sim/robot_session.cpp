// [SECTION] Outputs
// [SECTION] Session
#include "sim/robot_session.h"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>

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

// The session's name-server work, one task at a time in the order asked (so the old outputs
// are unregistered before the new ones register under the same names). The thread holds a
// shared_ptr to this: when the session goes before the work is done, it finishes on its own.
struct RobotSession::Worker {
  std::mutex mutex;
  std::condition_variable changed;
  std::deque<std::function<void()>> tasks;
  bool busy = false;
  bool quitting = false;
  // The registration asked for last (a newer connect or disconnect makes older ones stale).
  std::uint64_t generation = 0;
  bool result_ready = false;
  std::unique_ptr<RobotOutputs> result;
  std::string result_error;
  std::thread thread;

  void post(std::function<void()> task) {
    {
      std::lock_guard lock(mutex);
      tasks.push_back(std::move(task));
    }
    changed.notify_all();
  }
  bool idle() const { return tasks.empty() && !busy; }

  static void run(const std::shared_ptr<Worker>& self) {
    std::unique_lock lock(self->mutex);
    for (;;) {
      self->changed.wait(lock, [&] { return self->quitting || !self->tasks.empty(); });
      if (self->tasks.empty()) return;  // quitting, nothing left
      std::function<void()> task = std::move(self->tasks.front());
      self->tasks.pop_front();
      self->busy = true;
      lock.unlock();
      task();
      task = nullptr;  // what it owned goes here, off the lock
      lock.lock();
      self->busy = false;
      self->changed.notify_all();
    }
  }
};

RobotSession::RobotSession(std::shared_ptr<RobotFeed> feed, RobotSessionOptions options)
    : feed_(std::move(feed)), options_(std::move(options)), worker_(std::make_shared<Worker>()) {
  worker_->thread = std::thread([w = worker_] { Worker::run(w); });
}

RobotSession::~RobotSession() {
  stop_recording();
  close_outputs();  // unregisters the outputs before the readers go
  stop_readers();
  std::unique_lock lock(worker_->mutex);
  worker_->quitting = true;
  worker_->changed.notify_all();
  const bool done = worker_->changed.wait_for(lock, kExitWait, [&] { return worker_->idle(); });
  lock.unlock();
  if (done) {
    worker_->thread.join();
  } else {
    worker_->thread.detach();  // it owns what it still works on
  }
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
  close_outputs();
  if (!options_.serve_outputs) return;
  outputs_state_ = OutputsState::Registering;
  std::uint64_t generation = 0;
  {
    std::lock_guard lock(worker_->mutex);
    generation = worker_->generation;
  }
  worker_->post([w = worker_.get(), generation, options = options_.outputs] {
    {
      std::lock_guard lock(w->mutex);
      if (w->generation != generation || w->quitting) return;  // asked and then given up
    }
    std::unique_ptr<RobotOutputs> outputs;
    std::string error;
    try {
      outputs = std::make_unique<RobotOutputs>(options);
    } catch (const Error& e) {
      // The name server is not there (yet): the readers keep trying on their own; the outputs
      // come with the next connect.
      error = std::string("outputs not served: ") + e.what();
    }
    std::lock_guard lock(w->mutex);
    if (w->generation != generation) return;  // stale: unregistered as `outputs` goes
    w->result_ready = true;
    w->result = std::move(outputs);
    w->result_error = std::move(error);
  });
}

void RobotSession::close_outputs() {
  std::unique_ptr<RobotOutputs> stale;
  {
    std::lock_guard lock(worker_->mutex);
    ++worker_->generation;
    worker_->result_ready = false;
    stale = std::move(worker_->result);
  }
  if (stale) worker_->post([o = std::shared_ptr<RobotOutputs>(std::move(stale))]() mutable { o.reset(); });
  if (outputs_) worker_->post([o = std::shared_ptr<RobotOutputs>(std::move(outputs_))]() mutable { o.reset(); });
  outputs_error_.clear();
  outputs_state_ = OutputsState::Off;
}

void RobotSession::stop_readers() {
  if (std::unique_ptr<RobotLink> link = feed_->release_link())
    worker_->post([l = std::shared_ptr<RobotLink>(std::move(link))]() mutable { l.reset(); });
}

void RobotSession::poll() {
  std::lock_guard lock(worker_->mutex);
  if (!worker_->result_ready) return;
  worker_->result_ready = false;
  outputs_ = std::move(worker_->result);
  outputs_error_ = std::move(worker_->result_error);
  outputs_state_ = outputs_ ? OutputsState::Served : OutputsState::Failed;
}

bool RobotSession::wait_for_outputs(std::chrono::milliseconds timeout) {
  if (outputs_state_ == OutputsState::Registering) {
    std::unique_lock lock(worker_->mutex);
    worker_->changed.wait_for(lock, timeout, [&] { return worker_->result_ready; });
  }
  poll();
  return outputs_state_ != OutputsState::Registering;
}

void RobotSession::publish(const World& world) {
  poll();
  if (!outputs_ || world.time() + 1e-9 < next_publish_) return;
  next_publish_ = world.time() + options_.publish_period;
  outputs_->publish_events(part_activation_events(world, world.pps().params().threshold),
                           world.time());
  const auto& parts = world.skin().parts();
  for (std::size_t p = 0; p < parts.size(); ++p)
    outputs_->publish_skin_gui(parts[p], part_taxel_activations(world, p), world.time());
}

void RobotSession::disconnect() {
  close_outputs();
  stop_readers();
}

void RobotSession::connect(std::optional<RobotLinkOptions> link) {
  if (!feed_->is_live()) return;
  close_outputs();
  stop_readers();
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
