// One connection on both sides over loopback: acks on tcp, none on fast_tcp, replies, reversal.
#include "net/connection.h"

#include <gtest/gtest.h>

#include <thread>

#include "net/port.h"

namespace periskin::net {
namespace {

const Duration kWait(3000);

TEST(Connection, TcpAcksEveryMessageAndQuitEndsIt) {
  Listener l = Listener::listen();
  std::thread writer([&] {
    Connection c = Connection::open({"127.0.0.1", l.port()}, "/w", Carrier::Tcp, kWait);
    for (int i = 0; i < 3; ++i) c.write_message(encode_bottle_message(encode_binary({Value::int32(i)})), kWait);
    c.quit(kWait);
  });
  Connection a = Connection::accept(*l.accept(kWait), 4242, kWait);
  EXPECT_EQ(a.peer_name(), "/w");
  EXPECT_EQ(a.carrier(), Carrier::Tcp);
  for (int i = 0; i < 3; ++i) {
    auto m = a.read_message(kWait);
    ASSERT_TRUE(m);
    EXPECT_EQ(decode_binary(m->content), Bottle{Value::int32(i)});
    a.finish({}, kWait);  // the writer waits for this ack before its next message
  }
  auto q = a.read_message(kWait);
  ASSERT_TRUE(q);
  EXPECT_EQ(q->command.key, 'q');
  a.finish({}, kWait);
  writer.join();
}

TEST(Connection, RequestsGetTheirReplyAndReversalSwapsTheRoles) {
  Listener l = Listener::listen();
  std::thread server([&] {
    Connection a = Connection::accept(*l.accept(kWait), 1, kWait);
    auto m = a.read_message(kWait);
    ASSERT_TRUE(m);
    ASSERT_EQ(m->command.key, 'd');
    a.finish(encode_binary({Value::vocab("ok"), Value::string(to_text(decode_binary(m->content)))}), kWait);
    auto r = a.read_message(kWait);
    ASSERT_TRUE(r);
    ASSERT_EQ(r->command.key, 'r');
    a.finish({}, kWait);
    a.write_message(encode_bottle_message(encode_binary({Value::string("now I write")})), kWait);
  });
  Connection c = Connection::open({"127.0.0.1", l.port()}, "/client", Carrier::Tcp, kWait);
  const WireEvent reply = c.request({Value::vocab("get"), Value::int32(3)}, kWait);
  EXPECT_EQ(to_text(decode_binary(reply.content)), "[ok] \"[get] 3\"");
  c.reverse(kWait);
  auto m = c.read_message(kWait);
  ASSERT_TRUE(m);
  EXPECT_EQ(to_text(decode_binary(m->content)), "\"now I write\"");
  c.finish({}, kWait);
  server.join();
}

TEST(Connection, APeerThatStopsMidMessageIsReportedAsSuch) {
  Listener l = Listener::listen();
  const std::string msg = encode_vector_message(std::vector<double>(384, 1.0));
  std::thread writer([&] {
    Socket s = Socket::connect({"127.0.0.1", l.port()}, kWait);
    s.write_all(encode_header(Carrier::FastTcp) + encode_sender_name("/w") + msg.substr(0, 1000), Clock::now() + kWait);
  });
  Connection a = Connection::accept(*l.accept(kWait), 1, kWait);
  writer.join();
  try {
    a.read_message(kWait);
    FAIL();
  } catch (const NetError& e) {
    EXPECT_EQ(e.reason(), NetError::Reason::Closed);
    EXPECT_TRUE(a.closed_mid_message());
  }
}

}  // namespace
}  // namespace periskin::net
