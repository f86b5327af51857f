// Ports served by Periskin, end to end over loopback with Periskin's name server.
#include "net/port.h"

#include <gtest/gtest.h>

#include <thread>

#include "net/name_server.h"

namespace periskin::net {
namespace {

const Duration kWait(3000);

PortOptions named(const std::string& name, const NameServer& ns) {
  PortOptions o;
  o.name = name;
  o.name_server = ns.endpoint();
  o.timeout = kWait;
  return o;
}

TEST(Port, RegistersLikeYarpAndUnregistersOnClose) {
  NameServer ns;
  NameClient nc(ns.endpoint());
  {
    Port p(named("/periskin/test:o", ns));
    const auto c = nc.query("/periskin/test:o");
    ASSERT_TRUE(c);
    EXPECT_EQ(c->port, p.endpoint().port);
    EXPECT_EQ(c->host, "127.0.0.1");
  }
  EXPECT_FALSE(nc.query("/periskin/test:o"));
}

TEST(Port, AdminConnectWriteAndDisconnect) {
  NameServer ns;
  Port out(named("/out:o", ns));
  Port in(named("/in:i", ns));
  const Bottle added = admin_request(out.endpoint(), parse_text("[add] \"fast_tcp://in:i\""), kWait);
  ASSERT_EQ(added.at(0).integer, 0) << to_text(added);
  EXPECT_EQ(to_text(admin_request(out.endpoint(), parse_text("[list] [out] \"/in:i\""), kWait)),
            "(from \"/out:o\") (to \"/in:i\") (carrier fast_tcp)");
  for (int i = 0; i < 5; ++i) out.write({Value::int32(i)}, stamp_envelope(i, 100.0 + i));
  for (int i = 0; i < 5; ++i) {
    auto m = in.input().pop_for(kWait);
    ASSERT_TRUE(m);
    EXPECT_EQ(decode_binary(m->content), Bottle{Value::int32(i)});
    EXPECT_EQ(m->envelope, std::to_string(i) + " " + std::to_string(100 + i));
  }
  EXPECT_EQ(admin_request(out.endpoint(), parse_text("[del] \"/in:i\""), kWait).at(0).integer, 0);
  EXPECT_FALSE(out.has_output("/in:i"));
  const Bottle again = admin_request(out.endpoint(), parse_text("[add] \"udp://in:i\""), kWait);
  EXPECT_EQ(again.at(0).integer, -1);  // carriers Periskin does not serve are refused, not crashed on
  EXPECT_EQ(admin_request(out.endpoint(), parse_text("[add] \"/nobody\""), kWait).at(0).integer, -1);
}

TEST(Port, AnswersRequestsWithItsHandlerOnBothCarriers) {
  NameServer ns;
  Port rpc(named("/rpc:i", ns));
  rpc.set_reply_handler([](const Bottle& b) -> std::optional<Bottle> {
    return Bottle{Value::vocab("is"), Value::int32(static_cast<std::int32_t>(b.size()))};
  });
  Connection c = Connection::open(rpc.endpoint(), "anon_rpc", Carrier::Tcp, kWait);
  EXPECT_EQ(to_text(decode_binary(c.request(parse_text("[get] [axes]"), kWait).content)), "[is] 2");
  TextRpcClient t(rpc.endpoint(), "/t", kWait);
  EXPECT_EQ(t.request("a b c"), "[is] 3");
  t.quit();
}

TEST(Port, TextWritersLandInTheInputAsBottles) {
  NameServer ns;
  Port in(named("/in:i", ns));
  Stream s(Socket::connect(in.endpoint(), kWait));
  s.write("CONNECT /typed\r\n", kWait);
  EXPECT_EQ(s.read_line(kWait), "Welcome /typed");
  s.write("d\r\n1 2 (three)\r\n", kWait);
  auto m = in.input().pop_for(kWait);
  ASSERT_TRUE(m);
  EXPECT_EQ(to_text(decode_binary(m->content)), "1 2 (three)");
  EXPECT_EQ(m->sender, "/typed");
}

TEST(Port, GarbageAndOversizedMessagesDropTheConnectionAndAreReported) {
  NameServer ns;
  PortOptions o = named("/in:i", ns);
  o.limits.max_message_bytes = 4096;
  Port in(o);
  {
    Socket s = Socket::connect(in.endpoint(), kWait);
    s.write_all("\x13\x37 this is not YARP at all\r\n", Clock::now() + kWait);
  }
  {
    Connection c = Connection::open(in.endpoint(), "/big", Carrier::FastTcp, kWait);
    c.write_message(encode_vector_message(std::vector<double>(1000, 0.0)), kWait);  // 8 KiB > 4 KiB
  }
  // Both are reported, and the port still serves the next writer.
  Connection ok = Connection::open(in.endpoint(), "/ok", Carrier::Tcp, kWait);
  ok.write_message(encode_bottle_message(encode_binary({Value::int32(7)})), kWait);
  auto m = in.input().pop_for(kWait);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->sender, "/ok");
  const auto until = Clock::now() + kWait;
  while (in.errors().size() < 2 && Clock::now() < until) std::this_thread::yield();
  const auto errors = in.errors();
  ASSERT_EQ(errors.size(), 2u);
  bool garbage = false, big = false;
  for (const auto& e : errors) {
    garbage |= e.find("garbage") != std::string::npos;
    big |= e.find("larger than 4096") != std::string::npos;
  }
  EXPECT_TRUE(garbage);
  EXPECT_TRUE(big);
}

}  // namespace
}  // namespace periskin::net
