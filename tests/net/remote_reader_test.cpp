// The reader thread: backoff, status, losing a publisher and finding it again.
#include "net/remote_reader.h"

#include <gtest/gtest.h>

#include <thread>

#include "net/name_server.h"

namespace periskin::net {
namespace {

const Duration kWait(3000);

template <class F>
bool eventually(F f, Duration within = kWait) {
  const auto until = Clock::now() + within;
  while (Clock::now() < until) {
    if (f()) return true;
    std::this_thread::yield();
  }
  return f();
}

TEST(Backoff, DoublesUpToItsCapAndStartsOverAfterASuccess) {
  Backoff b(Duration(100), Duration(500));
  EXPECT_EQ(b.next(), Duration(100));
  EXPECT_EQ(b.next(), Duration(200));
  EXPECT_EQ(b.next(), Duration(400));
  EXPECT_EQ(b.next(), Duration(500));
  EXPECT_EQ(b.next(), Duration(500));
  b.reset();
  EXPECT_EQ(b.next(), Duration(100));
}

RemoteReaderOptions reading(const std::string& source, const NameServer& ns) {
  RemoteReaderOptions o;
  o.source = source;
  o.reader_name = "/periskin/test:i";
  o.name_server = ns.endpoint();
  o.first_backoff = Duration(20);
  o.max_backoff = Duration(100);
  o.silence = Duration(500);
  return o;
}

PortOptions publishing(const std::string& name, const NameServer& ns) {
  PortOptions o;
  o.name = name;
  o.name_server = ns.endpoint();
  return o;
}

TEST(RemoteReader, WaitsForAPortThatIsNotThereYetThenReads) {
  NameServer ns;
  RemoteReader reader(reading("/robot/state:o", ns));
  EXPECT_TRUE(eventually([&] { return !reader.status().last_error.empty(); }));
  EXPECT_NE(reader.status().last_error.find("not registered"), std::string::npos);
  Port pub(publishing("/robot/state:o", ns));
  ASSERT_TRUE(eventually([&] { return pub.outputs().size() == 1; }));
  pub.write({Value::float64(1.5)});
  auto m = reader.messages().pop_for(kWait);
  ASSERT_TRUE(m);
  EXPECT_EQ(to_text(decode_binary(m->content)), "1.5");
  const ReaderStatus s = reader.status();
  EXPECT_EQ(s.state, LinkState::Connected);
  EXPECT_EQ(s.messages, 1u);
  EXPECT_EQ(s.last_message, "1.5");
  EXPECT_EQ(s.contact, pub.endpoint().to_string());
}

TEST(RemoteReader, APublisherThatGoesAwayIsReportedAndFoundAgain) {
  NameServer ns;
  RemoteReader reader(reading("/robot/state:o", ns));
  {
    Port pub(publishing("/robot/state:o", ns));
    ASSERT_TRUE(eventually([&] { return pub.outputs().size() == 1; }));
    pub.write({Value::int32(1)});
    ASSERT_TRUE(reader.messages().pop_for(kWait));
  }  // the robot's port closes (and unregisters)
  ASSERT_TRUE(eventually([&] { return reader.status().state != LinkState::Connected; }));
  Port pub(publishing("/robot/state:o", ns));
  ASSERT_TRUE(eventually([&] { return pub.outputs().size() == 1; }));
  pub.write({Value::int32(2)});
  auto m = reader.messages().pop_for(kWait);
  ASSERT_TRUE(m);
  EXPECT_EQ(to_text(decode_binary(m->content)), "2");
  EXPECT_EQ(reader.status().connects, 2u);
}

TEST(RemoteReader, ASilentPublisherIsReportedLost) {
  NameServer ns;
  Port pub(publishing("/robot/state:o", ns));
  RemoteReader reader(reading("/robot/state:o", ns));
  ASSERT_TRUE(eventually([&] { return reader.status().state == LinkState::Connected; }));
  ASSERT_TRUE(eventually([&] { return reader.status().last_error.find("silent") != std::string::npos; }));
  reader.stop();
  EXPECT_EQ(reader.status().state, LinkState::Stopped);
}

}  // namespace
}  // namespace periskin::net
