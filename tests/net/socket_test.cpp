// Sockets behind deadlines: every blocking call returns in time, loopback by default.
#include "net/socket.h"

#include <gtest/gtest.h>

#include <thread>

namespace periskin::net {
namespace {

TEST(Socket, ListensOnLoopbackAndMovesBytesBothWays) {
  Listener l = Listener::listen();
  EXPECT_EQ(l.host(), "127.0.0.1");
  ASSERT_GT(l.port(), 0);
  std::thread client([&] {
    Stream s(Socket::connect({"127.0.0.1", l.port()}, Duration(2000)));
    s.write("hello\r\nworld\n", Duration(2000));
    EXPECT_EQ(s.read_exact(3, Duration(2000)), "abc");
  });
  auto accepted = l.accept(Duration(2000));
  ASSERT_TRUE(accepted);
  Stream s(std::move(*accepted));
  EXPECT_EQ(s.peek(2, Duration(2000)), "he");
  EXPECT_EQ(s.read_line(Duration(2000)), "hello");
  EXPECT_EQ(s.read_line(Duration(2000)), "world");
  s.write("abc", Duration(2000));
  client.join();
  EXPECT_TRUE(s.at_end(Duration(2000)));
}

TEST(Socket, EveryWaitEndsAtItsDeadline) {
  Listener l = Listener::listen();
  EXPECT_FALSE(l.accept(Duration(20)));  // nobody connects
  Socket c = Socket::connect({"127.0.0.1", l.port()}, Duration(2000));
  auto a = l.accept(Duration(2000));
  ASSERT_TRUE(a);
  Stream s(std::move(*a));
  try {
    s.read_line(Duration(30));  // the peer says nothing
    FAIL();
  } catch (const NetError& e) {
    EXPECT_EQ(e.reason(), NetError::Reason::Timeout);
  }
  // A peer that never reads: writing 16 MiB (more than the kernel buffers) times out instead
  // of blocking.
  const std::string big(16u << 20, 'x');
  try {
    s.write(big, Duration(100));
    FAIL();
  } catch (const NetError& e) {
    EXPECT_EQ(e.reason(), NetError::Reason::Timeout);
  }
}

TEST(Socket, RefusedConnectionsAndLongLinesAreReported) {
  int free_port = 0;
  {
    Listener l = Listener::listen();
    free_port = l.port();
  }
  try {
    Socket::connect({"127.0.0.1", free_port}, Duration(1000));
    FAIL();
  } catch (const NetError& e) {
    EXPECT_EQ(e.reason(), NetError::Reason::Refused);
  }
  try {
    Socket::connect({"127.0.0.1", 0}, Duration(1000));
    FAIL();
  } catch (const NetError& e) {
    EXPECT_EQ(e.reason(), NetError::Reason::Resolve);
  }
  Listener l = Listener::listen();
  Socket c = Socket::connect({"127.0.0.1", l.port()}, Duration(2000));
  Stream s(std::move(*l.accept(Duration(2000))));
  c.write_all(std::string(2000, 'a'), Clock::now() + Duration(1000));
  try {
    s.read_line(Duration(1000), 1000);
    FAIL();
  } catch (const NetError& e) {
    EXPECT_EQ(e.reason(), NetError::Reason::Protocol);
  }
}

TEST(Socket, InterruptWakesABlockedReader) {
  Listener l = Listener::listen();
  Socket c = Socket::connect({"127.0.0.1", l.port()}, Duration(2000));
  Stream s(std::move(*l.accept(Duration(2000))));
  std::thread t([&] { EXPECT_TRUE(s.at_end(Duration(10000))); });
  std::this_thread::yield();
  s.socket().interrupt();
  t.join();  // returns well before the 10 s timeout
}

}  // namespace
}  // namespace periskin::net
