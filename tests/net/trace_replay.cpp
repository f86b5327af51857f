#include "trace_replay.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <regex>
#include <sstream>
#include <thread>

#include "core/error.h"
#include "core/resources.h"

namespace periskin::testing {

using net::Clock;
using net::Duration;

std::string TraceConnection::sent_by(char who) const {
  std::string out;
  for (const auto& l : lines) {
    if (l.who == who && !l.eof) out += l.bytes;
  }
  return out;
}

std::vector<TraceConnection> parse_trace(const std::string& text, const std::string& name) {
  std::vector<TraceConnection> out;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    if (line.rfind("@ connection", 0) == 0) {
      TraceConnection c;
      c.number = static_cast<int>(out.size()) + 1;
      c.description = line;
      out.push_back(c);
      continue;
    }
    if (out.empty()) throw Error("data before the first connection", SourceLocation(name, number));
    if (line.rfind("@ eof ", 0) == 0 && line.size() >= 7) {
      out.back().lines.push_back(TraceLine{line[6], true, {}, {}});
      continue;
    }
    if (line.size() > 2 && (line[0] == '>' || line[0] == '<') && line[1] == ' ') {
      TraceLine tl;
      tl.who = line[0];
      std::string body = line.substr(2);
      const std::size_t hash = body.find("  # ");
      if (hash != std::string::npos) {
        tl.comment = body.substr(hash + 4);
        body = body.substr(0, hash);
      }
      std::istringstream hex(body);
      std::string byte;
      while (hex >> byte) tl.bytes.push_back(static_cast<char>(std::stoi(byte, nullptr, 16)));
      out.back().lines.push_back(tl);
      continue;
    }
    throw Error("bad trace line", SourceLocation(name, number, 1));
  }
  return out;
}

std::vector<TraceConnection> read_trace(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_trace(ss.str(), path.string());
}

std::filesystem::path yarp_reference(const std::string& name) {
  const std::filesystem::path shared = periskin::shared_dir();
  if (shared.empty()) return {};
  const auto p = shared / "reference" / "yarp" / name;
  std::error_code ec;
  return std::filesystem::exists(p, ec) ? p : std::filesystem::path();
}

std::string point_registrations_at(const std::string& bytes, int port) {
  static const std::regex re(R"(registration name \S+ ip \S+ port (\d+))");
  std::smatch m;
  if (!std::regex_search(bytes, m, re)) return bytes;
  return bytes.substr(0, static_cast<std::size_t>(m.position(1))) + std::to_string(port) +
         bytes.substr(static_cast<std::size_t>(m.position(1) + m.length(1)));
}

namespace {

std::string hex(const std::string& s, std::size_t max = 48) {
  std::string out;
  char b[4];
  for (std::size_t i = 0; i < s.size() && i < max; ++i) {
    std::snprintf(b, sizeof b, "%02x ", static_cast<unsigned char>(s[i]));
    out += b;
  }
  if (s.size() > max) out += "...";
  return out;
}

// Plays `peer` of one connection on a connected socket. Returns false at the first difference.
bool play(net::Socket& sock, const TraceConnection& c, char peer, const PeerRewrite& rewrite, ReplayReport& r) {
  const Duration wait(5000);
  net::Stream s(std::move(sock));
  for (std::size_t i = 0; i < c.lines.size(); ++i) {
    const TraceLine& l = c.lines[i];
    const std::string where = "connection " + std::to_string(c.number) + " line " + std::to_string(i + 1);
    if (l.who == peer) {
      if (l.eof) {
        s.socket().shutdown_write();
      } else {
        s.write(rewrite ? rewrite(l.bytes) : l.bytes, wait);
      }
      continue;
    }
    if (l.eof) {
      if (!s.at_end(wait)) {
        r.first_difference = where + ": expected Periskin to close, it sent " + hex(s.read_available(64, wait));
        return false;
      }
      continue;
    }
    std::string got;
    try {
      got = s.read_exact(l.bytes.size(), wait);
    } catch (const Error& e) {
      r.first_difference = where + ": expected " + hex(l.bytes) + "(" + l.comment + "), got " + e.what();
      return false;
    }
    if (got != l.bytes) {
      std::size_t k = 0;
      while (k < got.size() && got[k] == l.bytes[k]) ++k;
      r.first_difference = where + " byte " + std::to_string(k) + ": expected " + hex(l.bytes.substr(k)) + " (" +
                           l.comment + "), got " + hex(got.substr(k));
      return false;
    }
    r.bytes_compared += got.size();
  }
  sock = std::move(s.socket());
  return true;
}

}  // namespace

ReplayReport replay_as_opener(const std::vector<TraceConnection>& connections,
                              const std::function<void(const net::Endpoint&)>& ours, const PeerRewrite& rewrite) {
  ReplayReport r;
  net::Listener l = net::Listener::listen("127.0.0.1", 0);
  const net::Endpoint ep{"127.0.0.1", l.port()};
  std::thread peer([&] {
    for (const auto& c : connections) {
      auto s = l.accept(Duration(5000));
      if (!s) {
        r.byte_exact = false;
        r.first_difference = "connection " + std::to_string(c.number) + ": Periskin never connected";
        return;
      }
      if (!play(*s, c, '<', rewrite, r)) {
        r.byte_exact = false;
        return;
      }
    }
  });
  try {
    ours(ep);
  } catch (const Error& e) {
    ADD_FAILURE() << "Periskin's side threw: " << e.what();
  }
  peer.join();
  return r;
}

ReplayReport replay_as_acceptor(const TraceConnection& connection, const std::function<void(net::Socket)>& ours) {
  ReplayReport r;
  net::Listener l = net::Listener::listen("127.0.0.1", 0);
  std::thread peer([&] {
    try {
      net::Socket s = net::Socket::connect({"127.0.0.1", l.port()}, Duration(5000));
      if (!play(s, connection, '>', {}, r)) r.byte_exact = false;
    } catch (const Error& e) {
      r.byte_exact = false;
      r.first_difference = std::string("peer: ") + e.what();
    }
  });
  auto s = l.accept(Duration(5000));
  if (s) {
    try {
      ours(std::move(*s));
    } catch (const Error& e) {
      ADD_FAILURE() << "Periskin's side threw: " << e.what();
    }
  } else {
    r.byte_exact = false;
    r.first_difference = "the peer never connected";
  }
  peer.join();
  return r;
}

}  // namespace periskin::testing
