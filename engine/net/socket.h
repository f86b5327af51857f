// TCP sockets with a deadline on every blocking call. The only file of Periskin that makes
// socket system calls (net is the only layer that opens sockets).
//
// [SECTION] Errors      NetError: what went wrong (timeout, refused, closed, protocol, io)
// [SECTION] Socket      a connected stream: connect with timeout, read/write before a deadline
// [SECTION] Listener    a listening socket, loopback unless asked otherwise
// [SECTION] Stream      a Socket with an input buffer: exact reads and lines with caps
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "core/error.h"

namespace periskin::net {

using Clock = std::chrono::steady_clock;
using Duration = std::chrono::milliseconds;

// ---- [SECTION] Errors ----------------------------------------------------------------------

class NetError : public Error {
 public:
  enum class Reason { Timeout, Refused, Closed, Protocol, Io, Resolve };
  NetError(Reason reason, const std::string& message, const std::string& where = "network");
  Reason reason() const { return reason_; }

 private:
  Reason reason_;
};

struct Endpoint {
  std::string host = "127.0.0.1";  // numeric IPv4 or a host name
  int port = 0;
  std::string to_string() const { return host + ":" + std::to_string(port); }
};

// ---- [SECTION] Socket ----------------------------------------------------------------------

class Socket {
 public:
  Socket() = default;
  explicit Socket(int fd) : fd_(fd) {}
  ~Socket();
  Socket(Socket&& o) noexcept : fd_(o.fd_) { o.fd_ = -1; }
  Socket& operator=(Socket&& o) noexcept;
  Socket(const Socket&) = delete;
  Socket& operator=(const Socket&) = delete;

  // Connects within `timeout`. Throws NetError (Refused, Timeout, Resolve, Io).
  static Socket connect(const Endpoint& to, Duration timeout);

  bool valid() const { return fd_ >= 0; }
  // Reads what is available (at most `out.size()` bytes), waiting until `deadline`. Returns 0
  // when the peer closed its side. Throws NetError Timeout at the deadline.
  std::size_t read_some(std::span<std::uint8_t> out, Clock::time_point deadline);
  // Writes everything before `deadline` (a peer that stops reading makes it time out).
  void write_all(std::string_view data, Clock::time_point deadline);
  // Ends our sending direction (the peer reads end of stream).
  void shutdown_write();
  // Wakes any thread blocked on this socket and makes later calls fail; safe from another thread.
  void interrupt();
  void close();
  int local_port() const;
  std::string peer_address() const;
  int descriptor() const { return fd_; }  // for poll() in this layer only
  // interrupt() for a descriptor still owned by a Socket elsewhere (a port closing its inbound
  // connections from another thread).
  static void interrupt_descriptor(int fd);

 private:
  int fd_ = -1;
};

// ---- [SECTION] Listener --------------------------------------------------------------------

class Listener {
 public:
  Listener() = default;
  // Listens on `host` ("127.0.0.1" by default: what Periskin serves stays on this machine unless
  // the user names another address) and `port` (0: the system picks one).
  static Listener listen(const std::string& host = "127.0.0.1", int port = 0, int backlog = 16);

  // The next connection, or nothing when `timeout` passes first (or after interrupt()).
  std::optional<Socket> accept(Duration timeout);
  int port() const { return port_; }
  const std::string& host() const { return host_; }
  void interrupt() { socket_.interrupt(); }
  bool valid() const { return socket_.valid(); }

 private:
  Socket socket_;
  std::string host_;
  int port_ = 0;
};

// ---- [SECTION] Stream ----------------------------------------------------------------------

class Stream {
 public:
  explicit Stream(Socket s) : socket_(std::move(s)) {}
  Socket& socket() { return socket_; }

  void write(std::string_view data, Duration timeout) { socket_.write_all(data, Clock::now() + timeout); }
  // Exactly `n` bytes; throws NetError Closed when the peer closes first, Timeout at the deadline.
  std::string read_exact(std::size_t n, Duration timeout);
  // One line ending in "\n" (the "\r\n" or "\n" is removed). Throws Protocol past `max_bytes`.
  std::string read_line(Duration timeout, std::size_t max_bytes = 64 * 1024);
  // Up to `max` bytes: those buffered, else what one read brings. Empty at end of stream.
  std::string read_available(std::size_t max, Duration timeout);
  // Peeks at the first `n` bytes without consuming them (fewer if the peer closes first).
  std::string peek(std::size_t n, Duration timeout);
  // True when the peer closed and nothing is buffered (waits up to `timeout`).
  bool at_end(Duration timeout);

 private:
  bool fill(Clock::time_point deadline);  // false at end of stream
  Socket socket_;
  std::string buffer_;
};

}  // namespace periskin::net
