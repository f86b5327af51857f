// Reading a remote YARP output port (the robot's encoders, skin, visual events) from a thread of
// its own, the way `yarp read` does: find the port in the name server, connect to it with our
// reader name, send "~r", then take the messages it writes. When the port goes away it is looked
// up again after a growing pause (reconnection with backoff) until it comes back.
//
// [SECTION] Backoff
// [SECTION] ReaderStatus    what the Connect panel shows: state, rate, last message, errors
// [SECTION] RemoteReader
//
// Nothing here blocks its caller: the thread hands messages over through a bounded queue, which
// the tick drains at a point of its choosing (deterministic hand-off). Every wait has a timeout.
#pragma once

#include <atomic>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "net/bounded_queue.h"
#include "net/name_client.h"
#include "net/port.h"
#include "net/wire.h"

namespace periskin::net {

// ---- [SECTION] Backoff ---------------------------------------------------------------------

// Pauses between attempts: `first`, doubling up to `max`; back to `first` after a success.
class Backoff {
 public:
  Backoff(Duration first = Duration(100), Duration max = Duration(2000)) : first_(first), max_(max), next_(first) {}
  Duration next();
  void reset() { next_ = first_; }

 private:
  Duration first_, max_, next_;
};

// ---- [SECTION] ReaderStatus ----------------------------------------------------------------

enum class LinkState { Idle, Looking, Connecting, Connected, Lost, Stopped };
const char* link_state_name(LinkState s);

struct ReaderStatus {
  LinkState state = LinkState::Idle;
  std::string source;                // the remote port
  std::string contact;               // where the name server says it is
  std::uint64_t messages = 0;
  std::uint64_t bytes = 0;
  std::uint64_t dropped = 0;         // old messages dropped because the consumer was slow
  std::uint64_t connects = 0;        // successful connections (1 + reconnections)
  double rate_hz = 0;                // messages per second over the last second or so
  std::string last_message;          // the last message in text form, cut to 160 characters
  std::string last_error;
  Clock::time_point last_message_time{};
};

// ---- [SECTION] RemoteReader ----------------------------------------------------------------

struct RemoteReaderOptions {
  std::string source;                 // "/icub/skin/left_forearm_comp"
  std::string reader_name;            // our sender name, e.g. "/periskin/skin/left_forearm:i"
  Endpoint name_server;
  Carrier carrier = Carrier::FastTcp; // what the skin GUIs use for streams
  Duration timeout{2000};             // connect and header steps
  Duration silence{3000};             // no message for this long: the link is reported lost
  std::size_t capacity = 64;          // messages kept for the consumer
  bool lossless = false;              // full queue: wait (slowing the sender) instead of dropping
  Duration first_backoff{100};
  Duration max_backoff{2000};
  WireLimits limits;
};

class RemoteReader {
 public:
  explicit RemoteReader(RemoteReaderOptions options);
  ~RemoteReader();
  RemoteReader(const RemoteReader&) = delete;
  RemoteReader& operator=(const RemoteReader&) = delete;

  BoundedQueue<Received>& messages() { return queue_; }
  ReaderStatus status() const;
  const RemoteReaderOptions& options() const { return options_; }
  void stop();

 private:
  void run();
  void read_from(Connection& c);
  void set_state(LinkState s, const std::string& error = {});

  RemoteReaderOptions options_;
  BoundedQueue<Received> queue_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;  // stop() ends a backoff pause at once
  ReaderStatus status_;
  std::deque<Clock::time_point> recent_;  // arrival times for the rate
  std::string last_content_;
  std::atomic<bool> stopping_{false};
  std::atomic<int> live_fd_{-1};
  std::uint64_t sequence_ = 0;
  std::thread thread_;
};

}  // namespace periskin::net
