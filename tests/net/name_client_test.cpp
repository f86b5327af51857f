// Finding the name server as YARP does, and talking to one (Periskin's own, over loopback).
#include "net/name_client.h"

#include <gtest/gtest.h>

#include <fstream>

#include "core/error.h"
#include "net/name_server.h"
#include "support/test_support.h"

namespace periskin::net {
namespace {

NameServerSearch search_in(const std::filesystem::path& home, std::map<std::string, std::string> extra = {}) {
  NameServerSearch s;
  s.use_process_environment = false;
  s.environment = std::move(extra);
  s.environment["HOME"] = home.string();
  return s;
}

void write(const std::filesystem::path& p, const std::string& text) {
  std::filesystem::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

TEST(NameServerSearch, FollowsYarpsConfigurationFiles) {
  testing::TempDir dir;
  const auto home = dir.path();
  EXPECT_EQ(yarp_conf_file(search_in(home)), home / ".config" / "yarp" / "yarp.conf");
  EXPECT_THROW(find_name_server(search_in(home)), Error);  // nothing written yet
  write(home / ".config" / "yarp" / "yarp.conf", "10.0.0.2 10000 yarp\n");
  auto found = find_name_server(search_in(home));
  EXPECT_EQ(found.endpoint.host, "10.0.0.2");
  EXPECT_EQ(found.endpoint.port, 10000);
  // A namespace picks its own file: "/icub" -> _icub.conf.
  write(home / ".config" / "yarp" / "yarp_namespace.conf", "/icub\n");
  EXPECT_EQ(yarp_conf_file(search_in(home)).filename(), "_icub.conf");
  write(home / ".config" / "yarp" / "_icub.conf", "192.168.100.10 10000\n");
  EXPECT_EQ(find_name_server(search_in(home)).endpoint.host, "192.168.100.10");
  // The environment wins over the files, and the flag over everything.
  EXPECT_EQ(yarp_namespace(search_in(home, {{"YARP_NAMESPACE", "/other"}})), "/other");
  EXPECT_EQ(yarp_config_home(search_in(home, {{"YARP_CONFIG_HOME", "/etc/y"}})), "/etc/y");
  EXPECT_EQ(yarp_config_home(search_in(home, {{"XDG_CONFIG_HOME", "/x"}})), std::filesystem::path("/x/yarp"));
  NameServerSearch flagged = search_in(home);
  flagged.flag = Endpoint{"127.0.0.1", 10001};
  EXPECT_EQ(find_name_server(flagged).found_in, "--name-server");
}

TEST(NameServerSearch, BadConfAndFlagsNameWhereTheProblemIs) {
  try {
    parse_name_server_conf("localhost port", "yarp.conf");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.where().file, "yarp.conf");
    EXPECT_EQ(e.where().column, 11);
    EXPECT_EQ(e.where().field, "port");
  }
  EXPECT_EQ(parse_host_port("icub-srv:10000", "--name-server").host, "icub-srv");
  EXPECT_THROW(parse_host_port("icub-srv", "--name-server"), Error);
  EXPECT_THROW(parse_host_port("h:99999", "--name-server"), Error);
}

TEST(NameClient, RegistersQueriesListsAndUnregisters) {
  NameServer server;
  for (bool session : {false, true}) {
    NameClientOptions o;
    o.text_session = session;
    NameClient nc(server.endpoint(), o);
    const Contact c = nc.register_port("/periskin/test:o", "...", "127.0.0.1", -1);
    EXPECT_EQ(c.port, server.endpoint().port + 2);
    EXPECT_EQ(nc.query("/periskin/test:o")->port, c.port);
    EXPECT_EQ(nc.list().size(), 3u);
    EXPECT_TRUE(nc.announce("/periskin/test:o"));
    nc.unregister("/periskin/test:o");
    EXPECT_FALSE(nc.query("/periskin/test:o"));
  }
}

TEST(NameClient, ANameServerThatIsNotThereIsAnErrorInTime) {
  int free_port = 0;
  {
    Listener l = Listener::listen();
    free_port = l.port();
  }
  NameClient nc({"127.0.0.1", free_port}, NameClientOptions{Duration(500)});
  EXPECT_THROW(nc.query("/x"), NetError);
  // One that accepts but never answers.
  Listener silent = Listener::listen();
  NameClient nc2({"127.0.0.1", silent.port()}, NameClientOptions{Duration(100)});
  try {
    nc2.query("/x");
    FAIL();
  } catch (const NetError& e) {
    EXPECT_EQ(e.reason(), NetError::Reason::Timeout);
  }
}

TEST(NameClient, ParsesRegistrationLines) {
  const auto regs = parse_registrations(
      "registration name /a ip 10.0.0.1 port 10002 type tcp\r\nnoise\r\n"
      "registration name fallback ip 224.2.1.1 port 10000 type mcast\r\n*** end of message\r\n");
  ASSERT_EQ(regs.size(), 2u);
  EXPECT_EQ(regs[0].host, "10.0.0.1");
  EXPECT_EQ(regs[1].carrier, "mcast");
}

}  // namespace
}  // namespace periskin::net
