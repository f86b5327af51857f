// Serving connections: one thread each, a cap that refuses (and reports), stop() wakes them all.
#include "net/inbound_connections.h"

#include <gtest/gtest.h>

#include <atomic>
#include <thread>
#include <vector>

namespace periskin::net {
namespace {

TEST(InboundConnections, ServesUpToItsCapRefusesTheRestAndStopWakesEveryone) {
  Listener l = Listener::listen();
  std::atomic<int> serving{0}, woken{0};
  std::vector<std::string> refused;
  std::mutex m;
  InboundConnections in(
      l, 2,
      [&](Socket s) {
        ++serving;
        Stream st(std::move(s));
        st.at_end(std::chrono::seconds(30));  // a silent client: only stop() ends this
        ++woken;
      },
      [&](const std::string& what) {
        std::lock_guard lock(m);
        refused.push_back(what);
      });
  in.start();
  std::vector<Socket> clients;
  for (int i = 0; i < 2; ++i) clients.push_back(Socket::connect({"127.0.0.1", l.port()}, Duration(2000)));
  const auto until = Clock::now() + std::chrono::seconds(5);
  while (serving < 2 && Clock::now() < until) std::this_thread::yield();
  ASSERT_EQ(serving, 2);
  // A third is accepted and closed at once: its read sees the end.
  Stream third(Socket::connect({"127.0.0.1", l.port()}, Duration(2000)));
  EXPECT_TRUE(third.at_end(Duration(5000)));
  {
    std::lock_guard lock(m);
    ASSERT_EQ(refused.size(), 1u);
    EXPECT_NE(refused[0].find("more than 2"), std::string::npos);
  }
  const auto before = Clock::now();
  in.stop();
  EXPECT_EQ(woken, 2);
  EXPECT_LT(Clock::now() - before, std::chrono::seconds(10));  // not the handlers' 30 s
}

}  // namespace
}  // namespace periskin::net
