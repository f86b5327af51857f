#include "fake_icub.h"

#include <cmath>
#include <cstdio>
#include <cstring>

#include "core/error.h"

namespace periskin::testing {

using namespace periskin::net;

namespace {

const Duration kWait(5000);
void le32(std::string& out, std::int32_t v) {
  const auto u = static_cast<std::uint32_t>(v);
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>(u >> (8 * i)));
}

std::int32_t read_le32(const std::string& s, std::size_t at) {
  std::uint32_t u = 0;
  for (int i = 0; i < 4; ++i) u |= static_cast<std::uint32_t>(static_cast<unsigned char>(s[at + i])) << (8 * i);
  return static_cast<std::int32_t>(u);
}

const std::string kAck("YA\0\0\0\0RP", 8);

}  // namespace

std::string fake_vector_frame(int seq, double time, const std::vector<double>& v) {
  char env[64];
  std::snprintf(env, sizeof env, "D %d %.15g", seq, time);
  std::string cmd;
  le32(cmd, static_cast<std::int32_t>(std::strlen(env) + 1));
  cmd += "~";
  cmd.push_back(0);
  cmd.push_back(0);
  cmd.push_back(1);
  cmd += env;
  cmd.push_back(0);
  std::string head;
  le32(head, 256 + 10);
  le32(head, static_cast<std::int32_t>(v.size()));
  std::string data(v.size() * 8, '\0');
  std::memcpy(data.data(), v.data(), data.size());
  std::string m = "YA";
  le32(m, 10);
  m += "RP";
  m.push_back(3);
  m.push_back(1);
  m.append(8, static_cast<char>(0xff));
  le32(m, static_cast<std::int32_t>(cmd.size()));
  le32(m, 8);
  le32(m, static_cast<std::int32_t>(data.size()));
  le32(m, 0);
  return m + cmd + head + data;
}

double fake_signal(int part, int k, std::size_t j) {
  return std::round(1000 * std::sin(0.01 * k + 0.3 * static_cast<double>(j) + part)) / 10.0;
}

FakeRobot::FakeRobot(std::vector<RobotPort> ports, int frames, Misbehaviour mis, Generator gen,
                     int name_server_port)
    : ports_(std::move(ports)),
      frames_(frames),
      mis_(mis),
      gen_(std::move(gen)),
      names_(Listener::listen("127.0.0.1", name_server_port)) {
  for (std::size_t i = 0; i < ports_.size(); ++i) listeners_.push_back(Listener::listen());
  threads_.emplace_back([this] { serve_names(); });
  for (std::size_t i = 0; i < ports_.size(); ++i) threads_.emplace_back([this, i] { serve_port(i); });
}

void FakeRobot::halt() {
  stop_ = true;
}

FakeRobot::~FakeRobot() {
  stop_ = true;
  names_.interrupt();
  for (auto& l : listeners_) l.interrupt();
  for (auto& t : threads_) t.join();
}

void FakeRobot::serve_names() {
  while (!stop_) {
    auto s = names_.accept(Duration(100));
    if (!s) continue;
    try {
      Stream st(std::move(*s));
      const std::string line = st.read_line(kWait);  // "NAME_SERVER query <name>"
      std::string reply;
      for (std::size_t i = 0; i < ports_.size(); ++i) {
        if (line == "NAME_SERVER query " + ports_[i].name) {
          reply = "registration name " + ports_[i].name + " ip 127.0.0.1 port " + std::to_string(listeners_[i].port()) +
                  " type tcp\r\n";
        }
      }
      st.write(reply + "*** end of message\r\n", kWait);
      st.at_end(kWait);
    } catch (const Error&) {
    }
  }
}

void FakeRobot::serve_port(std::size_t i) {
  int next_frame = 0;
  int connections = 0;
  while (!stop_ && next_frame < frames_) {
    auto s = listeners_[i].accept(Duration(100));
    if (!s) continue;
    ++connections;
    try {
      Stream st(std::move(*s));
      const std::string header = st.read_exact(8, kWait);
      const bool tcp = read_le32(header, 2) == 7777 + 131;
      const std::int32_t name_len = read_le32(st.read_exact(4, kWait), 0);
      st.read_exact(static_cast<std::size_t>(name_len), kWait);
      std::string reply = "YA";
      le32(reply, listeners_[i].port());
      reply += "RP";
      st.write(reply, kWait);
      // The "~r" message: an index announcing one 8-byte block, then the block.
      const std::string reverse = st.read_exact(26 + 8, kWait);
      if (reverse.substr(26) != std::string("\0\0\0\0~r\0\x01", 8)) return;
      if (tcp) st.write(kAck, kWait);
      for (; next_frame < frames_ && !stop_; ++next_frame) {
        std::vector<double> v;
        if (gen_) {
          v = gen_(ports_[i], next_frame);
        } else {
          v.resize(ports_[i].width);
          for (std::size_t j = 0; j < v.size(); ++j) v[j] = fake_signal(ports_[i].part, next_frame, j);
        }
        if (stop_) break;  // stopped while the generator waited: the robot is gone
        const std::string frame = fake_vector_frame(next_frame, 1000.0 + 0.01 * next_frame, v);
        if (mis_ != Misbehaviour::None && next_frame == frames_ / 2 && connections == 1) {
          st.write(mis_ == Misbehaviour::DropMidFrame ? frame.substr(0, frame.size() / 2) : std::string(64, '\x5a'), kWait);
          ++next_frame;  // that frame is lost with the connection; the next connection goes on
          break;
        }
        st.write(frame, kWait);
        if (tcp && st.read_exact(8, kWait) != kAck) return;
      }
      if (next_frame >= frames_) st.at_end(kWait);  // until the reader goes
    } catch (const Error&) {
    }
  }
}

}  // namespace periskin::testing
