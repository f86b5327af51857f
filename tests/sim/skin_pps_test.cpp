#include "sim/skin_pps.h"

#include <gtest/gtest.h>

#include "pps/pps_file.h"
#include "skin/procedural_skin.h"

namespace periskin {
namespace {

const SkinModel& skin() {
  static const SkinModel s = make_procedural_skin(RobotModel::icub_v2());
  return s;
}

std::size_t index_of(SkinPartId id) {
  for (std::size_t i = 0; i < skin().parts().size(); ++i)
    if (skin().parts()[i].id == id) return i;
  return 0;
}

// Brings an object from 20 cm to the skin along the normal of part p's first virtual taxel,
// then touches that taxel with it: what the contact taught.
LearningReport teach_first_centre(SkinPps& pps, std::size_t p) {
  const TaxelPose pose = pps.virtual_poses(p)[0];
  std::vector<PerceivedObject> objects{{1, pose.position, -0.1 * pose.normal, 0.01}};
  double t = 0;
  for (int i = 0; i < 40; ++i, t += 0.01) {
    objects[0].position = pose.position + (0.2 - 0.005 * i) * pose.normal;
    pps.observe(t, objects);
  }
  const std::vector<int> slots{pps.virtual_ids(p)[0]};
  return pps.on_contact(t, p, 1, slots);
}

TEST(SkinPps, OneRepresentationPerVirtualTaxel) {
  SkinPps pps(skin(), PpsParams{});
  ASSERT_EQ(pps.part_count(), skin().parts().size());
  for (std::size_t p = 0; p < pps.part_count(); ++p) {
    EXPECT_EQ(pps.part(p).name(), skin().parts()[p].name);
    EXPECT_EQ(pps.virtual_ids(p), skin().parts()[p].virtual_taxels);
    EXPECT_EQ(pps.virtual_poses(p).size(), pps.virtual_ids(p).size());
  }
}

TEST(SkinPps, ActivatesTheTaxelAnObjectApproaches) {
  PpsParams params;
  params.fields = TaxelFields::EveryTaxel;
  SkinPps pps(skin(), params);
  const std::size_t p = index_of(SkinPartId::Torso);
  std::vector<Iso3> poses(skin().parts().size(), Iso3::Identity());
  pps.update_poses(poses);
  // Teach the first virtual taxel of the torso that 5 cm means contact.
  const LearningReport r = teach_first_centre(pps, p);
  EXPECT_TRUE(r.learned);
  EXPECT_GT(r.positive_examples, 0);
  const int slot = pps.virtual_ids(p)[0];
  const TaxelPose pose = pps.virtual_poses(p)[0];
  const std::vector<PerceivedObject> objects{
      {1, pose.position + 0.05 * pose.normal, -0.1 * pose.normal, 0.01}};
  pps.evaluate(objects);
  EXPECT_GT(pps.virtual_activations(p)[0], 0.5f);
  EXPECT_EQ(pps.best_objects(p)[0], 0);
  // Every taxel at its own pose reads its virtual taxel's representation: the virtual
  // taxel itself (a taxel too) reads the same value, its neighbours in the module
  // something, and the taxels far away nothing.
  pps.evaluate_taxels(poses, objects);
  std::vector<double> per_slot(static_cast<std::size_t>(skin().parts()[p].num_slots));
  pps.slot_activations(p, per_slot);
  EXPECT_FLOAT_EQ(static_cast<float>(per_slot[static_cast<std::size_t>(slot)]),
                  pps.virtual_activations(p)[0]);
  std::size_t lit = 0;
  for (double a : per_slot) lit += a > 0;
  EXPECT_GT(lit, 1u);
  EXPECT_LT(lit, skin().parts()[p].taxels.size() / 2);
}

// [pps] parts: a part outside the list neither learns nor activates; its counts are kept,
// and it stays quiet across a new representation.
TEST(SkinPps, AQuietPartNeitherLearnsNorActivates) {
  SkinPps pps(skin(), PpsParams{});
  const std::size_t torso = index_of(SkinPartId::Torso);
  const std::size_t forearm = index_of(SkinPartId::LeftForearm);
  std::vector<Iso3> poses(skin().parts().size(), Iso3::Identity());
  pps.update_poses(poses);
  EXPECT_TRUE(teach_first_centre(pps, torso).learned);  // every part is active by default
  const std::uint64_t torso_samples = pps.part(torso).total_samples();
  ASSERT_GT(torso_samples, 0u);

  pps.set_active_parts({"l_forearm"});
  EXPECT_FALSE(pps.part_active(torso));
  EXPECT_TRUE(pps.part_active(forearm));
  EXPECT_FALSE(teach_first_centre(pps, torso).learned);
  EXPECT_EQ(pps.part(torso).total_samples(), torso_samples);  // kept, not learned further
  EXPECT_TRUE(teach_first_centre(pps, forearm).learned);
  // What the torso learned would activate it; quiet, it does not.
  const TaxelPose pose = pps.virtual_poses(torso)[0];
  const std::vector<PerceivedObject> near{
      {1, pose.position + 0.05 * pose.normal, Vec3::Zero(), 0.01}};
  pps.evaluate(near);
  pps.evaluate_taxels(poses, near);
  for (float a : pps.virtual_activations(torso)) EXPECT_EQ(a, 0.0f);
  for (float a : pps.taxel_activations(torso)) EXPECT_EQ(a, 0.0f);
  pps.set_active_parts({});
  pps.evaluate(near);
  EXPECT_GT(pps.virtual_activations(torso)[0], 0.5f);
  // Kept across a new representation.
  pps.set_active_parts({"l_forearm"});
  pps.set_representation(pps.representation(), skin());
  EXPECT_FALSE(pps.part_active(torso));
}

TEST(SkinPps, RetuningKeepsCountsUnlessTheBinsChange) {
  SkinPps pps(skin(), PpsParams{});
  const std::size_t p = index_of(SkinPartId::LeftForearm);
  BodyRepresentation body = pps.representation();
  body.find("l_forearm")->representation(0).add_sample(0.02, 0, true);
  pps.set_representation(body, skin());
  EXPECT_EQ(pps.part(p).total_samples(), 1u);

  PpsParams q = pps.params();
  q.sigma_bins = 2.0;
  q.threshold = 0.3;
  q.rf.half_angle = deg2rad(30);
  EXPECT_FALSE(SkinPps::changes_layout(pps.params(), q));
  pps.set_params(q);
  EXPECT_EQ(pps.part(p).total_samples(), 1u);
  EXPECT_EQ(pps.params().sigma_bins, 2.0);

  q.d_bins = 10;
  EXPECT_TRUE(SkinPps::changes_layout(pps.params(), q));
  pps.set_params(q);
  EXPECT_EQ(pps.part(p).total_samples(), 0u);
  EXPECT_TRUE(SkinPps::changes_layout(PpsParams{}, PpsParams::two_dimensional()));
}

TEST(SkinPps, AMismatchedRepresentationIsRefusedAndNothingChanges) {
  SkinPps pps(skin(), PpsParams{});
  BodyRepresentation body = pps.representation();
  body.find("torso")->representation(0).add_sample(0.02, 0, true);
  pps.set_representation(body, skin());

  BodyRepresentation wrong;
  wrong.add(PartRepresentation::from_mapping("l_forearm", PpsParams{}, std::vector<int>(100, -1)));
  EXPECT_THROW(pps.set_representation(wrong, skin()), Error);
  BodyRepresentation alien;
  alien.add(PartRepresentation::from_mapping("l_foot", PpsParams{}, std::vector<int>(384, -1)));
  EXPECT_THROW(pps.set_representation(alien, skin()), Error);
  EXPECT_EQ(pps.representation().find("torso")->total_samples(), 1u);
}

// With the paper's fields (virtual), only the triangle centres have one: every taxel of
// a module shows its centre's activation, and a taxel whose module's centre sees
// nothing shows nothing even when the object is before it.
TEST(SkinPps, VirtualFieldsGiveEveryTaxelItsCentresActivation) {
  PpsParams params;
  params.fields = TaxelFields::Virtual;
  SkinPps pps(skin(), params);
  const std::size_t p = index_of(SkinPartId::Torso);
  std::vector<Iso3> poses(skin().parts().size(), Iso3::Identity());
  pps.update_poses(poses);
  ASSERT_TRUE(teach_first_centre(pps, p).learned);
  const TaxelPose pose = pps.virtual_poses(p)[0];
  const std::vector<PerceivedObject> objects{
      {1, pose.position + 0.05 * pose.normal, -0.1 * pose.normal, 0.01}};
  pps.evaluate(objects);
  pps.evaluate_taxels(poses, objects);
  const float centre = pps.virtual_activations(p)[0];
  EXPECT_GT(centre, 0.5f);
  const PartRepresentation& rep = pps.part(p);
  const auto taxel_slots = pps.taxel_slots(p);
  const auto act = pps.taxel_activations(p);
  std::size_t module = 0;
  for (std::size_t k = 0; k < taxel_slots.size(); ++k) {
    const int r = rep.representation_of_slot(taxel_slots[k]);
    const float expected = r < 0 ? 0.0f : pps.virtual_activations(p)[static_cast<std::size_t>(r)];
    EXPECT_EQ(act[k], expected) << "slot " << taxel_slots[k];
    module += r == 0;
  }
  EXPECT_GT(module, 1u);  // the module has more taxels than its centre, all at `centre`
}

}  // namespace
}  // namespace periskin
