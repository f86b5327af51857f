// What the buttons and shortcuts do to the World: the approach and shower the
// Objects panel describes, pins, and the Parameters panel's live and confirmed
// changes (a change of bins never drops learned counts without confirmation).
#include "app/ui/user_actions.h"

#include <gtest/gtest.h>

#include "app/ui/session_record.h"
#include "app_test_support.h"
#include "core/error.h"
#include "sim/view_builder.h"

namespace periskin::app {
namespace {

constexpr const char* kScene = R"(
[scene]
name = "actions"
seed = 5
[skin]
selected = ["l_forearm:291"]
)";

// Teaches the inspected taxel's part a few examples so that there are counts to lose.
void learn_something(AppState& s) {
  const auto p = *s.world->part_index(SkinPartId::LeftForearm);
  const PartRepresentation& part = s.world->pps().part(p);
  BodyRepresentation body = s.world->pps().representation();
  PartRepresentation* target = body.find(part.name());
  ASSERT_NE(target, nullptr);
  target->representation(0).add_sample(0.05, 0.0, true);
  target->representation(0).add_sample(0.15, 0.0, false);
  s.world->set_representation(body);
  ASSERT_EQ(s.world->pps().representation().total_samples(), 2u);
}

TEST(UserActionsTest, TheApproachAimsAtTheInspectedTaxelWithThePanelsSettings) {
  AppState s = testing::app_state(kScene);
  s.ui.objects.speed_min = 0.12f;
  s.ui.objects.speed_max = 0.07f;  // reversed: still a valid range
  s.ui.objects.spread = 0.02f;
  const ApproachRequest r = approach_request(s);
  EXPECT_EQ(r.part, SkinPartId::LeftForearm);
  ASSERT_TRUE(r.slot.has_value());
  EXPECT_EQ(*r.slot, 291);
  EXPECT_NEAR(r.speed_min, 0.07, 1e-6);
  EXPECT_NEAR(r.speed_max, 0.12, 1e-6);
  EXPECT_NEAR(r.landing_sigma, 0.02, 1e-6);
  EXPECT_DOUBLE_EQ(r.object.size, s.ui.objects.kind.size);

  s.ui.objects.at_selected_taxel = false;
  s.ui.objects.part = 6;  // torso
  const ApproachRequest q = approach_request(s);
  EXPECT_EQ(q.part, kAllSkinParts[6]);
  EXPECT_FALSE(q.slot.has_value());
}

TEST(UserActionsTest, ShowerStartsWithThePanelsCountAndStops) {
  AppState s = testing::app_state(kScene);
  s.ui.objects.shower_count = 7;
  toggle_shower(s, 0);
  ASSERT_TRUE(s.world->shower().active);
  EXPECT_EQ(s.world->shower().count, 7);
  s.world->step_for(0.01);
  EXPECT_EQ(s.world->shower().started, 1);
  toggle_shower(s, 0);
  EXPECT_FALSE(s.world->shower().active);
}

TEST(UserActionsTest, ARefusedApproachIsReportedNotThrown) {
  AppState s = testing::app_state(std::string(kScene) + "[physics]\nmax_objects = 1\n");
  ObjectSpec o;
  o.pose = Iso3(Eigen::Translation3d(0.5, 0, 0.3));
  ASSERT_TRUE(s.world->add_object(o).added());
  EXPECT_NO_THROW(approach(s, 0));
  EXPECT_EQ(s.world->objects().size(), 1u);  // the cap refused the approach's object
  EXPECT_FALSE(s.ui.status.empty());
}

TEST(UserActionsTest, AnUnknownInspectedTaxelFallsBackToTheWholePart) {
  AppState s = testing::app_state(kScene);
  s.view.selected = {{SkinPartId::LeftForearm, 3000}};  // no such slot
  const ApproachRequest r = approach_request(s);
  EXPECT_EQ(r.part, SkinPartId::LeftForearm);
  EXPECT_FALSE(r.slot.has_value());
}

TEST(UserActionsTest, PinsAreUniqueAndUnknownTaxelsAreRefused) {
  AppState s = testing::app_state(kScene);
  const TaxelRef t{SkinPartId::LeftForearm, 291};
  toggle_pin(s, t, 0);
  EXPECT_TRUE(is_pinned(s, t));
  toggle_pin(s, TaxelRef{SkinPartId::LeftForearm, 5000}, 0);
  EXPECT_EQ(s.world->probes().size(), 1u);
  toggle_pin(s, t, 0);
  EXPECT_FALSE(is_pinned(s, t));
}

TEST(UserActionsTest, LiveParametersApplyAtOnceAndKeepTheCounts) {
  AppState s = testing::app_state(kScene);
  learn_something(s);
  PpsParams p = s.world->pps().params();
  p.threshold = 0.25;
  p.sigma_bins = 2.0;
  p.rf.half_angle = deg2rad(30);
  p.d_bins = 7;  // a bin change is not live: ignored here
  apply_live_parameters(s, p, 0);
  const PpsParams& now = s.world->pps().params();
  EXPECT_DOUBLE_EQ(now.threshold, 0.25);
  EXPECT_DOUBLE_EQ(now.sigma_bins, 2.0);
  EXPECT_NEAR(now.rf.half_angle, deg2rad(30), 1e-12);
  EXPECT_EQ(now.d_bins, 20);
  EXPECT_EQ(s.world->pps().representation().total_samples(), 2u);
}

// The Parameters panel's receptive-field preset and normalisation are live: the
// World's parts take them, the counts stay, and the curve is the other normalisation's.
TEST(UserActionsTest, TheFieldPresetAndTheNormalisationApplyLive) {
  AppState s = testing::app_state(kScene);
  const auto part = *s.world->part_index(SkinPartId::LeftForearm);
  // One sample in four at 5 cm touched: a probability of 0.25 there, the peak all the same.
  BodyRepresentation body = s.world->pps().representation();
  Representation& taught = body.find(s.world->pps().part(part).name())->representation(0);
  for (int k = 0; k < 4; ++k) taught.add_sample(0.05, 0.0, k == 0);
  s.world->set_representation(body);
  PpsParams p = s.world->pps().params();
  ASSERT_EQ(p.rf.preset, RfPreset::Original);
  ASSERT_EQ(p.normalisation, Normalisation::PeakOne);
  const double peak_one = s.world->pps().part(part).representation(0).activation(0.05);
  EXPECT_NEAR(peak_one, 1.0, 0.01);  // its only positive bin, divided by its own peak
  p.rf.preset = RfPreset::Later;
  p.normalisation = Normalisation::Probability;
  apply_live_parameters(s, p, 0);
  EXPECT_EQ(s.world->pps().params().rf.preset, RfPreset::Later);
  EXPECT_EQ(s.world->pps().params().normalisation, Normalisation::Probability);
  const Representation& r = s.world->pps().part(part).representation(0);
  EXPECT_EQ(r.params().rf.preset, RfPreset::Later);
  EXPECT_NEAR(r.activation(0.05), 0.25, 0.02);  // a probability: one sample in four
  EXPECT_EQ(s.world->pps().representation().total_samples(), 4u);
}

TEST(UserActionsTest, AnInvalidLiveValueIsReportedAndTheWorldKeepsItsParameters) {
  AppState s = testing::app_state(kScene);
  PpsParams p = s.world->pps().params();
  p.sample_step = -1;
  apply_live_parameters(s, p, 0);
  EXPECT_DOUBLE_EQ(s.world->pps().params().sample_step, PpsParams{}.sample_step);
  EXPECT_NE(s.ui.status.find("sample_step"), std::string::npos) << s.ui.status;
}

TEST(UserActionsTest, NewBinsApplyAtOnceWhenNothingWasLearned) {
  AppState s = testing::app_state(kScene);
  s.ui.parameters.edited.d_bins = 10;
  EXPECT_EQ(propose_bins(s, 0), BinChange::Applied);
  EXPECT_EQ(s.world->pps().params().d_bins, 10);
  EXPECT_FALSE(s.ui.parameters.layout_pending);
}

TEST(UserActionsTest, NewBinsWaitForConfirmationWhenCountsWouldBeLost) {
  AppState s = testing::app_state(kScene);
  learn_something(s);
  s.ui.parameters.edited.d_bins = 10;
  EXPECT_EQ(propose_bins(s, 0), BinChange::NeedsConfirmation);
  EXPECT_TRUE(s.ui.parameters.layout_pending);
  EXPECT_TRUE(s.ui.parameters.ask_layout);
  EXPECT_EQ(s.world->pps().params().d_bins, 20);  // nothing changed yet
  EXPECT_EQ(s.world->pps().representation().total_samples(), 2u);

  cancel_bins(s);
  EXPECT_FALSE(s.ui.parameters.layout_pending);
  EXPECT_EQ(s.ui.parameters.edited.d_bins, 20);
  EXPECT_EQ(s.world->pps().representation().total_samples(), 2u);

  s.ui.parameters.edited = PpsParams::two_dimensional();
  ASSERT_EQ(propose_bins(s, 0), BinChange::NeedsConfirmation);
  confirm_bins(s, 0);
  EXPECT_EQ(s.world->pps().params().modality, Modality::D2);
  EXPECT_EQ(s.world->pps().representation().total_samples(), 0u);
  EXPECT_FALSE(s.ui.parameters.layout_pending);
}

TEST(UserActionsTest, SameBinsAreNoChange) {
  AppState s = testing::app_state(kScene);
  learn_something(s);
  s.ui.parameters.edited.threshold = 0.9;  // not a layout field
  EXPECT_EQ(propose_bins(s, 0), BinChange::None);
  EXPECT_EQ(s.world->pps().representation().total_samples(), 2u);
}

TEST(UserActionsTest, ClearRemovesObjectsAndEndsADrag) {
  AppState s = testing::app_state(kScene);
  ObjectSpec o;
  o.pose = Iso3(Eigen::Translation3d(0.4, 0, 0.3));
  const int id = s.world->add_object(o).id;
  s.world->drag_object(id, Vec3(0.4, 0, 0.4));
  s.ui.drag = ObjectDrag{id, Vec3::Zero(), Vec3::UnitX()};
  clear_objects(s, 0);
  EXPECT_TRUE(s.world->objects().empty());
  EXPECT_FALSE(s.ui.drag.has_value());
  EXPECT_FALSE(s.world->dragged_object().has_value());
}

}  // namespace
}  // namespace periskin::app

namespace periskin::app {
namespace {

// The Parameters panel's fields mode is live: with the paper's virtual fields the
// inspected taxel's field stands on its module's centre, with every_taxel on the taxel
// itself, and the counts stay.
TEST(UserActionsTest, TheFieldsModeAppliesLiveAndMovesTheTaxelsField) {
  AppState s = testing::app_state(std::string(kScene) + "receptive_fields = true\n");
  learn_something(s);
  s.world->step_for(0.1);  // the virtual taxels' poses evaluated
  const SkinPart& part = *s.world->skin().find(SkinPartId::LeftForearm);
  const auto p_index = *s.world->part_index(SkinPartId::LeftForearm);
  // A taxel of a represented module that is not the module's centre.
  const Taxel* t = nullptr;
  Vec3 own = Vec3::Zero(), centre = Vec3::Zero();
  for (const Taxel& c : part.taxels) {
    const int module = s.world->pps().part(p_index).representation_of_slot(c.slot);
    if (module < 0) continue;
    own = s.world->taxel_position(part, c);
    centre = s.world->pps().virtual_poses(p_index)[static_cast<std::size_t>(module)].position;
    if ((centre - own).norm() > 0.005) {
      t = &c;
      break;
    }
  }
  ASSERT_NE(t, nullptr);
  s.view.selected = {TaxelRef{SkinPartId::LeftForearm, t->slot}};
  // The cone's apex: the 2015 field's cone starts at the taxel it belongs to.
  const auto field_at = [&] {
    const SceneView v = build_scene_view(*s.world, s.view);
    EXPECT_EQ(v.cones.size(), 2u);  // the original field: its cylinder and its cone
    return v.cones.empty() ? Vec3(Vec3::Constant(1e9)) : Vec3(v.cones.back().apex.cast<double>());
  };
  ASSERT_EQ(s.world->pps().params().fields, TaxelFields::Virtual);
  EXPECT_LT((field_at() - centre).norm(), 1e-5);
  PpsParams p = s.world->pps().params();
  p.fields = TaxelFields::EveryTaxel;
  apply_live_parameters(s, p, 0);
  EXPECT_EQ(s.world->pps().params().fields, TaxelFields::EveryTaxel);
  EXPECT_LT((field_at() - own).norm(), 1e-5);
  EXPECT_EQ(s.world->pps().representation().total_samples(), 2u);
  p.fields = TaxelFields::Virtual;
  apply_live_parameters(s, p, 0);
  // No step: a change of parameters places the virtual taxels again at once (a paused
  // app draws the field on the module's centre, not at its link-local pose).
  EXPECT_LT((field_at() - centre).norm(), 1e-5);
}

// The contacts rule is the World's at once, and a recorded session repeats it (with the
// fields mode and the field preset, which its "pps" action carries now).
TEST(UserActionsTest, TheContactsRuleAppliesLiveAndASessionRepeatsIt) {
  AppState s = testing::app_state(kScene);
  s.recorder = std::make_shared<SessionRecorder>("", false, 1);
  ASSERT_EQ(s.world->pps().contact_rule(), ContactRule::Represented);
  set_contact_rule(s, ContactRule::AnyOnPart, 0);
  EXPECT_EQ(s.world->pps().contact_rule(), ContactRule::AnyOnPart);
  PpsParams p = s.world->pps().params();
  p.fields = TaxelFields::EveryTaxel;
  p.rf.preset = RfPreset::Later;
  apply_live_parameters(s, p, 0);
  const Session session = s.recorder->session(*s.world);
  ASSERT_EQ(session.events.size(), 2u);

  AppState replayed = testing::app_state(kScene);
  for (const SessionEvent& e : session.events)
    replay_action(replayed, e, {"s.txt", e.line, 1, e.verb});
  EXPECT_EQ(replayed.world->pps().contact_rule(), ContactRule::AnyOnPart);
  EXPECT_EQ(replayed.world->pps().params().fields, TaxelFields::EveryTaxel);
  EXPECT_EQ(replayed.world->pps().params().rf.preset, RfPreset::Later);

  SessionEvent bad{0, "contacts", {{"rule", "fingers"}}, 7};
  try {
    replay_action(replayed, bad, {"s.txt", 7, 1, "contacts"});
    ADD_FAILURE() << "an unknown rule was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("s.txt:7"), std::string::npos) << e.what();
  }
  EXPECT_EQ(replayed.world->pps().contact_rule(), ContactRule::AnyOnPart);
}

}  // namespace
}  // namespace periskin::app
