// Periskin's name server: yarpserver's replies (fixtures written here; the traces check the bytes).
#include "net/name_server.h"

#include <gtest/gtest.h>

#include "net/connection.h"
#include "net/name_client.h"

namespace periskin::net {
namespace {

TEST(NameRegistry, AnswersAsYarpserver) {
  NameRegistry reg({"127.0.0.1", 10000});
  EXPECT_EQ(reg.handle("query /x"), "*** end of message\r\n");
  EXPECT_EQ(reg.handle("register /x ... 127.0.0.1 -1"),
            "registration name /x ip 127.0.0.1 port 10002 type tcp\r\n*** end of message\r\n");
  EXPECT_EQ(reg.handle("register /y tcp ... 10002", "10.1.1.1"),
            "registration name /y ip 10.1.1.1 port 10002 type tcp\r\n*** end of message\r\n");
  EXPECT_EQ(reg.handle("register /z ... ... -1"),
            "registration name /z ip 127.0.0.1 port 10003 type tcp\r\n*** end of message\r\n");
  EXPECT_EQ(reg.handle("set /x ips b a"), "port /x property ips = a b\r\n*** end of message\r\n");
  EXPECT_EQ(reg.handle("announce /x"), "[ok]\r\n");
  const std::string list = reg.handle("list");
  // Sorted by name, as yarpserver lists them.
  EXPECT_LT(list.find("name /root "), list.find("name /x "));
  EXPECT_LT(list.find("name /z "), list.find("name fallback "));
  EXPECT_EQ(reg.handle("unregister /x"), "*** end of message\r\n");
  EXPECT_EQ(reg.size(), 4u);
}

TEST(NameServer, ServesBinaryAndTextClientsAndSurvivesGarbage) {
  NameServer server;
  {
    Stream junk(Socket::connect(server.endpoint(), Duration(1000)));
    junk.write(std::string("\x00\x01garbage\xff\r\n", 12), Duration(1000));
  }
  Connection c = Connection::open(server.endpoint(), "/test", Carrier::Tcp, Duration(2000));
  const WireEvent r = c.request({Value::string("bot"), Value::string("query"), Value::string("/root")}, Duration(2000));
  EXPECT_EQ(to_text(decode_binary(r.content)).substr(0, 22), "port (name \"/root\") (i");
  NameClient nc(server.endpoint());
  EXPECT_EQ(nc.query("/root")->port, server.endpoint().port);
}

}  // namespace
}  // namespace periskin::net
