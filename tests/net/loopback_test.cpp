// Real sockets on loopback against a fake iCub written here from the traces: its name server
// answers the one-shot queries byte for byte as nameserver-text.trace shows, and its ports
// answer a reader's header and "~r" as read-vector-*.trace shows and stream Stamp'ed Vectors
// laid out by hand (index, block lengths, the three blocks), independently of Periskin's encoder.
//
// 6,000 frames per port (60 s of robot time at 100 Hz), sent as fast as loopback allows, on the
// four joint ports and a skin port; then a robot that drops the connection in the middle of a
// frame, one that sends garbage, a slow consumer, and a slow reader of a Periskin output port.
// None may crash or block, and each must be reported.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstring>
#include <map>
#include <thread>

#include "net/bottle.h"
#include "net/name_server.h"
#include "net/port.h"
#include "net/remote_reader.h"
#include "net/socket.h"

namespace periskin::net {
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

// One Stamp'ed yarp::sig::Vector message as vecpub sent it (read-vector-*.trace).
std::string vector_frame(int seq, double time, const std::vector<double>& v) {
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

const std::string kAck("YA\0\0\0\0RP", 8);

// The value of joint/taxel j of `part` at frame k: a different smooth signal per part.
double signal(int part, int k, std::size_t j) {
  return std::round(1000 * std::sin(0.01 * k + 0.3 * static_cast<double>(j) + part)) / 10.0;
}

struct RobotPort {
  std::string name;
  std::size_t width;
  int part;
};

enum class Misbehaviour { None, DropMidFrame, Garbage };

// A fake iCub: a name server and one listener per port.
class FakeRobot {
 public:
  FakeRobot(std::vector<RobotPort> ports, int frames, Misbehaviour mis = Misbehaviour::None)
      : ports_(std::move(ports)), frames_(frames), mis_(mis), names_(Listener::listen()) {
    for (std::size_t i = 0; i < ports_.size(); ++i) listeners_.push_back(Listener::listen());
    threads_.emplace_back([this] { serve_names(); });
    for (std::size_t i = 0; i < ports_.size(); ++i) threads_.emplace_back([this, i] { serve_port(i); });
  }
  ~FakeRobot() {
    stop_ = true;
    names_.interrupt();
    for (auto& l : listeners_) l.interrupt();
    for (auto& t : threads_) t.join();
  }
  Endpoint name_server() const { return {"127.0.0.1", names_.port()}; }
  int connections() const { return connections_; }

 private:
  void serve_names() {
    while (!stop_) {
      auto s = names_.accept(Duration(100));
      if (!s) continue;
      try {
        Stream st(std::move(*s));
        const std::string line = st.read_line(kWait);  // "NAME_SERVER query <name>"
        std::string reply;
        for (std::size_t i = 0; i < ports_.size(); ++i) {
          if (line == "NAME_SERVER query " + ports_[i].name) {
            reply = "registration name " + ports_[i].name + " ip 127.0.0.1 port " +
                    std::to_string(listeners_[i].port()) + " type tcp\r\n";
          }
        }
        st.write(reply + "*** end of message\r\n", kWait);
        st.at_end(kWait);
      } catch (const Error&) {
      }
    }
  }

  void serve_port(std::size_t i) {
    int next_frame = 0;
    while (!stop_ && next_frame < frames_) {
      auto s = listeners_[i].accept(Duration(100));
      if (!s) continue;
      ++connections_;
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
        // The "~r" message: index with one 8-byte block.
        const std::string reverse = st.read_exact(26 + 8, kWait);
        if (reverse.substr(26) != std::string("\0\0\0\0~r\0\x01", 8)) return;
        if (tcp) st.write(kAck, kWait);
        for (; next_frame < frames_ && !stop_; ++next_frame) {
          std::vector<double> v(ports_[i].width);
          for (std::size_t j = 0; j < v.size(); ++j) v[j] = signal(ports_[i].part, next_frame, j);
          const std::string frame = vector_frame(next_frame, 1000.0 + 0.01 * next_frame, v);
          if (mis_ == Misbehaviour::DropMidFrame && next_frame == frames_ / 2 && connections_ == 1) {
            st.write(frame.substr(0, frame.size() / 2), kWait);
            ++next_frame;  // that frame is lost with the connection; the next connection goes on
            break;
          }
          if (mis_ == Misbehaviour::Garbage && next_frame == frames_ / 2 && connections_ == 1) {
            st.write(std::string(64, '\x5a'), kWait);
            ++next_frame;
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

  std::vector<RobotPort> ports_;
  int frames_;
  Misbehaviour mis_;
  Listener names_;
  std::vector<Listener> listeners_;
  std::vector<std::thread> threads_;
  std::atomic<bool> stop_{false};
  std::atomic<int> connections_{0};
};

const std::vector<RobotPort> kIcub = {{"/icub/torso/state:o", 3, 0},
                                      {"/icub/left_arm/state:o", 16, 1},
                                      {"/icub/right_arm/state:o", 16, 2},
                                      {"/icub/head/state:o", 6, 3},
                                      {"/icub/skin/left_forearm_comp", 384, 4}};

RemoteReaderOptions reader_for(const RobotPort& p, const Endpoint& ns, Carrier carrier) {
  RemoteReaderOptions o;
  o.source = p.name;
  o.reader_name = "/periskin" + p.name + ":i";
  o.name_server = ns;
  o.carrier = carrier;
  o.lossless = true;
  o.capacity = 64;
  o.first_backoff = Duration(10);
  o.max_backoff = Duration(50);
  return o;
}

std::vector<double> numbers(const Received& r) {
  std::vector<double> v;
  EXPECT_TRUE(decode_number_vector(
      std::span(reinterpret_cast<const std::uint8_t*>(r.content.data()), r.content.size()), v));
  return v;
}

TEST(Loopback, SixtySecondsOfJointsAndSkinAt100HzNothingLostOrReordered) {
  constexpr int kFrames = 6000;
  for (Carrier carrier : {Carrier::FastTcp, Carrier::Tcp}) {
    FakeRobot robot(kIcub, kFrames);
    std::vector<std::unique_ptr<RemoteReader>> readers;
    for (const auto& p : kIcub) readers.push_back(std::make_unique<RemoteReader>(reader_for(p, robot.name_server(), carrier)));
    std::vector<int> seen(kIcub.size(), 0);
    int total = 0;
    const auto deadline = Clock::now() + std::chrono::seconds(60);
    while (total < kFrames * static_cast<int>(kIcub.size()) && Clock::now() < deadline) {
      for (std::size_t i = 0; i < readers.size(); ++i) {
        for (const Received& r : readers[i]->messages().drain()) {
          const int k = seen[i]++;
          ++total;
          ASSERT_EQ(r.envelope.substr(0, r.envelope.find(' ')), std::to_string(k)) << kIcub[i].name;
          const auto v = numbers(r);
          ASSERT_EQ(v.size(), kIcub[i].width);
          for (std::size_t j = 0; j < v.size(); ++j) ASSERT_EQ(v[j], signal(kIcub[i].part, k, j));
        }
      }
      std::this_thread::yield();
    }
    for (std::size_t i = 0; i < readers.size(); ++i) {
      EXPECT_EQ(seen[i], kFrames) << kIcub[i].name;
      const ReaderStatus s = readers[i]->status();
      EXPECT_EQ(s.messages, static_cast<std::uint64_t>(kFrames));
      EXPECT_EQ(s.dropped, 0u);
      EXPECT_EQ(s.connects, 1u);
    }
  }
}

TEST(Loopback, ADisconnectMidFrameIsReportedAndTheStreamResumes) {
  const std::vector<RobotPort> skin = {kIcub[4]};
  FakeRobot robot(skin, 200, Misbehaviour::DropMidFrame);
  RemoteReader reader(reader_for(skin[0], robot.name_server(), Carrier::FastTcp));
  std::vector<int> got;
  const auto deadline = Clock::now() + kWait;
  while (got.size() < 199 && Clock::now() < deadline) {
    if (auto m = reader.messages().pop_for(Duration(100))) {
      got.push_back(std::stoi(m->envelope));
      const auto v = numbers(*m);  // never a torn frame
      ASSERT_EQ(v.size(), 384u);
      EXPECT_EQ(v[5], signal(4, got.back(), 5));
    }
  }
  ASSERT_EQ(got.size(), 199u);  // frame 100 died with the first connection
  for (std::size_t i = 1; i < got.size(); ++i) ASSERT_LT(got[i - 1], got[i]);
  const ReaderStatus s = reader.status();
  EXPECT_EQ(s.connects, 2u);
  EXPECT_NE(s.last_error.find("middle of a message"), std::string::npos) << s.last_error;
}

TEST(Loopback, AGarbageStreamIsReportedAndTheReaderReconnects) {
  const std::vector<RobotPort> head = {kIcub[3]};
  FakeRobot robot(head, 50, Misbehaviour::Garbage);
  RemoteReader reader(reader_for(head[0], robot.name_server(), Carrier::FastTcp));
  int n = 0;
  const auto deadline = Clock::now() + kWait;
  while (n < 49 && Clock::now() < deadline) {
    if (reader.messages().pop_for(Duration(100))) ++n;
  }
  EXPECT_EQ(n, 49);
  const ReaderStatus s = reader.status();
  EXPECT_EQ(s.connects, 2u);
  EXPECT_NE(s.last_error.find("YA"), std::string::npos) << s.last_error;
}

TEST(Loopback, ASlowConsumerLosesOldFramesNotMemoryNorTheNetworkThread) {
  const std::vector<RobotPort> skin = {kIcub[4]};
  FakeRobot robot(skin, 3000);
  RemoteReaderOptions o = reader_for(skin[0], robot.name_server(), Carrier::FastTcp);
  o.lossless = false;
  o.capacity = 16;
  RemoteReader reader(o);
  // Nobody drains until the robot has sent everything.
  const auto deadline = Clock::now() + std::chrono::seconds(30);
  while (reader.status().messages < 3000 && Clock::now() < deadline) std::this_thread::yield();
  const ReaderStatus s = reader.status();
  EXPECT_EQ(s.messages, 3000u);
  EXPECT_EQ(s.dropped, 3000u - 16u);
  const auto kept = reader.messages().drain();
  ASSERT_EQ(kept.size(), 16u);
  EXPECT_EQ(std::stoi(kept.back().envelope), 2999);  // the newest are kept
}

TEST(Loopback, ASlowReaderOfAPeriskinPortDoesNotHoldBackTheWriterNorTheOthers) {
  NameServer ns;
  PortOptions po;
  po.name = "/periskin/pps_events_aggreg:o";
  po.name_server = ns.endpoint();
  po.output_capacity = 8;
  po.timeout = Duration(500);
  Port out(po);
  // A reader that takes the header and then never reads again.
  Listener slow = Listener::listen();
  NameClient(ns.endpoint()).register_port("/slow:i", "tcp", "127.0.0.1", slow.port());
  PortOptions fo;
  fo.name = "/fast:i";
  fo.name_server = ns.endpoint();
  Port fast(fo);
  std::thread slow_peer([&] {
    auto s = slow.accept(kWait);
    ASSERT_TRUE(s);
    Stream st(std::move(*s));
    st.read_exact(8, kWait);
    st.read_exact(static_cast<std::size_t>(read_le32(st.read_exact(4, kWait), 0)), kWait);
    st.write(std::string("YA\x01\x00\x00\x00RP", 8), kWait);
    st.at_end(std::chrono::seconds(20));  // holds the socket without reading
  });
  out.connect_to("/slow:i");
  out.connect_to("/fast:i");
  const std::string big(20000, 'x');
  // write() only queues: it returns while the slow reader is stuck.
  for (int i = 0; i < 400; ++i) out.write({Value::int32(i), Value::string(big)});
  // Every message reaches the fast reader or is counted as dropped on the way (by the output's
  // queue while the writer outruns it, or by the reader's input queue); the order is kept.
  auto fast_dropped = [&] {
    std::uint64_t d = fast.input().dropped();
    for (const auto& o : out.outputs()) {
      if (o.target == "/fast:i") d += o.dropped;
    }
    return d;
  };
  std::uint64_t received = 0;
  int last = -1;
  const auto give_up = Clock::now() + kWait;
  while (received + fast_dropped() < 400 && Clock::now() < give_up) {
    if (auto m = fast.input().pop_for(Duration(20))) {
      const int i = static_cast<int>(decode_binary(m->content).at(0).integer);
      EXPECT_GT(i, last);
      last = i;
      ++received;
    }
  }
  EXPECT_EQ(received + fast_dropped(), 400u);
  EXPECT_GT(received, 0u);
  bool reported = false;
  const auto until = Clock::now() + kWait;
  while (!reported && Clock::now() < until) {
    for (const auto& e : out.errors()) reported |= e.find("/slow:i") != std::string::npos;
    std::this_thread::yield();
  }
  EXPECT_TRUE(reported);  // the stuck reader timed out and was dropped
  out.close();
  slow_peer.join();
}

}  // namespace
}  // namespace periskin::net
