// POSIX sockets behind deadlines: every wait is a poll() with a timeout, never a bare blocking call.
#include "net/socket.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace periskin::net {

NetError::NetError(Reason reason, const std::string& message, const std::string& where)
    : Error(message, SourceLocation(where)), reason_(reason) {}

namespace {

int remaining_ms(Clock::time_point deadline) {
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
  if (left <= 0) return 0;
  return left > 60'000 ? 60'000 : static_cast<int>(left);
}

// Waits for `events` on fd until the deadline; false on timeout.
bool wait_for(int fd, short events, Clock::time_point deadline) {
  for (;;) {
    pollfd p{fd, events, 0};
    const int ms = remaining_ms(deadline);
    const int r = ::poll(&p, 1, ms);
    if (r > 0) return true;
    if (r == 0) {
      if (Clock::now() >= deadline) return false;
      continue;  // the 60 s slice ended early
    }
    if (errno != EINTR) throw NetError(NetError::Reason::Io, std::string("poll: ") + std::strerror(errno));
  }
}

void set_nonblocking(int fd) {
  const int flags = ::fcntl(fd, F_GETFL, 0);
  ::fcntl(fd, F_SETFL, flags | O_NONBLOCK);
}

sockaddr_in resolve(const Endpoint& e) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(e.port));
  if (e.port <= 0 || e.port > 65535) {
    throw NetError(NetError::Reason::Resolve, "bad port " + std::to_string(e.port) + " for " + e.host);
  }
  if (::inet_pton(AF_INET, e.host.c_str(), &a.sin_addr) == 1) return a;
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* res = nullptr;
  if (::getaddrinfo(e.host.c_str(), nullptr, &hints, &res) != 0 || res == nullptr) {
    throw NetError(NetError::Reason::Resolve, "cannot resolve host '" + e.host + "'");
  }
  a.sin_addr = reinterpret_cast<sockaddr_in*>(res->ai_addr)->sin_addr;
  ::freeaddrinfo(res);
  return a;
}

}  // namespace

Socket::~Socket() { close(); }

Socket& Socket::operator=(Socket&& o) noexcept {
  if (this != &o) {
    close();
    fd_ = o.fd_;
    o.fd_ = -1;
  }
  return *this;
}

void Socket::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

Socket Socket::connect(const Endpoint& to, Duration timeout) {
  const sockaddr_in addr = resolve(to);
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) throw NetError(NetError::Reason::Io, std::string("socket: ") + std::strerror(errno));
  Socket s(fd);
  set_nonblocking(fd);
  const int one = 1;
  ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  if (::connect(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0) {
    if (errno != EINPROGRESS) {
      const auto reason = errno == ECONNREFUSED ? NetError::Reason::Refused : NetError::Reason::Io;
      throw NetError(reason, "cannot connect to " + to.to_string() + ": " + std::strerror(errno));
    }
    if (!wait_for(fd, POLLOUT, Clock::now() + timeout)) {
      throw NetError(NetError::Reason::Timeout, "connecting to " + to.to_string() + " timed out");
    }
    int err = 0;
    socklen_t len = sizeof err;
    ::getsockopt(fd, SOL_SOCKET, SO_ERROR, &err, &len);
    if (err != 0) {
      const auto reason = err == ECONNREFUSED ? NetError::Reason::Refused : NetError::Reason::Io;
      throw NetError(reason, "cannot connect to " + to.to_string() + ": " + std::strerror(err));
    }
  }
  return s;
}

std::size_t Socket::read_some(std::span<std::uint8_t> out, Clock::time_point deadline) {
  if (fd_ < 0) throw NetError(NetError::Reason::Closed, "socket closed");
  for (;;) {
    const ssize_t n = ::recv(fd_, out.data(), out.size(), MSG_DONTWAIT);
    if (n >= 0) return static_cast<std::size_t>(n);
    if (errno == EINTR) continue;
    if (errno == ECONNRESET) return 0;
    if (errno != EAGAIN && errno != EWOULDBLOCK) {
      throw NetError(NetError::Reason::Io, std::string("recv: ") + std::strerror(errno));
    }
    if (!wait_for(fd_, POLLIN, deadline)) throw NetError(NetError::Reason::Timeout, "read timed out");
  }
}

void Socket::write_all(std::string_view data, Clock::time_point deadline) {
  if (fd_ < 0) throw NetError(NetError::Reason::Closed, "socket closed");
  std::size_t done = 0;
  while (done < data.size()) {
    const ssize_t n = ::send(fd_, data.data() + done, data.size() - done, MSG_DONTWAIT | MSG_NOSIGNAL);
    if (n >= 0) {
      done += static_cast<std::size_t>(n);
      continue;
    }
    if (errno == EINTR) continue;
    if (errno == EPIPE || errno == ECONNRESET) throw NetError(NetError::Reason::Closed, "the peer closed the connection");
    if (errno != EAGAIN && errno != EWOULDBLOCK) {
      throw NetError(NetError::Reason::Io, std::string("send: ") + std::strerror(errno));
    }
    if (!wait_for(fd_, POLLOUT, deadline)) throw NetError(NetError::Reason::Timeout, "write timed out (the peer does not read)");
  }
}

void Socket::shutdown_write() {
  if (fd_ >= 0) ::shutdown(fd_, SHUT_WR);
}

void Socket::interrupt() {
  if (fd_ >= 0) ::shutdown(fd_, SHUT_RDWR);
}

void Socket::interrupt_descriptor(int fd) {
  if (fd >= 0) ::shutdown(fd, SHUT_RDWR);
}

int Socket::local_port() const {
  sockaddr_in a{};
  socklen_t len = sizeof a;
  if (fd_ < 0 || ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len) != 0) return 0;
  return ntohs(a.sin_port);
}

std::string Socket::peer_address() const {
  sockaddr_in a{};
  socklen_t len = sizeof a;
  if (fd_ < 0 || ::getpeername(fd_, reinterpret_cast<sockaddr*>(&a), &len) != 0) return {};
  char buf[INET_ADDRSTRLEN] = {};
  ::inet_ntop(AF_INET, &a.sin_addr, buf, sizeof buf);
  return std::string(buf) + ":" + std::to_string(ntohs(a.sin_port));
}

// ---- Listener ------------------------------------------------------------------------------

Listener Listener::listen(const std::string& host, int port, int backlog) {
  Endpoint e{host, port == 0 ? 1 : port};
  sockaddr_in addr = resolve(e);
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) throw NetError(NetError::Reason::Io, std::string("socket: ") + std::strerror(errno));
  Listener l;
  l.socket_ = Socket(fd);
  const int one = 1;
  ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0) {
    throw NetError(NetError::Reason::Io, "cannot listen on " + host + ":" + std::to_string(port) + ": " + std::strerror(errno));
  }
  if (::listen(fd, backlog) != 0) {
    throw NetError(NetError::Reason::Io, std::string("listen: ") + std::strerror(errno));
  }
  set_nonblocking(fd);
  l.host_ = host;
  l.port_ = l.socket_.local_port();
  return l;
}

std::optional<Socket> Listener::accept(Duration timeout) {
  const int lfd = socket_.descriptor();
  if (lfd < 0) return std::nullopt;
  const Clock::time_point deadline = Clock::now() + timeout;
  for (;;) {
    const int fd = ::accept4(lfd, nullptr, nullptr, SOCK_CLOEXEC);
    if (fd >= 0) {
      set_nonblocking(fd);
      const int one = 1;
      ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
      return Socket(fd);
    }
    if (errno == EINTR || errno == ECONNABORTED) continue;
    if (errno != EAGAIN && errno != EWOULDBLOCK) return std::nullopt;  // interrupted or closed
    if (!wait_for(lfd, POLLIN, deadline)) return std::nullopt;
  }
}

// ---- Stream --------------------------------------------------------------------------------

bool Stream::fill(Clock::time_point deadline) {
  std::uint8_t buf[16384];
  const std::size_t n = socket_.read_some(buf, deadline);
  if (n == 0) return false;
  buffer_.append(reinterpret_cast<const char*>(buf), n);
  return true;
}

std::string Stream::read_exact(std::size_t n, Duration timeout) {
  const auto deadline = Clock::now() + timeout;
  while (buffer_.size() < n) {
    if (!fill(deadline)) throw NetError(NetError::Reason::Closed, "the peer closed the connection");
  }
  std::string out = buffer_.substr(0, n);
  buffer_.erase(0, n);
  return out;
}

std::string Stream::read_line(Duration timeout, std::size_t max_bytes) {
  const auto deadline = Clock::now() + timeout;
  for (;;) {
    const std::size_t nl = buffer_.find('\n');
    if (nl != std::string::npos) {
      std::string line = buffer_.substr(0, nl);
      buffer_.erase(0, nl + 1);
      if (!line.empty() && line.back() == '\r') line.pop_back();
      return line;
    }
    if (buffer_.size() > max_bytes) {
      throw NetError(NetError::Reason::Protocol, "line longer than " + std::to_string(max_bytes) + " bytes");
    }
    if (!fill(deadline)) throw NetError(NetError::Reason::Closed, "the peer closed the connection");
  }
}

std::string Stream::read_available(std::size_t max, Duration timeout) {
  if (buffer_.empty() && !fill(Clock::now() + timeout)) return {};
  const std::size_t n = std::min(max, buffer_.size());
  std::string out = buffer_.substr(0, n);
  buffer_.erase(0, n);
  return out;
}

std::string Stream::peek(std::size_t n, Duration timeout) {
  const auto deadline = Clock::now() + timeout;
  while (buffer_.size() < n) {
    if (!fill(deadline)) break;
  }
  return buffer_.substr(0, std::min(n, buffer_.size()));
}

bool Stream::at_end(Duration timeout) {
  if (!buffer_.empty()) return false;
  return !fill(Clock::now() + timeout);
}

}  // namespace periskin::net
