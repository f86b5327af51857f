#include "net/inbound_connections.h"

namespace periskin::net {

InboundConnections::InboundConnections(Listener& listener, std::size_t max_connections, Handler handler,
                                       Report on_refused)
    : listener_(listener), max_(max_connections), handler_(std::move(handler)), on_refused_(std::move(on_refused)) {}

InboundConnections::~InboundConnections() { stop(); }

void InboundConnections::start() {
  if (!acceptor_.joinable() && !stopping_) acceptor_ = std::thread([this] { accept_loop(); });
}

void InboundConnections::accept_loop() {
  while (!stopping_) {
    auto s = listener_.accept(Duration(200));
    std::lock_guard lock(mutex_);
    for (auto it = workers_.begin(); it != workers_.end();) {
      if (it->done) {
        it->thread.join();
        it = workers_.erase(it);
      } else {
        ++it;
      }
    }
    if (!s || stopping_) continue;
    if (workers_.size() >= max_) {
      if (on_refused_) on_refused_("more than " + std::to_string(max_) + " connections at once: refused one");
      continue;  // the socket closes here
    }
    Worker& w = workers_.emplace_back();
    w.thread = std::thread([this, &w, sock = std::move(*s)]() mutable {
      serve_here(std::move(sock));
      w.done = true;
    });
  }
}

void InboundConnections::serve_here(Socket socket) {
  const int fd = socket.descriptor();
  {
    std::lock_guard lock(mutex_);
    live_.insert(fd);
    // One that arrives while stopping is woken at once.
    if (stopping_) socket.interrupt();
  }
  handler_(std::move(socket));
  std::lock_guard lock(mutex_);
  live_.erase(live_.find(fd));
}

void InboundConnections::stop() {
  if (stopping_.exchange(true)) {
    if (acceptor_.joinable()) acceptor_.join();
    return;
  }
  listener_.interrupt();
  if (acceptor_.joinable()) acceptor_.join();
  std::list<Worker> workers;
  {
    std::lock_guard lock(mutex_);
    for (int fd : live_) Socket::interrupt_descriptor(fd);
    workers.swap(workers_);
  }
  for (auto& w : workers) w.thread.join();
}

}  // namespace periskin::net
