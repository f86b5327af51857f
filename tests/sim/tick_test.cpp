// The stages of the tick one by one (sim/tick.h), on a real model and state, with
// the simulated body (Bullet) and the oracle, or with scripted sources; and the
// whole tick with a scripted body and perception learning what the simulated body
// and the oracle taught.
#include "sim/tick.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/scripted_sources.h"
#include "sim/tick_rig.h"

namespace periskin {
namespace {

using testing::icub;
const RobotModel& robot() { return icub(); }
const SkinModel& skin() { return testing::icub_skin(); }
using Rig = testing::TickRig;

// An object `distance` m along the normal of virtual taxel 0 of part p (believed pose).
TrackedObject in_front_of(const WorldState& s, std::size_t p, double distance, int id = 1) {
  const TaxelPose& t = s.pps.virtual_poses(p)[0];
  TrackedObject o;
  o.id = id;
  o.position = t.position + distance * t.normal;
  o.velocity = -0.1 * t.normal;
  o.radius = -1;  // the centre's distance
  return o;
}

std::vector<PerceivedObject> as_perceived(const std::vector<TrackedObject>& objects) {
  std::vector<PerceivedObject> out;
  for (const TrackedObject& t : objects) out.push_back({t.id, t.position, t.velocity, t.radius});
  return out;
}

TEST(Tick, MoveObjectsStartsADueShowerAndCarriesItsObject) {
  Rig r;
  ShowerRequest s;
  s.count = 2;
  s.approach.part = SkinPartId::LeftForearm;
  r.state.movers.schedule_shower(0.0, s);
  move_objects(r.model, r.state, r.body);
  ASSERT_TRUE(r.state.movers.shower().active);
  EXPECT_EQ(r.state.movers.shower().started, 1);
  EXPECT_EQ(r.state.counters.approaches, 1u);
  const auto objects = r.body.physics()->objects();
  ASSERT_EQ(objects.size(), 1u);
  EXPECT_EQ(r.state.movers.approach_phase(objects[0].id), ApproachPhase::Approaching);
  // One approach at a time: the next waits for this one to end.
  move_objects(r.model, r.state, r.body);
  EXPECT_EQ(r.state.movers.shower().started, 1);

  // A body without simulated objects (a real robot) has nothing to move.
  testing::ScriptedBody real(skin());
  WorldState other(r.model, PpsParams{}, 7);
  other.movers.schedule_shower(0.0, s);
  move_objects(r.model, other, real);
  EXPECT_FALSE(other.movers.shower().active);
  EXPECT_EQ(other.counters.approaches, 0u);
}

TEST(Tick, AdvanceBodyMovesTheBodyAndReadsItsSkin) {
  Rig r;
  testing::ScriptedBody body(skin());
  body.part_of = testing::part_indices(skin());
  const std::size_t torso = r.part(SkinPartId::Torso);
  const int slot = skin().parts()[torso].taxels[3].slot;
  SkinContact c;
  c.object = 4;
  c.part = SkinPartId::Torso;
  c.slots = {slot};
  c.pressures = {120};
  body.script[1] = {c};

  JointVector q = r.state.joints;
  q[kLeftElbow] += 0.2;
  set_joints(r.model, r.state, q, BodyMotion::Teleport);
  advance_body(r.model, r.state, body);
  EXPECT_EQ(body.last_motion, BodyMotion::Teleport);
  EXPECT_TRUE(body.commanded.isApprox(q));
  EXPECT_FALSE(r.state.teleport_pending);
  EXPECT_EQ(r.state.ticks, 1u);
  EXPECT_NEAR(r.state.time, 0.001, 1e-15);
  EXPECT_EQ(r.state.skin[torso].pressure[static_cast<std::size_t>(slot)], 120);

  // The next tick moves (no teleport); the touch is over.
  advance_body(r.model, r.state, body);
  EXPECT_EQ(body.last_motion, BodyMotion::Move);
  EXPECT_EQ(r.state.skin[torso].pressure[static_cast<std::size_t>(slot)], 0);

  // A body that measures its joints (encoders) sets them, with the poses.
  JointVector encoders = robot().home();
  encoders[kRightElbow] = deg2rad(70);
  body.encoders = encoders;
  advance_body(r.model, r.state, body);
  EXPECT_TRUE(r.state.joints.isApprox(encoders));
  const auto expected = robot().link_poses(encoders);
  for (std::size_t i = 0; i < expected.size(); ++i)
    EXPECT_TRUE(r.state.link_poses[i].isApprox(expected[i]));
}

TEST(Tick, PerceiveSeesTheSimulatedObjectsAndNothingElse) {
  Rig r;
  ObjectSpec o;
  o.gravity = false;
  o.pose = Iso3(Eigen::Translation3d(Vec3(-0.5, 0.1, 0.3)));
  ASSERT_TRUE(r.body.physics()->add_object(o).added());
  perceive(r.model, r.state, r.oracle, r.body);
  ASSERT_EQ(r.state.perceived.size(), 1u);
  EXPECT_TRUE(r.state.perceived[0].position.isApprox(Vec3(-0.5, 0.1, 0.3)));
  EXPECT_EQ(r.state.perceived[0].id, r.oracle.objects()[0].id);

  // With a real body there is no truth to hand over: the perception has its own.
  testing::ScriptedBody real(skin());
  testing::ScriptedPerception seen;
  seen.script[1] = {in_front_of(r.state, 0, 0.1, 9)};
  perceive(r.model, r.state, seen, real);
  EXPECT_EQ(seen.truth_seen, 0u);
  ASSERT_EQ(r.state.perceived.size(), 1u);
  EXPECT_EQ(r.state.perceived[0].id, 9);
}

// The perceived object flies along the normal of the torso's virtual taxel 0 for a
// second, then touches the skin under it: the contact's onset teaches the part.
TEST(Tick, SenseTouchLearnsAtTheOnsetOfAContact) {
  for (const bool learning : {true, false}) {
    Rig r;
    r.model.learning = learning;
    const std::size_t torso = r.part(SkinPartId::Torso);
    update_peripersonal_space(r.model, r.state);
    for (int i = 0; i < 1000; ++i) {
      r.advance_clock();
      r.state.perceived = as_perceived({in_front_of(r.state, torso, 0.15 - 0.00015 * i)});
      update_peripersonal_space(r.model, r.state);
    }
    testing::ScriptedBody body(skin());
    body.part_of = testing::part_indices(skin());
    SkinContact c;
    c.object = 1;
    c.part = SkinPartId::Torso;
    c.slots = {r.state.pps.virtual_ids(torso)[0]};
    for (std::uint64_t tick : {1, 2, 4}) body.script[tick] = {c};
    for (int i = 0; i < 4; ++i) {
      body.advance(WorldModel::kTimeStep);
      sense_touch(r.model, r.state, body, r.oracle);
    }
    // Onsets at ticks 1 and 4; tick 2 continues the first contact.
    EXPECT_EQ(r.state.counters.contacts, 2u);
    EXPECT_EQ(r.state.counters.part_contacts[SkinPartId::Torso], 2u);
    EXPECT_EQ(r.state.log.logged(), 2u);
    EXPECT_EQ(r.state.counters.learned_events, learning ? 1u : 0u)
        << "the second onset finds the buffer consumed";
    EXPECT_EQ(r.state.pps.part(torso).total_samples() > 0, learning);
  }
}

// A perception that numbers its own tracks (the eyes): the touch goes to the perceived
// object nearest the touched taxels on the believed body, within kTouchGate.
TEST(Tick, SenseTouchPairsATouchWithWhatItSeesByPlaceWhenTheIdsAreNotTheSimulations) {
  for (const double far : {0.0, kTouchGate + 0.05}) {
    Rig r;
    const std::size_t torso = r.part(SkinPartId::Torso);
    update_peripersonal_space(r.model, r.state);
    for (int i = 0; i < 1000; ++i) {
      r.advance_clock();
      // Track 42 flies in to the taxel; track 43 stays half a metre out.
      r.state.perceived = as_perceived({in_front_of(r.state, torso, far + 0.15 - 0.00015 * i, 42),
                                        in_front_of(r.state, torso, 0.5, 43)});
      update_peripersonal_space(r.model, r.state);
    }
    testing::ScriptedBody body(skin());
    body.part_of = testing::part_indices(skin());
    SkinContact c;
    c.object = 1;  // the simulation's id: neither track's
    c.part = SkinPartId::Torso;
    c.slots = {r.state.pps.virtual_ids(torso)[0]};
    body.script[1] = {c};
    body.advance(WorldModel::kTimeStep);
    testing::ScriptedPerception eyes;
    eyes.simulation_ids = false;
    sense_touch(r.model, r.state, body, eyes);
    EXPECT_EQ(r.state.counters.contacts, 1u);
    if (far == 0.0) {
      EXPECT_EQ(r.state.counters.learned_events, 1u) << "track 42 is at the taxel";
      EXPECT_EQ(r.state.counters.unseen_touches, 0u);
      EXPECT_GT(r.state.pps.part(torso).total_samples(), 0u);
    } else {
      EXPECT_EQ(r.state.counters.learned_events, 0u) << "no track within the gate";
      EXPECT_EQ(r.state.counters.unseen_touches, 1u);
      EXPECT_NE(r.state.log.events().back().text.find("no perceived object near the touch"),
                std::string::npos);
    }
  }
  // The oracle's ids are the simulation's: no track of id 1, nothing learned, nothing
  // paired by place (the oracle's runs are as they were).
  Rig r;
  const std::size_t torso = r.part(SkinPartId::Torso);
  update_peripersonal_space(r.model, r.state);
  for (int i = 0; i < 1000; ++i) {
    r.advance_clock();
    r.state.perceived = as_perceived({in_front_of(r.state, torso, 0.15 - 0.00015 * i, 42)});
    update_peripersonal_space(r.model, r.state);
  }
  testing::ScriptedBody body(skin());
  body.part_of = testing::part_indices(skin());
  SkinContact c;
  c.object = 1;
  c.part = SkinPartId::Torso;
  c.slots = {r.state.pps.virtual_ids(torso)[0]};
  body.script[1] = {c};
  body.advance(WorldModel::kTimeStep);
  sense_touch(r.model, r.state, body, r.oracle);
  EXPECT_EQ(r.state.counters.learned_events, 0u);
  EXPECT_EQ(r.state.counters.unseen_touches, 0u);
}

// A perception that looks: at the first tick at or after each due time the eye image
// source renders the TRUE eye view, and the perception gets the pair with the BELIEVED
// eye poses and the model's intrinsics.
class LookingPerception final : public Perception {
 public:
  void update(double, std::span<const TrueObject>, Rng&) override {}
  const std::vector<TrackedObject>& objects() const override { return none_; }
  std::string name() const override { return "looking"; }
  std::optional<double> images_due() const override { return due_; }
  void take_images(const EyeImages& e) override {
    taken.push_back(e);
    left_value = e.left->pixel(0, 0)[0];
    due_ += 1.0 / 30;
  }
  std::vector<EyeImages> taken;
  std::uint8_t left_value = 0;

 private:
  double due_ = 0.010;
  std::vector<TrackedObject> none_;
};

class PaintingEyes final : public EyeImageSource {
 public:
  EyeImagePair render_eyes(const EyeView& view) override {
    views.push_back(view);
    left = Image(view.cameras.left.width, view.cameras.left.height);
    right = Image(view.cameras.right.width, view.cameras.right.height);
    left.pixel(0, 0)[0] = 77;
    return {left, right};
  }
  std::vector<EyeView> views;
  Image left, right;
};

TEST(Tick, PerceiveRendersTheTrueEyeViewAndHandsOverTheBelievedEyePoses) {
  Rig r;
  const auto vergence = robot().joint_index("eyes_vergence");
  ASSERT_TRUE(vergence);
  r.model.errors.joint_offsets[*vergence] = deg2rad(2);
  r.model.cameras.left.fx = 230;
  update_believed_body(r.model, r.state);
  ObjectSpec o;
  o.gravity = false;
  o.pose = Iso3(Eigen::Translation3d(Vec3(-0.4, 0.0, 0.3)));
  ASSERT_TRUE(r.physics().add_object(o).added());
  LookingPerception looking;
  PaintingEyes eyes;
  for (int i = 0; i < 50; ++i) {
    r.advance_clock();
    perceive(r.model, r.state, looking, r.body, &eyes);
  }
  // Due at 10 ms and 43.3 ms: rendered at ticks 10 and 44.
  ASSERT_EQ(looking.taken.size(), 2u);
  ASSERT_EQ(eyes.views.size(), 2u);
  EXPECT_EQ(r.state.counters.eye_pairs, 2u);
  EXPECT_NEAR(looking.taken[0].stamp, 0.010, 1e-9);
  EXPECT_NEAR(looking.taken[1].stamp, 0.044, 1e-9);
  EXPECT_EQ(eyes.views[1].stamp, looking.taken[1].stamp);
  EXPECT_EQ(looking.left_value, 77);

  const EyePoses truth = eye_poses(robot(), r.state.link_poses);
  const EyePoses believed = eye_poses(robot(), r.state.believed.link_poses());
  EXPECT_TRUE(eyes.views[1].eyes.left.isApprox(truth.left));
  EXPECT_TRUE(eyes.views[1].eyes.right.isApprox(truth.right));
  EXPECT_TRUE(looking.taken[1].believed_left.isApprox(believed.left));
  EXPECT_TRUE(looking.taken[1].believed_right.isApprox(believed.right));
  EXPECT_GT(Eigen::AngleAxisd(looking.taken[1].believed_left.linear() *
                              truth.left.linear().transpose())
                .angle(),
            deg2rad(0.9))
      << "the vergence offset turns each believed eye by half of it";
  EXPECT_EQ(looking.taken[1].left_intrinsics.fx, 230);
  EXPECT_EQ(eyes.views[1].cameras.left.fx, 230);

  // What the eyes see: the body without its head, the object, the floor.
  const int head = *robot().link_index("head");
  std::size_t body_shapes = 0;
  for (const BodyShape& s : robot().shapes())
    if (s.link != head && s.link != *robot().link_index("l_eye") &&
        s.link != *robot().link_index("r_eye"))
      ++body_shapes;
  EXPECT_LT(body_shapes, robot().shapes().size());
  EXPECT_EQ(eyes.views[1].scene.shapes.size(), body_shapes + 1);
  EXPECT_TRUE(eyes.views[1].scene.taxels.empty());

  // Without a source nothing is rendered (a stereo perception counts what never came).
  LookingPerception blind;
  for (int i = 0; i < 50; ++i) {
    r.advance_clock();
    perceive(r.model, r.state, blind, r.body);
  }
  EXPECT_TRUE(blind.taken.empty());
  EXPECT_EQ(r.state.counters.eye_pairs, 2u);
}

TEST(Tick, ThePeripersonalSpaceSitsOnTheBelievedBodyAndEvaluatesAtTheSkinsRate) {
  Rig r;
  r.model.errors.part_errors[SkinPartId::LeftForearm] = Iso3(Eigen::Translation3d(0, 0, 0.03));
  update_believed_body(r.model, r.state);
  const std::size_t p = r.part(SkinPartId::LeftForearm);
  const SkinPart& part = skin().parts()[p];
  const int id = r.state.pps.virtual_ids(p)[0];
  const Taxel* t = part.taxel_at_slot(id);
  ASSERT_NE(t, nullptr);

  update_peripersonal_space(r.model, r.state);
  EXPECT_TRUE(r.state.pps.virtual_poses(p)[0].position.isApprox(
      r.state.believed.part_pose(p) * t->position, 1e-12));
  EXPECT_GT((r.state.pps.virtual_poses(p)[0].position - r.state.link_poses[static_cast<std::size_t>(
                                                            r.model.part_links[p])] *
                                                            t->position)
                .norm(),
            0.029);
  EXPECT_NEAR(r.state.next_taxel_update, WorldModel::kTaxelPeriod, 1e-12);
  EXPECT_EQ(r.state.control_parts[p].taxels.size(), part.taxels.size());

  // Between two evaluations the slots keep their activations.
  const auto slot = static_cast<std::size_t>(part.taxels[0].slot);
  r.state.skin[p].activation[slot] = 0.7;
  r.state.time = 0.01;
  update_peripersonal_space(r.model, r.state);
  EXPECT_EQ(r.state.skin[p].activation[slot], 0.7);
  r.state.time = 0.02;
  update_peripersonal_space(r.model, r.state);
  EXPECT_EQ(r.state.skin[p].activation[slot], 0.0);  // nothing perceived
  EXPECT_NEAR(r.state.next_taxel_update, 0.04, 1e-12);
}

TEST(Tick, ControlVotesWithThePeripersonalSpacesThresholdAndGazes) {
  Rig r;
  update_peripersonal_space(r.model, r.state);
  // Neither the controller nor the gaze: nothing moves.
  GazeParams off;
  off.enabled = false;
  r.state.gaze.set_params(off);
  const JointVector home = r.state.joints;
  update_control(r.model, r.state);
  EXPECT_EQ(r.state.joints, home);
  EXPECT_TRUE(r.state.joint_velocities.isZero());

  // Avoidance: taxels at 0.5 vote with the PPS threshold 0.4, not with 0.6.
  const std::size_t p = r.part(SkinPartId::LeftForearm);
  r.state.controller.set_mode(ControlMode::Avoid);
  for (std::size_t k = 0; k < 5; ++k) r.state.control_parts[p].taxels[k].activation = 0.5;
  update_control(r.model, r.state);
  EXPECT_GT(r.state.controller.status().voters, 0);
  EXPECT_FALSE(r.state.joint_velocities.isZero());
  EXPECT_NE(r.state.joints, home);
  PpsParams high = r.state.pps.params();
  high.threshold = 0.6;
  r.state.pps.set_params(high);
  update_control(r.model, r.state);
  EXPECT_EQ(r.state.controller.status().voters, 0);

  // The gaze follows the perceived object, its command held for a gaze period.
  Rig g;
  const Vec3 target(-0.35, -0.15, 0.25);
  g.state.perceived = {{3, target, Vec3::Zero(), 0.02}};
  for (int i = 0; i < 1500; ++i) {
    update_control(g.model, g.state);
    g.advance_clock();
  }
  EXPECT_EQ(g.state.gaze.status().target_id, 3);
  for (Side eye : {Side::Left, Side::Right})
    EXPECT_LT(optical_axis_distance(robot(), g.state.joints, eye, target), 0.01);
}

TEST(Tick, ProbesRecordAtTheirPeriod) {
  Rig r;
  r.state.probes = TaxelProbes(0.01);
  const std::size_t p = r.part(SkinPartId::LeftForearm);
  const int id = r.state.pps.virtual_ids(p)[0];
  r.state.probes.add({SkinPartId::LeftForearm, id});
  r.state.probes.add({SkinPartId::LeftForearm, 100000});  // no such slot
  update_peripersonal_space(r.model, r.state);
  r.state.perceived = as_perceived({in_front_of(r.state, p, 0.05)});
  r.state.skin[p].pressure[static_cast<std::size_t>(id)] = 42;
  record_probes(r.model, r.state);
  ASSERT_EQ(r.state.probes.samples(0).size(), 1u);
  const ProbeSample& s = r.state.probes.samples(0).back();
  EXPECT_NEAR(s.distance, 0.05, 1e-9);
  EXPECT_EQ(s.pressure, 42);
  const ProbeSample& none = r.state.probes.samples(1).back();
  EXPECT_TRUE(std::isnan(none.distance));
  EXPECT_EQ(none.activation, 0);
  r.state.time = 0.005;
  record_probes(r.model, r.state);
  EXPECT_EQ(r.state.probes.samples(0).size(), 1u);
  r.state.time = 0.01;
  record_probes(r.model, r.state);
  EXPECT_EQ(r.state.probes.samples(0).size(), 2u);
}

// The acceptance of the sources: what the simulated body and the oracle showed the
// tick (contacts, perceived objects), a scripted body and perception show it again;
// the tick cannot tell and learns the same.
TEST(Tick, AScriptedBodyTeachesWhatTheSimulatedBodyTaught) {
  Rig sim;
  ShowerRequest s;
  s.count = 4;
  s.approach.part = SkinPartId::LeftForearm;
  s.approach.slots = {207};
  s.approach.landing_sigma = 0.005;
  MoverContext ctx = sim.movers();
  sim.state.movers.start_shower(ctx, s);
  update_peripersonal_space(sim.model, sim.state);
  testing::ScriptedBody body(skin());
  body.part_of = testing::part_indices(skin());
  testing::ScriptedPerception perception;
  std::vector<TrackedObject> last;
  for (int i = 0; i < 25000 && sim.state.movers.shower().active; ++i) {
    step(sim.model, sim.state, WorldSources{sim.body, sim.oracle});
    const auto contacts = sim.body.contacts();
    if (!contacts.empty()) body.script[sim.state.ticks].assign(contacts.begin(), contacts.end());
    if (sim.oracle.objects().size() != last.size() ||
        (!last.empty() && sim.oracle.objects()[0].stamp != last[0].stamp)) {
      last = sim.oracle.objects();
      perception.script[sim.state.ticks] = last;
    }
  }
  ASSERT_FALSE(sim.state.movers.shower().active);
  ASSERT_GT(sim.state.counters.learned_events, 2u);

  WorldModel model(robot(), skin());
  WorldState replay(model, PpsParams{}, 7);
  update_peripersonal_space(model, replay);
  while (replay.ticks < sim.state.ticks) step(model, replay, WorldSources{body, perception});
  EXPECT_EQ(replay.counters.contacts, sim.state.counters.contacts);
  EXPECT_EQ(replay.counters.learned_events, sim.state.counters.learned_events);
  const auto& a = sim.state.pps.representation().parts();
  const auto& b = replay.pps.representation().parts();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t p = 0; p < a.size(); ++p)
    for (int i = 0; i < a[p].size(); ++i) {
      EXPECT_EQ(a[p].representation(i).positive_counts(), b[p].representation(i).positive_counts());
      EXPECT_EQ(a[p].representation(i).negative_counts(), b[p].representation(i).negative_counts());
    }
  EXPECT_GT(replay.pps.representation().total_samples(), 0u);

  // The same objects under the perception's own track numbers: every touch is paired
  // with its track by place, and the tick learns the same again.
  testing::ScriptedPerception tracks;
  tracks.simulation_ids = false;
  for (auto [tick, objects] : perception.script) {
    for (TrackedObject& t : objects) t.id += 100;
    tracks.script[tick] = objects;
  }
  WorldState renumbered(model, PpsParams{}, 7);
  update_peripersonal_space(model, renumbered);
  testing::ScriptedBody again(skin());
  again.part_of = body.part_of;
  again.script = body.script;
  while (renumbered.ticks < sim.state.ticks)
    step(model, renumbered, WorldSources{again, tracks});
  EXPECT_EQ(renumbered.counters.learned_events, sim.state.counters.learned_events);
  EXPECT_EQ(renumbered.counters.unseen_touches, 0u);
  const auto& c = renumbered.pps.representation().parts();
  for (std::size_t p = 0; p < a.size(); ++p)
    for (int i = 0; i < a[p].size(); ++i) {
      EXPECT_EQ(a[p].representation(i).positive_counts(), c[p].representation(i).positive_counts());
      EXPECT_EQ(a[p].representation(i).negative_counts(), c[p].representation(i).negative_counts());
    }
}

// A cube is perceived with its surface (the oracle knows the shape): D is measured to
// its faces, not to its bounding sphere.
TEST(Tick, PerceiveCarriesTheObjectsSurface) {
  Rig r;
  ObjectSpec o;
  o.shape = ObjectShape::Cube;
  o.size = 0.04;
  o.gravity = false;
  o.pose = Iso3(Eigen::Translation3d(Vec3(-0.5, 0.1, 0.3)));
  ASSERT_TRUE(r.body.physics()->add_object(o).added());
  perceive(r.model, r.state, r.oracle, r.body);
  ASSERT_EQ(r.state.perceived.size(), 1u);
  EXPECT_EQ(r.state.perceived[0].surface.kind, ObjectSurface::Kind::Box);
  EXPECT_NEAR(r.state.perceived[0].radius, 0.02 * std::sqrt(3.0), 1e-9);
}

// The forearm moves away from a still object at the elbow's velocity: its time to
// contact is negative (receding), not "never"; the same object carried along with the
// arm never arrives, and a still arm sees the still object never arrive.
TEST(Tick, TimeToContactIsRelativeToTheMovingArm) {
  Rig r;
  const std::size_t p = r.part(SkinPartId::LeftForearm);
  update_peripersonal_space(r.model, r.state);
  const TaxelPose t = r.state.pps.virtual_poses(p)[0];
  PerceivedObject still{1, t.position + 0.1 * t.normal, Vec3::Zero(), -1};
  EXPECT_TRUE(std::isinf(r.state.pps.observe_virtual(p, 0, still).ttc));

  r.state.joint_velocities[kLeftElbow] = 1.0;  // rad/s
  update_peripersonal_space(r.model, r.state);
  Vec3 v = r.state.pps.virtual_velocities(p)[0];
  if (v.dot(t.normal) > 0) {  // the elbow turns the other way: away is the other sign
    r.state.joint_velocities[kLeftElbow] = -1.0;
    update_peripersonal_space(r.model, r.state);
    v = r.state.pps.virtual_velocities(p)[0];
  }
  ASSERT_LT(v.dot(t.normal), -0.01);  // m/s along the normal, away from the object
  const double ttc = r.state.pps.observe_virtual(p, 0, still).ttc;
  EXPECT_LT(ttc, 0.0);
  EXPECT_TRUE(std::isfinite(ttc));
  const Vec3 d = still.position - t.position;
  EXPECT_NEAR(ttc, -d.squaredNorm() / d.dot(-v), 1e-9);
  PerceivedObject carried = still;
  carried.velocity = v;
  EXPECT_TRUE(std::isinf(r.state.pps.observe_virtual(p, 0, carried).ttc));

  // The arm stops: the velocities are zero again.
  r.state.joint_velocities.setZero();
  update_peripersonal_space(r.model, r.state);
  EXPECT_EQ(r.state.pps.virtual_velocities(p)[0], Vec3::Zero());
  EXPECT_TRUE(std::isinf(r.state.pps.observe_virtual(p, 0, still).ttc));
}

}  // namespace
}  // namespace periskin
