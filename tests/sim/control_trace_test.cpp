// ControlTrace: the record behind the paper's Figs. 10 and 11 (sim/control_trace.h).
#include "sim/control_trace.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/world.h"

namespace periskin {
namespace {

TEST(ControlTrace, SamplesAtItsPeriodWhatTheControllerAndTheSkinDo) {
  World w(parse_scene("[control]\nmode = \"avoid\"\n[gaze]\nenabled = false\n", "c.toml",
                      RobotModel::icub_v2()));
  ControlTrace trace(0.01);
  EXPECT_DOUBLE_EQ(trace.period(), 0.01);
  const std::size_t p = *w.part_index(SkinPartId::LeftForearm);
  const int slot = w.pps().virtual_ids(p)[0];
  for (int i = 0; i < 50; ++i) {
    w.step();
    if (i == 29) w.skin_state()[p].pressure[static_cast<std::size_t>(slot)] = 200;  // a touch
    trace.record(w);
  }
  // At 1 ms, then every 10 ms.
  ASSERT_EQ(trace.samples().size(), 6u);
  EXPECT_NEAR(trace.samples()[0].time, 0.001, 1e-12);
  EXPECT_NEAR(trace.samples()[5].time, 0.05, 1e-12);
  EXPECT_EQ(trace.samples()[0].phase, ControlPhase::Idle);
  EXPECT_EQ(trace.samples()[0].active_part, -1);
  EXPECT_EQ(trace.samples()[2].max_pressure, 0);
  EXPECT_EQ(trace.samples()[3].max_pressure, 200);
  // Nothing learned, nothing voted; with nothing in sight no module has a distance.
  EXPECT_TRUE(trace.voters().empty());
  const std::vector<double> d = trace.distance({p, 0});
  ASSERT_EQ(d.size(), 6u);
  EXPECT_TRUE(std::isnan(d[0]));
  EXPECT_EQ(trace.activation({p, 0}), std::vector<double>(6, 0.0));
}

TEST(ControlTrace, AModuleReadsTheDistanceOfTheNearestObjectInItsField) {
  World w(parse_scene("[gaze]\nenabled = false\n", "c.toml", RobotModel::icub_v2()));
  const std::size_t p = *w.part_index(SkinPartId::LeftForearm);
  const TaxelPose t = w.pps().virtual_poses(p)[0];
  for (double h : {0.08, 0.05}) {  // the nearer one counts
    ObjectSpec o;
    o.gravity = false;
    o.size = 0.01;
    o.pose = Iso3(Eigen::Translation3d(t.position + h * t.normal));
    ASSERT_TRUE(w.add_object(o).added());
  }
  ControlTrace trace(0.01);
  w.step();
  trace.record(w);
  const std::vector<double> d = trace.distance({p, 0});
  ASSERT_EQ(d.size(), 1u);
  // D to the surface of the 1 cm ball (its radius is known).
  EXPECT_NEAR(d[0], 0.04, 1e-4);
}

// Figs. 10/11's criterion: the activation rose when it was below the threshold on entry and
// reached it at least 3 cm further in; a crossing at the edge of the field is a step.
TEST(ControlTrace, AnApproachRoseWhenTheThresholdWasCrossedWellInsideTheField) {
  ApproachActivation a;
  a.entry_distance = 0.20;
  a.entry_activation = 0.05;
  EXPECT_FALSE(a.rose(0.4));  // never crossed
  a.crossing_time = 1.0;
  a.crossing_distance = 0.08;
  EXPECT_TRUE(a.rose(0.4));
  a.crossing_distance = 0.20 - 0.029;  // within 3 cm of the entry
  EXPECT_FALSE(a.rose(0.4));
  a.crossing_distance = 0.08;
  a.entry_activation = 0.45;  // already above on entry
  EXPECT_FALSE(a.rose(0.4));
  EXPECT_TRUE(a.rose(0.5));
}

}  // namespace
}  // namespace periskin
