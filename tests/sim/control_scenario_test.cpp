// The margin of safety and reaching, headless and deterministic: the shipped demo
// scenes, each starting from a representation the project learned itself
// (assets/representations, scripts/train-demo-representations), run their test
// session of 20 approaches at 5-15 cm/s.
//
// The paper's setting (1D, the 2015 field on the triangle centres, peak one, 0.4,
// arm-only control) is the acceptance: avoidance keeps at least 19 of 20 approaches
// off the skin of the left forearm and of the right palm, and with the controller
// off the same approaches touch; reaching makes contact with the part itself in at least
// 18 of 20. Each scene runs on its own seed here (CTest label `scenario`);
// PERISKIN_SCENARIO_SEEDS=N runs every check on the scene's seed and the N - 1 after it
// (scripts/scenario-seeds runs 5 and prints the table).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>

#include "core/resources.h"
#include "sim/control_trace.h"
#include "sim/object_movers.h"
#include "sim/world.h"

namespace periskin {
namespace {

struct SessionResult : ApproachTally {
  std::vector<ApproachActivation> activations;  // per approach (Figs. 10/11)
  double threshold = 0;
  // Approaches that made contact with their own target part: pressed its taxels first, or
  // hit its link's cover where it has no taxel (the toy's balls straddle them).
  int on_target_part = 0;
  // Approaches that pressed taxels of their target part (its skin, fingertips included for a
  // hand), the paper's "skin activation" of Fig. 11.
  int pressed_target_part = 0;
  std::vector<ApproachOutcome> outcomes;  // per approach, in the shower's order
};

// How many seeds each check runs on: PERISKIN_SCENARIO_SEEDS, else 1.
int seed_count() {
  const char* v = std::getenv("PERISKIN_SCENARIO_SEEDS");
  if (!v) return 1;
  const int n = std::atoi(v);
  return n >= 1 && n <= 100 ? n : 1;
}

SceneDescription demo(const std::string& scene_name) {
  return load_scene(resource_file("scenes", scene_name), RobotModel::icub_v2());
}

SessionResult run_session(SceneDescription d, const std::string& label) {
  World w(d);
  ControlTrace trace(0.01);
  w.step();
  for (int i = 0; i < 200000 && (w.shower().active || !w.objects().empty()); ++i) {
    w.step_for(0.01);
    trace.record(w);
  }
  SessionResult r;
  static_cast<ApproachTally&>(r) = tally(w.approach_outcomes());
  r.threshold = w.pps().params().threshold;
  r.activations = trace.approach_activations(w.approach_outcomes(), r.threshold);
  r.outcomes.assign(w.approach_outcomes().begin(), w.approach_outcomes().end());
  for (const ApproachOutcome& o : w.approach_outcomes()) {
    r.on_target_part += (o.touched_part && *o.touched_part == o.part) ||
                        (o.bumped && o.bumped_link == skin_part_link(o.part));
    r.pressed_target_part += o.touched_part && *o.touched_part == o.part;
  }
  const std::string closest =
      r.no_contact > 0 ? std::to_string(100 * r.closest).substr(0, 4) + " cm" : "-";
  std::printf(
      "[ %s seed %llu, controller %s ] %d approaches: %d pressed the skin, %d hit the body, %d "
      "no contact, %d on the target part (%d pressed its skin); closest kept %s\n",
      label.c_str(), static_cast<unsigned long long>(d.seed),
      std::string(to_string(w.controller().mode())).c_str(), r.approaches, r.touched, r.bumped,
      r.no_contact, r.on_target_part, r.pressed_target_part, closest.c_str());
  return r;
}

// Every seed of the check: the scene's own and the ones after it.
template <typename Check>
void on_each_seed(const std::string& scene_name, std::optional<ControlMode> mode, Check check) {
  const SceneDescription base = demo(scene_name);
  for (int k = 0; k < seed_count(); ++k) {
    SceneDescription d = base;
    d.seed = base.seed + static_cast<std::uint64_t>(k);
    if (mode) d.control_mode = *mode;
    SCOPED_TRACE(scene_name + " seed " + std::to_string(d.seed));
    check(run_session(d, scene_name));
  }
}

// Approaches that made contact anywhere on the body: pressed taxels or, for the toy (a
// dumbbell), hit a cover between them (SessionResult::on_target_part: on the part itself).
int contacts(const SessionResult& r) {
  return r.approaches - r.no_contact;
}

// The demos are in the paper's setting: it comes with their representation files.
TEST(PaperSettingScenario, TheDemosRunThePapersSetting) {
  for (const char* scene : {"avoidance-left-forearm.toml", "avoidance-right-palm.toml",
                            "reaching-left-forearm.toml", "reaching-right-palm.toml"}) {
    const SceneDescription d = demo(scene);
    const World w(d);
    const PpsParams& p = w.pps().params();
    EXPECT_EQ(p.modality, Modality::D1) << scene;
    EXPECT_EQ(p.rf.preset, RfPreset::Original) << scene;
    EXPECT_EQ(p.fields, TaxelFields::Virtual) << scene;
    EXPECT_EQ(p.normalisation, Normalisation::PeakOne) << scene;
    EXPECT_DOUBLE_EQ(p.threshold, 0.4) << scene;
    EXPECT_FALSE(d.control.use_torso) << scene;  // arm-only control
  }
}

TEST(PaperSettingScenario, AvoidanceKeepsTheLeftForearmUntouched) {
  on_each_seed("avoidance-left-forearm.toml", std::nullopt, [](const SessionResult& r) {
    ASSERT_EQ(r.approaches, 20);
    EXPECT_GE(r.no_contact, 19);
  });
}

TEST(PaperSettingScenario, AvoidanceKeepsTheRightPalmUntouched) {
  on_each_seed("avoidance-right-palm.toml", std::nullopt, [](const SessionResult& r) {
    ASSERT_EQ(r.approaches, 20);
    EXPECT_GE(r.no_contact, 19);
  });
}

// Without the controller the very same approaches touch: the avoidance checks above
// could fail.
TEST(PaperSettingScenario, WithTheControllerOffTheSameApproachesTouch) {
  for (const char* scene : {"avoidance-left-forearm.toml", "avoidance-right-palm.toml"})
    on_each_seed(scene, ControlMode::Off, [](const SessionResult& r) {
      ASSERT_EQ(r.approaches, 20);
      EXPECT_GE(contacts(r), 19);
    });
}

TEST(PaperSettingScenario, ReachingTouchesWithTheLeftForearm) {
  on_each_seed("reaching-left-forearm.toml", std::nullopt, [](const SessionResult& r) {
    ASSERT_EQ(r.approaches, 20);
    EXPECT_GE(contacts(r), 18);
    // With the forearm itself (20 of 20 on seeds 41-45): the scene aims at the forearm's
    // modules away from the wrist, whose objects the hand reaches first (the scene's notes).
    EXPECT_GE(r.on_target_part, 18);
    // And on its skin, as Fig. 11's skin activation testifies (20 of 20 on seeds 41-45).
    EXPECT_GE(r.pressed_target_part, 18);
  });
}

// The hand's skin (taxels pressed, the thumb's fingertip included: it stands in front of
// the palm's thumb side) in 20, 20, 19, 19 and 20 of 20 on seeds 42-46, as many as with
// the controller off; with the palm free to turn (`[control] orientation = "free"`) or the
// toy brought from the avoidance demo's 8 cm square, it strikes the palm cover's
// little-finger edge instead in up to 9 of 20 (README "On the right palm reaching").
TEST(PaperSettingScenario, ReachingTouchesWithTheRightPalm) {
  on_each_seed("reaching-right-palm.toml", std::nullopt, [](const SessionResult& r) {
    ASSERT_EQ(r.approaches, 20);
    EXPECT_GE(contacts(r), 18);
    EXPECT_GE(r.on_target_part, 18);       // with the hand itself
    EXPECT_GE(r.pressed_target_part, 18);  // on its skin
  });
}

// The palm's reach is a translation: the hand keeps its orientation while P moves along +N
// (the Cartesian controller given a zero angular velocity). With the orientation free the
// same session presses the skin in fewer approaches: the palm tilts 10-16 degrees on its
// way and its little-finger edge leads.
// Reaching moves the part to the object, not only lets the object arrive: with the
// controller off the same approaches (the shower draws the same targets and speeds in the
// same order) also end on the skin, but later. Each reaching approach is over sooner than
// its counterpart with the controller off in at least 18 of 20, so the contact was the
// part's doing: 20 of 20 on each of the five seeds of scripts/scenario-seeds, on the palm
// by a median 0.75-1.22 s (0.42-2.55 s), on the forearm by a median 0.21-0.53 s (0.11-1.82 s).
void expect_reaching_meets_the_object_sooner(const std::string& scene_name) {
  const SceneDescription base = demo(scene_name);
  for (int k = 0; k < seed_count(); ++k) {
    SceneDescription d = base;
    d.seed = base.seed + static_cast<std::uint64_t>(k);
    SCOPED_TRACE(scene_name + " seed " + std::to_string(d.seed));
    const SessionResult reach = run_session(d, scene_name);
    d.control_mode = ControlMode::Off;
    const SessionResult off = run_session(d, scene_name + ", controller off");
    ASSERT_EQ(reach.outcomes.size(), 20u);
    ASSERT_EQ(off.outcomes.size(), 20u);
    int sooner = 0;
    std::vector<double> gain;  // s, how much sooner
    for (std::size_t i = 0; i < reach.outcomes.size(); ++i) {
      const ApproachOutcome& a = reach.outcomes[i];
      const ApproachOutcome& b = off.outcomes[i];
      ASSERT_EQ(a.slot, b.slot) << "approach " << i << ": the shower drew another target";
      gain.push_back((b.end - b.start) - (a.end - a.start));
      sooner += gain.back() > 0.1;
    }
    std::sort(gain.begin(), gain.end());
    std::printf("  %d of 20 reaching approaches over sooner than with the controller off "
                "(by %.2f to %.2f s, median %.2f)\n",
                sooner, gain.front(), gain.back(), gain[gain.size() / 2]);
    EXPECT_GE(sooner, 18);
  }
}

TEST(PaperSettingScenario, ReachingMeetsTheObjectSoonerThanItComesOnTheRightPalm) {
  expect_reaching_meets_the_object_sooner("reaching-right-palm.toml");
}

TEST(PaperSettingScenario, ReachingMeetsTheObjectSoonerThanItComesOnTheLeftForearm) {
  expect_reaching_meets_the_object_sooner("reaching-left-forearm.toml");
}

TEST(PaperSettingScenario, ThePalmReachesWithoutTurning) {
  SceneDescription d = demo("reaching-right-palm.toml");
  ASSERT_EQ(d.control.orientation, ControlOrientation::Hold);
  const SessionResult held = run_session(d, "reaching-right-palm.toml");
  d.control.orientation = ControlOrientation::Free;
  const SessionResult free = run_session(d, "reaching-right-palm.toml, orientation free");
  EXPECT_LT(free.pressed_target_part, held.pressed_target_part);
}

// The paper's Figs. 10/11, read per approach: how far the object came into the field of
// the module that reacted first before its activation crossed the threshold (the entry
// D minus the crossing D), the activation on entry, and whether it rose
// (ApproachActivation::rose: below the threshold on entry, crossed 3 cm or more further in).
struct Rise {
  int crossed = 0;
  int rose = 0;
  double median_travel = 0;  // m
  double mean_entry_activation = 0;
  int steps = 0;  // crossings within 1 cm of the entry
};

Rise rise_of(const SessionResult& r) {
  Rise out;
  std::vector<double> travel;
  double entry = 0;
  for (const ApproachActivation& a : r.activations) {
    if (!a.crossed() || std::isnan(a.entry_distance) || std::isnan(a.crossing_distance)) continue;
    ++out.crossed;
    out.rose += a.rose(r.threshold);
    travel.push_back(a.entry_distance - a.crossing_distance);
    entry += a.entry_activation;
    out.steps += travel.back() < 0.01;
  }
  if (travel.empty()) return out;
  std::sort(travel.begin(), travel.end());
  out.median_travel = travel[travel.size() / 2];
  out.mean_entry_activation = entry / out.crossed;
  std::printf("  rise: %d crossings, %d rose, median %.1f cm into the field, %d within 1 cm of "
              "the entry, mean activation on entry %.2f\n",
              out.crossed, out.rose, 100 * out.median_travel, out.steps,
              out.mean_entry_activation);
  return out;
}

// In the paper's setting the activation of the module that reacts rises as the object
// comes closer on the left forearm: below the threshold on entry and crossed 3 cm or more
// further in, in at least 12 of 20 approaches on each seed (15, 15, 12, 16 and 16 on the
// five seeds of scripts/scenario-seeds). The others step up at the edge of the field on
// the outer patch's modules, whose far field only their own approaches cross; the palm's
// four modules lie inside one another's fields, so its curve is flat beyond 2 cm and it
// is not held to this (README "Two meanings of 0.4").
TEST(PaperSettingScenario, TheActivationRisesAsTheObjectComesCloser) {
  on_each_seed("avoidance-left-forearm.toml", std::nullopt, [](const SessionResult& r) {
    const Rise k = rise_of(r);
    EXPECT_GE(k.crossed, 18);
    EXPECT_GE(k.rose, 12);
    EXPECT_GE(k.median_travel, 0.08);
    EXPECT_LT(k.mean_entry_activation, 0.5 * r.threshold);
  });
}

// The right palm is not held to the rise above: its four modules lie inside one another's
// fields (7 cm wide at the skin), so the module that reacts first (101, touched in 32 of
// the 57 learned events, 61% of its samples positive) has a curve whose plateau is 0.65 of
// its peak, and 0.4 of the peak is crossed at the field's edge, as on the real robot's
// learned file (README "Two meanings of 0.4"). This pins that figure: a change that makes
// the palm's curve rise fails here and has the README rewritten.
TEST(PaperSettingScenario, TheRightPalmCrossesTheThresholdAtTheEdgeOfItsField) {
  on_each_seed("avoidance-right-palm.toml", std::nullopt, [](const SessionResult& r) {
    const Rise k = rise_of(r);
    EXPECT_GE(k.crossed, 18);
    EXPECT_LE(k.rose, 2);
    EXPECT_LT(k.median_travel, 0.015);
  });
}

// The palm's template is the 2015 code's: four represented modules, and module 124 (the
// thumb side) named by the mapping but without a representation, so a touch there is a
// learned event whose four modules all learn negatives; the fingertips are unmapped.
TEST(PaperSettingScenario, ThePalmTemplateMapsModule124WithoutARepresentation) {
  const World w(demo("train-right-palm.toml"));
  const auto p = w.part_index(SkinPartId::RightHand);
  ASSERT_TRUE(p);
  const PartRepresentation& part = w.pps().part(*p);
  EXPECT_EQ(part.ids(), (std::vector<int>{101, 103, 118, 137}));
  EXPECT_TRUE(part.maps_to(124));
  int palm = 0, on_124 = 0;
  for (const Taxel& t : w.skin().parts()[*p].taxels) {
    const int id = part.mapping()[static_cast<std::size_t>(t.slot)];
    if (t.slot < 96) {
      EXPECT_EQ(id, -1) << "fingertip slot " << t.slot;
      continue;
    }
    ++palm;
    EXPECT_GE(id, 0) << "palm slot " << t.slot;
    on_124 += id == 124;
  }
  EXPECT_EQ(palm, 44);  // 48 slots, four thermal pads
  EXPECT_EQ(on_124, 8);
}

// The 2D demos stay as options (their files carry the 2D setting they were learned in).
TEST(TwoDimensionalScenario, AvoidanceKeepsTheLeftForearmUntouched) {
  const SessionResult r =
      run_session(demo("avoidance-left-forearm-2d.toml"), "avoidance-left-forearm-2d.toml");
  ASSERT_EQ(r.approaches, 20);
  EXPECT_GE(r.no_contact, 19);
}

// The palm's rising trace is the 2D variant's: the time to contact falls as the object
// comes on, so the activation of the module that reacts is 0 on entry and crosses the
// threshold well inside the field (20 of 20 rose on each of seeds 32-36, crossing at a
// median 8.2-9.3 cm; README "Two meanings of 0.4"), while the 1D palm steps up at the
// field's edge (TheRightPalmCrossesTheThresholdAtTheEdgeOfItsField).
TEST(TwoDimensionalScenario, OnTheRightPalmTheActivationRisesAndKeepsItUntouched) {
  const SessionResult r =
      run_session(demo("avoidance-right-palm-2d.toml"), "avoidance-right-palm-2d.toml");
  ASSERT_EQ(r.approaches, 20);
  EXPECT_GE(r.no_contact, 19);
  const Rise k = rise_of(r);
  EXPECT_GE(k.crossed, 18);
  EXPECT_GE(k.rose, 18);
  EXPECT_GE(k.median_travel, 0.05);
  EXPECT_LT(k.mean_entry_activation, 0.5 * r.threshold);
}

}  // namespace
}  // namespace periskin
