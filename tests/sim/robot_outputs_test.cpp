// Periskin's output ports, read the way demoAvoidance and skinGui read them (a remote reader
// with "~r" over loopback, found through a name server).
#include "sim/robot_outputs.h"

#include <gtest/gtest.h>

#include <thread>

#include "core/file_io.h"
#include "net/name_server.h"
#include "net/remote_reader.h"
#include "skin/procedural_skin.h"
#include "support/test_support.h"
#include "trace_replay.h"

namespace periskin {
namespace {

// Compatibility beyond the traces: the reference's own decoder (tools/yarpdecode.py, written
// from YARP's sources independently of Periskin) reads the bytes of every Bottle layout Periskin
// writes to the robot's network, and prints them as Periskin prints them (YARP's toString).
TEST(RobotOutputs, TheReferenceDecoderReadsWhatPeriskinWritesAsPeriskinPrintsIt) {
  PERISKIN_REQUIRE_TRACE(decoder, "tools/yarpdecode.py");
  if (testing::run_command("python3 -c pass").exit_code != 0) GTEST_SKIP() << "no python3: skipped";
  const RobotModel robot = RobotModel::icub_v2();
  const SkinModel skin = make_procedural_skin(robot);
  const SkinPart& forearm = *skin.find(SkinPartId::LeftForearm);
  PartActivationEvent a, b;
  a.part = SkinPartId::LeftForearm;
  a.link_point = Vec3(0.01, -0.02, 0.03);
  a.root_point = Vec3(-0.25, -0.2, 0.1);
  a.magnitude = 0.75;
  b.part = SkinPartId::Torso;
  b.root_normal = Vec3(-1, 0, 0);
  b.magnitude = 0.4;
  std::vector<double> activations(forearm.taxels.size(), 0.0);
  activations[3] = 0.5;
  const std::vector<net::Bottle> bottles = {
      pps_events_aggreg({a, b}),
      net::decode_binary(net::encode_float64_vector(skin_gui_frame(forearm, activations))),
      net::parse_text("(0.1 -0.2 0.3 0.0 0.05 -0.1 0.03 \"pf3dTracker\" 1.0)"),
  };
  testing::TempDir dir;
  std::string files;
  for (std::size_t i = 0; i < bottles.size(); ++i) {
    const auto f = dir / ("b" + std::to_string(i) + ".bin");
    write_file_atomic(f, net::encode_binary(bottles[i]));
    files += " " + f.string();
  }
  write_file_atomic(dir / "decode.py",
                    "import sys\nsys.path.insert(0, sys.argv[1])\nimport yarpdecode as y\n"
                    "for f in sys.argv[2:]:\n"
                    "    b = open(f, 'rb').read()\n"
                    "    v, end, tag = y.decode_bottle(b)\n"
                    "    assert end == len(b), (f, end, len(b))\n"
                    "    print(y.to_text(v))\n");
  const auto r = testing::run_command("python3 " + (dir / "decode.py").string() + " " +
                                      decoder.parent_path().string() + files);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::string expected;
  for (const net::Bottle& bottle : bottles) expected += net::to_text(bottle) + "\n";
  EXPECT_EQ(r.output, expected);
}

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
