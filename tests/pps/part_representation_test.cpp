#include "pps/part_representation.h"

#include <gtest/gtest.h>

namespace periskin {
namespace {

TEST(PartRepresentation, FromMappingTakesTheDistinctIds) {
  const PartRepresentation part =
      PartRepresentation::from_mapping("l_forearm", PpsParams{}, {15, 15, 3, -1, 3, -2, 27});
  EXPECT_EQ(part.name(), "l_forearm");
  EXPECT_EQ(part.slot_count(), 7);
  EXPECT_EQ(part.ids(), (std::vector<int>{3, 15, 27}));
  EXPECT_EQ(part.size(), 3);
  EXPECT_EQ(part.index_of(15), 1);
  EXPECT_EQ(part.index_of(4), -1);
  EXPECT_EQ(part.index_of(-1), -1);
  EXPECT_EQ(part.index_of(100000), -1);
  EXPECT_EQ(part.representation_of_slot(0), 1);
  EXPECT_EQ(part.representation_of_slot(3), -1);
  EXPECT_EQ(part.representation_of_slot(7), -1);
}

TEST(PartRepresentation, RejectsBadIds) {
  EXPECT_THROW(PartRepresentation("p", PpsParams{}, {}, {3, 3}), Error);
  EXPECT_THROW(PartRepresentation("p", PpsParams{}, {}, {-1}), Error);
  EXPECT_THROW(PartRepresentation("p", PpsParams{}, {}, {1 << 21}), Error);
  EXPECT_THROW(PartRepresentation("", PpsParams{}, {}, {1}), Error);
  PpsParams bad;
  bad.sigma_bins = -1;
  EXPECT_THROW(PartRepresentation("p", bad, {}, {1}), Error);
}

TEST(PartRepresentation, ByIdAndTouchedIds) {
  PartRepresentation part("r_hand", PpsParams{}, {101, 101, 103, -1, 103, 999}, {101, 103});
  part.by_id(103).add_sample(0.05, 0.0, true);
  EXPECT_EQ(part.representation(1).total_samples(), 1u);
  EXPECT_THROW(part.by_id(999), Error);  // in the mapping, but without a representation
  const int slots[] = {0, 1, 4, 3, 5, 77};
  EXPECT_EQ(part.touched_virtual_ids(slots), (std::vector<int>{101, 103}));
  // What the 2015 code's getRepresentativeTaxels gave: every mapped id, 999 included.
  EXPECT_EQ(part.touched_module_ids(slots), (std::vector<int>{101, 103, 999}));
  const int only_unmapped[] = {3, 77, -4};
  EXPECT_TRUE(part.touched_module_ids(only_unmapped).empty());
  EXPECT_TRUE(part.maps_to(999));
  EXPECT_FALSE(part.maps_to(102));
  EXPECT_FALSE(part.maps_to(-1));
  EXPECT_EQ(part.total_samples(), 1u);
  part.clear_counts();
  EXPECT_EQ(part.total_samples(), 0u);
}

TEST(PartRepresentation, SpreadToSlotsCopiesEachModulesActivation) {
  const PartRepresentation part("r_hand", PpsParams{}, {101, -1, 103, 101, 5}, {101, 103});
  const float per_rep[] = {0.25f, 0.75f};
  std::vector<float> slots(5, -1.0f);
  part.spread_to_slots(per_rep, slots);
  EXPECT_EQ(slots, (std::vector<float>{0.25f, 0.0f, 0.75f, 0.25f, 0.0f}));
}

TEST(BodyRepresentation, AddReplacesByName) {
  BodyRepresentation body;
  body.add(PartRepresentation("l_hand", PpsParams{}, {}, {1}));
  body.add(PartRepresentation("torso", PpsParams{}, {}, {3, 15}));
  ASSERT_NE(body.find("torso"), nullptr);
  EXPECT_EQ(body.find("torso")->size(), 2);
  body.add(PartRepresentation("torso", PpsParams{}, {}, {3}));
  EXPECT_EQ(body.parts().size(), 2u);
  EXPECT_EQ(body.find("torso")->size(), 1);
  EXPECT_EQ(body.find("r_hand"), nullptr);
  body.find("l_hand")->representation(0).add_sample(0.0, 0.0, false);
  EXPECT_EQ(body.total_samples(), 1u);
}

}  // namespace
}  // namespace periskin
