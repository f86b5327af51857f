#include "skin/skin_model.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace periskin {
namespace {

SkinPart small_part() {
  SkinPart p;
  p.id = SkinPartId::LeftForearm;
  p.name = "l_forearm";
  p.link = "l_forearm";
  p.num_slots = 24;
  p.taxels = {{15, Vec3(0, 0.01, 0), Vec3::UnitZ(), 15},
              {3, Vec3(0, 0.02, 0), Vec3::UnitZ(), 3},
              {4, Vec3(0, 0.03, 0), Vec3::UnitZ(), 3}};
  return p;
}

TEST(SkinPartId, NamesRoundTrip) {
  for (const SkinPartId id : kAllSkinParts) {
    EXPECT_EQ(skin_part_from_name(skin_part_name(id)), id);
    EXPECT_FALSE(skin_part_link(id).empty());
  }
  EXPECT_EQ(skin_part_name(SkinPartId::RightUpperArm), "r_upper_arm");
  EXPECT_EQ(skin_part_from_name("chest"), SkinPartId::Torso);  // the real torso file's name
  EXPECT_FALSE(skin_part_from_name("l_leg").has_value());
  EXPECT_EQ(skin_part_link(SkinPartId::Torso), "chest");
  EXPECT_EQ(skin_part_link(SkinPartId::LeftHand), "l_hand");
  // The skinManager enum values.
  EXPECT_EQ(static_cast<int>(SkinPartId::LeftHand), 1);
  EXPECT_EQ(static_cast<int>(SkinPartId::Torso), 7);
}

TEST(SkinPartId, SlotCountsFollowThePorts) {
  EXPECT_EQ(skin_part_slots(SkinPartId::LeftHand), 192);
  EXPECT_EQ(skin_part_slots(SkinPartId::RightForearm), 384);
  EXPECT_EQ(skin_part_slots(SkinPartId::LeftUpperArm), 768);
  EXPECT_EQ(skin_part_slots(SkinPartId::Torso), 768);
}

TEST(SkinPart, ReindexSortsAndMapsSlots) {
  SkinPart p = small_part();
  p.reindex();
  ASSERT_EQ(p.slot_to_taxel.size(), 24u);
  EXPECT_EQ(p.taxels[0].slot, 3);
  EXPECT_EQ(p.taxels[2].slot, 15);
  ASSERT_NE(p.taxel_at_slot(4), nullptr);
  EXPECT_EQ(p.taxel_at_slot(4)->position.y(), 0.03);
  EXPECT_EQ(p.taxel_at_slot(5), nullptr);
  EXPECT_EQ(p.taxel_at_slot(-1), nullptr);
  EXPECT_EQ(p.taxel_at_slot(24), nullptr);
  // taxel2repr was empty: filled from the taxels' representatives.
  ASSERT_EQ(p.taxel2repr.size(), 24u);
  EXPECT_EQ(p.taxel2repr[4], 3);
  EXPECT_EQ(p.taxel2repr[0], -1);
  EXPECT_EQ(p.virtual_taxels, (std::vector<int>{3, 15}));
  EXPECT_EQ(SkinPart::triangle_of(15), 1);
}

TEST(SkinPart, RepresentativesMustBeTaxels) {
  SkinPart p = small_part();
  p.taxel2repr.assign(24, -1);
  p.taxel2repr[3] = 9;  // slot 9 carries no taxel
  p.taxel2repr[4] = 3;
  p.reindex();
  EXPECT_EQ(p.taxel_at_slot(3)->representative, -1);
  EXPECT_EQ(p.taxel_at_slot(4)->representative, 3);
  EXPECT_EQ(p.taxel_at_slot(15)->representative, -1);
  EXPECT_EQ(p.virtual_taxels, (std::vector<int>{3}));
}

TEST(SkinPart, ReindexRejectsBadSlots) {
  SkinPart p = small_part();
  p.taxels.push_back({24, Vec3::Zero(), Vec3::UnitZ(), -1});
  EXPECT_THROW(p.reindex(), Error);
  p = small_part();
  p.taxels.push_back({3, Vec3::Zero(), Vec3::UnitZ(), -1});
  EXPECT_THROW(p.reindex(), Error);
  p = small_part();
  p.taxel2repr.assign(10, -1);
  EXPECT_THROW(p.reindex(), Error);
}

TEST(SkinModel, ReplaceSwapsOrAddsAPart) {
  SkinModel m;
  SkinPart a = small_part();
  a.reindex();
  m.replace(a);
  EXPECT_EQ(m.parts().size(), 1u);
  EXPECT_EQ(m.total_taxels(), 3);
  SkinPart b = small_part();
  b.taxels.pop_back();
  b.source = "calibration.txt";
  b.reindex();
  m.replace(b);
  ASSERT_EQ(m.parts().size(), 1u);
  EXPECT_EQ(m.find(SkinPartId::LeftForearm)->source, "calibration.txt");
  EXPECT_EQ(m.total_taxels(), 2);
  SkinPart c = small_part();
  c.id = SkinPartId::RightForearm;
  c.reindex();
  m.replace(c);
  EXPECT_EQ(m.parts().size(), 2u);
  EXPECT_EQ(m.total_taxels(), 5);
  EXPECT_EQ(m.find(SkinPartId::Torso), nullptr);
  const SkinModel& cm = m;
  EXPECT_NE(cm.find(SkinPartId::RightForearm), nullptr);
}

}  // namespace
}  // namespace periskin
