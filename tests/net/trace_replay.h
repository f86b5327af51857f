// The YARP traces of ../shared/reference/yarp/ as test vectors: a parser of the .trace format and
// an in-process peer that plays one side of a recorded connection over a real loopback socket
// while Periskin plays the other, comparing every byte Periskin sends with the recording.
#pragma once

#include <filesystem>
#include <functional>
#include <initializer_list>
#include <string>
#include <vector>

#include "net/socket.h"

namespace periskin::testing {

struct TraceLine {
  char who = '>';    // '>' the side that opened the connection, '<' the side that accepted it
  bool eof = false;  // that side closed its sending direction here
  std::string bytes;
  std::string comment;
};

struct TraceConnection {
  int number = 0;
  std::string description;
  std::vector<TraceLine> lines;
  std::string sent_by(char who) const;  // that direction's whole stream
};

// Parses a .trace file (format in ../shared/reference/yarp/README.md). Throws on a bad line.
std::vector<TraceConnection> read_trace(const std::filesystem::path& path);
// Also from text (the tests' own fixtures).
std::vector<TraceConnection> parse_trace(const std::string& text, const std::string& name);

// ../shared/reference/yarp/<name>, or empty when the shared reference is absent.
std::filesystem::path yarp_reference(const std::string& name);

struct ReplayReport {
  bool byte_exact = true;
  std::size_t bytes_compared = 0;
  std::string first_difference;  // connection, line, offset, expected vs actual
};

// What the peer sends may carry addresses that differ here (a query reply's port number):
// the test can rewrite the peer's lines.
using PeerRewrite = std::function<std::string(const std::string&)>;

// Periskin opens the connections (in order, each to the endpoint it is given); the peer accepts
// them and plays the accepting side of each.
ReplayReport replay_as_opener(const std::vector<TraceConnection>& connections,
                              const std::function<void(const net::Endpoint&)>& ours, const PeerRewrite& rewrite = {});
// The peer opens the connection and plays its opener; Periskin gets the accepted socket.
ReplayReport replay_as_acceptor(const TraceConnection& connection, const std::function<void(net::Socket)>& ours);

// A byte string from byte values (fixtures written by hand).
inline std::string byte_string(std::initializer_list<int> values) {
  std::string s;
  for (int v : values) s.push_back(static_cast<char>(v));
  return s;
}

// "registration name N ip H port P type T": the peer's replies rewritten so that every port
// points at `port` (where the replay harness listens).
std::string point_registrations_at(const std::string& bytes, int port);

}  // namespace periskin::testing

#define PERISKIN_REQUIRE_TRACE(var, name)                                 \
  const std::filesystem::path var = ::periskin::testing::yarp_reference(name); \
  if (var.empty())                                                        \
  GTEST_SKIP() << "../shared/reference/yarp/" << (name)                   \
               << " is absent (fresh clone without ../shared): skipped"
