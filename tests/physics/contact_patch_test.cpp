#include "physics/contact_patch.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace periskin {
namespace {

// A flat patch of skin: a 9 x 9 grid of taxels at 5 mm pitch on z = 0 facing +z (slots
// 0..80), and a row of 9 taxels on the far side (z = -1 cm, facing -z, slots 100..108).
SkinPart flat_part() {
  SkinPart part;
  part.id = SkinPartId::LeftForearm;
  part.name = "l_forearm";
  part.link = "l_forearm";
  part.num_slots = 192;
  for (int i = 0; i < 9; ++i)
    for (int j = 0; j < 9; ++j) {
      Taxel t;
      t.slot = 9 * i + j;
      t.position = Vec3(0.005 * (i - 4), 0.005 * (j - 4), 0);
      t.normal = Vec3::UnitZ();
      part.taxels.push_back(t);
    }
  for (int j = 0; j < 9; ++j) {
    Taxel t;
    t.slot = 100 + j;
    t.position = Vec3(0, 0.005 * (j - 4), -0.01);
    t.normal = -Vec3::UnitZ();
    part.taxels.push_back(t);
  }
  part.reindex();
  return part;
}

TEST(ContactPatch, RadiusFollowsHertzWithinItsClamps) {
  const PhysicsParams p;
  // A tiny or flat-free object: the minimum.
  EXPECT_DOUBLE_EQ(contact_patch_radius(p, 0.001, 0), p.min_patch_radius);
  // A 3 cm ball: sqrt(2 R d) with d the skin compliance.
  const double expected = std::sqrt(2 * 0.03 * p.skin_compliance);
  ASSERT_GT(expected, p.min_patch_radius);
  EXPECT_NEAR(contact_patch_radius(p, 0.03, 0), expected, 1e-12);
  // Deeper pressing widens it; a negative penetration counts as none.
  EXPECT_GT(contact_patch_radius(p, 0.03, 0.002), expected);
  EXPECT_DOUBLE_EQ(contact_patch_radius(p, 0.03, -0.01), contact_patch_radius(p, 0.03, 0));
  // A huge object: the maximum.
  EXPECT_DOUBLE_EQ(contact_patch_radius(p, 10.0, 0.01), p.max_patch_radius);
}

TEST(ContactPatch, CentrePressureScalesWithForceAndSaturates) {
  PhysicsParams p;
  p.full_scale_force = 4.0;
  EXPECT_DOUBLE_EQ(patch_centre_pressure(p, 0), 0);
  EXPECT_DOUBLE_EQ(patch_centre_pressure(p, 4.0), 255);
  EXPECT_DOUBLE_EQ(patch_centre_pressure(p, 2.0), 127.5);
  EXPECT_DOUBLE_EQ(patch_centre_pressure(p, 400.0), 255);
  EXPECT_DOUBLE_EQ(patch_centre_pressure(p, -1.0), 0);
}

TEST(ContactPatch, TaxelPressureFallsOffAcrossThePatch) {
  const double a = 0.01;
  EXPECT_DOUBLE_EQ(taxel_pressure(200, 0, a), 200);
  double last = 256;
  for (double r = 0; r <= a; r += a / 20) {
    const double v = taxel_pressure(200, r, a);
    EXPECT_LE(v, last);
    EXPECT_GE(v, 1) << "a touched taxel always reads";
    EXPECT_EQ(v, std::round(v));
    last = v;
  }
  EXPECT_EQ(taxel_pressure(200, a * 1.01, a), 0);
  EXPECT_EQ(taxel_pressure(0.2, 0, a), 1) << "the lightest touch still reads 1";
  EXPECT_EQ(taxel_pressure(200, 0, 0), 0);
  EXPECT_EQ(taxel_pressure(200, std::nan(""), a), 0);
}

TEST(ContactPatch, PressesTheFacingTaxelsWithinThePatch) {
  const SkinPart part = flat_part();
  const PartTaxels taxels(part);
  EXPECT_EQ(taxels.size(), part.taxels.size());
  EXPECT_EQ(taxels.num_slots(), 192);
  EXPECT_EQ(taxels.id(), SkinPartId::LeftForearm);

  const PatchPoint touch{Vec3(0.001, 0, 0), Vec3::UnitZ()};
  const double radius = 0.0101;
  std::vector<TaxelPress> out;
  taxels.press(std::span(&touch, 1), radius, 100, out);

  std::vector<int> expected;
  for (const Taxel& t : part.taxels)
    if (t.normal.dot(touch.normal) > 0 && (t.position - touch.position).norm() <= radius)
      expected.push_back(t.slot);
  ASSERT_GE(expected.size(), 3u);
  ASSERT_EQ(out.size(), expected.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    EXPECT_EQ(out[i].slot, expected[i]);
    const Taxel* t = part.taxel_at_slot(out[i].slot);
    EXPECT_EQ(out[i].pressure, taxel_pressure(100, (t->position - touch.position).norm(), radius));
    EXPECT_LT(out[i].slot, 100) << "the far side is not pressed through the body";
  }
}

TEST(ContactPatch, SeveralPointsGiveEachSlotOnceWithItsHighestValue) {
  const PartTaxels taxels(flat_part());
  const PatchPoint points[] = {{Vec3(-0.005, 0, 0), Vec3::UnitZ()},
                               {Vec3(0.005, 0, 0), Vec3::UnitZ()}};
  std::vector<TaxelPress> both, left, right;
  taxels.press(points, 0.008, 200, both);
  taxels.press(std::span(points, 1), 0.008, 200, left);
  taxels.press(std::span(points + 1, 1), 0.008, 200, right);
  EXPECT_TRUE(
      std::is_sorted(both.begin(), both.end(),
                     [](const TaxelPress& a, const TaxelPress& b) { return a.slot < b.slot; }));
  for (std::size_t i = 1; i < both.size(); ++i) EXPECT_NE(both[i].slot, both[i - 1].slot);
  for (const TaxelPress& b : both) {
    double best = 0;
    for (const auto* list : {&left, &right})
      for (const TaxelPress& t : *list)
        if (t.slot == b.slot) best = std::max(best, t.pressure);
    EXPECT_EQ(b.pressure, best) << b.slot;
  }
  EXPECT_GT(both.size(), left.size());
}

TEST(ContactPatch, AFarTouchPressesNothingAndKeepsWhatWasThere) {
  const PartTaxels taxels(flat_part());
  std::vector<TaxelPress> out = {{7, 42}};
  const PatchPoint far{Vec3(0.5, 0, 0), Vec3::UnitZ()};
  taxels.press(std::span(&far, 1), 0.01, 200, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].slot, 7);
  // A back-facing touch on the front face presses nothing either.
  const PatchPoint back{Vec3::Zero(), -Vec3::UnitZ()};
  std::vector<TaxelPress> none;
  taxels.press(std::span(&back, 1), 0.004, 200, none);
  for (const TaxelPress& t : none) EXPECT_GE(t.slot, 100);
}

}  // namespace
}  // namespace periskin
