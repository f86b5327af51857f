// Periskin's output ports, read the way demoAvoidance and skinGui read them (a remote reader
// with "~r" over loopback, found through a name server).
#include "sim/robot_outputs.h"

#include <gtest/gtest.h>

#include <thread>

#include "net/name_server.h"
#include "net/remote_reader.h"
#include "skin/procedural_skin.h"

namespace periskin {
namespace {

TEST(RobotOutputs, EventsAndSkinGuiFramesReachReaders) {
  net::NameServer ns;
  RobotOutputsOptions o;
  o.name_server = ns.endpoint();
  o.skin_gui_parts = {SkinPartId::LeftForearm};
  RobotOutputs out(o);
  EXPECT_EQ(out.events_port_name(), "/periskin/pps_events_aggreg:o");
  EXPECT_EQ(out.skin_gui_port_name(SkinPartId::LeftForearm), "/periskin/skinGui/left_forearm:o");

  auto reader = [&](const std::string& source) {
    net::RemoteReaderOptions r;
    r.source = source;
    r.reader_name = "/demoAvoidance/events:i";
    r.name_server = ns.endpoint();
    return std::make_unique<net::RemoteReader>(r);
  };
  auto events = reader(out.events_port_name());
  auto gui = reader(out.skin_gui_port_name(SkinPartId::LeftForearm));
  const auto until = net::Clock::now() + std::chrono::seconds(5);
  while ((events->status().state != net::LinkState::Connected || gui->status().state != net::LinkState::Connected ||
          out.ports()[0]->outputs().empty() || out.ports()[1]->outputs().empty()) &&
         net::Clock::now() < until) {
    std::this_thread::yield();
  }
  PartActivationEvent e;
  e.part = SkinPartId::LeftForearm;
  e.magnitude = 0.8;
  out.publish_events({}, 1.0);  // nothing over the threshold: nothing sent
  out.publish_events({e}, 2.0);
  const RobotModel robot = RobotModel::icub_v2();
  const SkinPart forearm = make_procedural_part(robot, SkinPartId::LeftForearm);
  std::vector<double> act(forearm.taxels.size(), 0.0);
  act[3] = 1.0;
  out.publish_skin_gui(forearm, act, 2.0);

  auto m = events->messages().pop_for(std::chrono::seconds(5));
  ASSERT_TRUE(m);
  const net::Bottle b = net::decode_binary(m->content);
  ASSERT_EQ(b.size(), 1u);
  EXPECT_EQ(b[0].items.front().integer, 2);              // skinPart l_forearm
  EXPECT_EQ(b[0].items.back().bytes, "l_forearm");
  EXPECT_DOUBLE_EQ(b[0].items[13].real, 0.8);             // magnitude
  EXPECT_EQ(m->envelope.substr(0, 2), "0 ");
  auto g = gui->messages().pop_for(std::chrono::seconds(5));
  ASSERT_TRUE(g);
  std::vector<double> v;
  ASSERT_TRUE(net::decode_number_vector(std::span(reinterpret_cast<const std::uint8_t*>(g->content.data()), g->content.size()), v));
  ASSERT_EQ(v.size(), 384u);
  EXPECT_EQ(v[static_cast<std::size_t>(forearm.taxels[3].slot)], 255);
  EXPECT_FALSE(events->messages().pop_for(std::chrono::milliseconds(50)));  // the empty publish sent nothing
}

}  // namespace
}  // namespace periskin
