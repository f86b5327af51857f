// Real sockets on loopback against a fake iCub written from the traces (fake_icub.h).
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
#include "fake_icub.h"

namespace periskin::net {
namespace {

const Duration kWait(5000);

std::int32_t read_le32(const std::string& s, std::size_t at) {
  std::uint32_t u = 0;
  for (int i = 0; i < 4; ++i) u |= static_cast<std::uint32_t>(static_cast<unsigned char>(s[at + i])) << (8 * i);
  return static_cast<std::int32_t>(u);
}

using testing::FakeRobot;
using testing::Misbehaviour;
using testing::RobotPort;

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
          for (std::size_t j = 0; j < v.size(); ++j) ASSERT_EQ(v[j], testing::fake_signal(kIcub[i].part, k, j));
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
      EXPECT_EQ(v[5], testing::fake_signal(4, got.back(), 5));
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
  while (reader.messages().pushed() < 3000 && Clock::now() < deadline) std::this_thread::yield();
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
