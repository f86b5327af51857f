// Serving what connects to a listener: one thread per connection, at most a fixed number at
// once (past it a connection is refused, and the refusal reported), every one of them woken and
// joined when the server stops. Periskin's ports and its name server both serve this way.
#pragma once

#include <atomic>
#include <functional>
#include <list>
#include <mutex>
#include <set>
#include <string>
#include <thread>

#include "net/socket.h"

namespace periskin::net {

class InboundConnections {
 public:
  using Handler = std::function<void(Socket)>;
  using Report = std::function<void(const std::string&)>;

  // `listener` must outlive this object. Nothing is accepted before start().
  InboundConnections(Listener& listener, std::size_t max_connections, Handler handler, Report on_refused = {});
  ~InboundConnections();
  InboundConnections(const InboundConnections&) = delete;
  InboundConnections& operator=(const InboundConnections&) = delete;

  void start();
  // Stops accepting, wakes every connection being served (its reads fail at once) and joins them.
  void stop();
  // Serves one connection on the calling thread, woken by stop() like the others (the trace
  // tests hand sockets in this way).
  void serve_here(Socket socket);
  bool stopping() const { return stopping_; }

 private:
  struct Worker {
    std::thread thread;
    std::atomic<bool> done{false};
  };
  void accept_loop();

  Listener& listener_;
  std::size_t max_;
  Handler handler_;
  Report on_refused_;
  std::atomic<bool> stopping_{false};
  std::thread acceptor_;
  std::mutex mutex_;
  std::list<Worker> workers_;
  std::multiset<int> live_;  // descriptors being served
};

}  // namespace periskin::net
