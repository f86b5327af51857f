// A small YARP name server: the registry yarpserver keeps and its three ways of being spoken to
// (one-shot "NAME_SERVER <command>", a text-carrier session, the binary tcp carrier with or
// without the "bot" prefix), answering byte for byte as yarpserver 3.12.3 does in
// ../shared/reference/yarp/nameserver-*.trace.
//
// Periskin serves it when asked (`periskin connect` finds none running, tests, replays that
// publish ports): YARP programs can then use Periskin's ports without a yarpserver.
//
// [SECTION] NameRegistry   commands -> replies, no sockets
// [SECTION] NameServer     a listener and one thread per connection
#pragma once

#include <atomic>
#include <map>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "net/bottle.h"
#include "net/inbound_connections.h"
#include "net/socket.h"

namespace periskin::net {

// ---- [SECTION] NameRegistry ----------------------------------------------------------------

class NameRegistry {
 public:
  // `own` is the server's address (registered as /root); ports it allocates start at
  // `first_port` (yarpserver: its own port + 2).
  explicit NameRegistry(Endpoint own, int first_port = 0);

  // One command line ("query /x", "register /x ... 127.0.0.1 -1", "list", "set /x offers a b",
  // "unregister /x", "announce /x"); the reply text as yarpserver writes it. `peer_host` stands in
  // for "..." in a register.
  std::string handle(std::string_view line, const std::string& peer_host = "127.0.0.1");
  // A command that came as a Bottle on a binary connection: "bot query" answers a Bottle (its
  // serialization is returned in `bottle_reply`), the rest answer text.
  std::string handle_binary(const Bottle& command, std::string& bottle_reply, const std::string& peer_host);

  std::size_t size() const;

 private:
  struct Entry {
    std::string host;
    int port = 0;
    std::string carrier;
    std::map<std::string, std::vector<std::string>> properties;
  };
  std::string registration_line(const std::string& name, const Entry& e) const;
  Bottle query_bottle(const std::string& name) const;
  int allocate_port() const;

  Endpoint own_;
  int first_port_;
  mutable std::mutex mutex_;
  std::map<std::string, Entry> entries_;  // sorted, as yarpserver lists them
};

// ---- [SECTION] NameServer ------------------------------------------------------------------

// Serves one connection to `registry` until the peer closes or stays silent for `idle`.
// `own_port` is what the binary carrier's header reply carries (the server's port).
void serve_name_connection(Socket socket, NameRegistry& registry, std::int32_t own_port, Duration idle);

class NameServer {
 public:
  // Listens on `host`:`port` (0: any free port). Loopback unless asked otherwise.
  explicit NameServer(const std::string& host = "127.0.0.1", int port = 0);
  ~NameServer();
  NameServer(const NameServer&) = delete;
  NameServer& operator=(const NameServer&) = delete;

  Endpoint endpoint() const { return {listener_.host(), listener_.port()}; }
  NameRegistry& registry() { return registry_; }

  // Serves one connection until the peer closes or stays silent for 10 s (on the caller's
  // thread; stop() wakes it like the others).
  void serve(Socket s);
  void stop();

 private:
  Listener listener_;
  NameRegistry registry_;
  InboundConnections inbound_;
};

}  // namespace periskin::net
