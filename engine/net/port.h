// A YARP port served by Periskin: it has a name in the name server, listens, and accepts what
// real YARP programs send it.
//
// [SECTION] What arrives      Received: one message, from any carrier, in arrival order
// [SECTION] Port              listener, registration, inbound connections, outputs, admin
//
// Inbound connections are told apart by their first bytes:
//   'Y' 'A'      tcp / fast_tcp: data ("~D", "~d" with a reply), "~r" (the peer wants to read
//                from us: the connection becomes one of our outputs), "q"
//   "CONNACK "   text_ack: admin ("a": [list] [out] "B", [add] "tcp://B", [del] "B") and data
//                ("d") with one reply line and "<ACK>", as `yarp connect` / `yarp rpc` use it
//   "CONNECT "   text: data lines, and the legacy "/B" line that adds an output to /B
// Each output has its own writer thread and a bounded queue, so a slow reader never blocks the
// writer nor the others: it loses its oldest messages, and the drops are counted.
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include "net/bottle.h"
#include "net/bounded_queue.h"
#include "net/connection.h"
#include "net/inbound_connections.h"
#include "net/inbound_connections.h"
#include "net/name_client.h"
#include "net/socket.h"

namespace periskin::net {

// ---- [SECTION] What arrives ----------------------------------------------------------------

struct Received {
  std::uint64_t sequence = 0;  // arrival order at this port, from 1
  std::string sender;          // the sender name of the connection
  std::string envelope;        // "seq time" of a Stamp, empty when none
  std::string content;         // the Bottle's binary form (text carriers are converted)
};

// ---- [SECTION] Port ------------------------------------------------------------------------

struct PortOptions {
  std::string name;                  // "/periskin/pps_events_aggreg:o"
  std::string host = "127.0.0.1";    // listening address: loopback unless the user names another
  int port = 0;                      // 0: any free port
  std::int32_t header_port = 0;      // the number our header replies carry (0: the listening port;
                                     // YARP ignores it, the trace tests set the recorded one)
  Duration timeout{2000};            // every blocking step of a connection
  Duration idle{30000};              // an inbound connection silent this long is dropped
  std::size_t input_capacity = 256;  // messages kept for the consumer
  std::size_t output_capacity = 16;  // messages queued per output
  WireLimits limits;
  std::optional<Endpoint> name_server;  // registers there (and unregisters on close)
  PortAnnouncement announcement;
};

struct OutputStatus {
  std::string target;  // the reader's name
  Carrier carrier = Carrier::Tcp;
  bool alive = true;
  std::uint64_t sent = 0;
  std::uint64_t dropped = 0;
  std::string error;
};

class Port {
 public:
  explicit Port(PortOptions options);
  ~Port();
  Port(const Port&) = delete;
  Port& operator=(const Port&) = delete;

  const std::string& name() const { return options_.name; }
  Endpoint endpoint() const { return {options_.host, listener_.port()}; }

  // -- input: what writers sent (text carriers included), oldest dropped when full
  BoundedQueue<Received>& input() { return input_; }
  // Answers "~d" and text_ack "d" requests; without one, requests are queued like data and
  // answered with nothing (what `yarp read` does).
  void set_reply_handler(std::function<std::optional<Bottle>(const Bottle&)> handler);

  // -- output: to every connected reader
  void write(const Bottle& b, const std::string& envelope = {});
  void write_vector(std::span<const double> v, const std::string& envelope = {});
  void write_message(std::string message);  // already encoded (wire.h)
  // Connects to a reader ("/r", "tcp://r", "fast_tcp://r") found in the name server, as the
  // admin [add] does. Throws Error when it cannot.
  void connect_to(const std::string& target);
  bool disconnect_from(const std::string& target);
  bool has_output(const std::string& target) const;
  std::vector<OutputStatus> outputs() const;

  // Problems seen (garbage, caps exceeded, peers gone), newest last, at most 32.
  std::vector<std::string> errors() const;
  std::uint64_t connections_accepted() const { return accepted_; }

  // Serves one inbound connection until it ends (the accept thread calls it; tests too).
  void serve(Socket socket);
  // Closes every output (with "q"), stops accepting, unregisters. Also done by the destructor.
  void close();

 private:
  struct Output;
  void dispatch(Socket socket);
  void serve_binary(Stream stream);
  void serve_text(Stream stream, bool with_ack);
  Bottle admin(const Bottle& request);
  std::optional<Bottle> reply_for(const Bottle& request);
  void add_output(std::unique_ptr<Connection> connection, const std::string& target);
  void note_error(const std::string& what);
  void push_input(const std::string& sender, const std::string& envelope, std::string content);

  PortOptions options_;
  Listener listener_;
  BoundedQueue<Received> input_;
  std::atomic<std::uint64_t> sequence_{0};
  std::atomic<std::uint64_t> accepted_{0};
  std::function<std::optional<Bottle>(const Bottle&)> reply_handler_;
  mutable std::mutex mutex_;  // outputs_, errors_, reply_handler_
  std::vector<std::shared_ptr<Output>> outputs_;
  std::vector<std::string> errors_;
  std::atomic<bool> closing_{false};
  InboundConnections inbound_;
  bool registered_ = false;
};

}  // namespace periskin::net
