#include "skin/triangle_module.h"

#include <gtest/gtest.h>

#include <set>

namespace periskin {
namespace {

Vec2 site(const std::array<ModuleTaxel, kTaxelsPerTriangle>& m, int slot) {
  for (const ModuleTaxel& t : m)
    if (t.slot == slot) return t.offset;
  ADD_FAILURE() << "no slot " << slot;
  return Vec2::Zero();
}

TEST(TriangleModule, TenTaxelsWithoutTheThermalPads) {
  const auto m = triangle_module_layout(0.3);
  std::set<int> slots;
  for (const ModuleTaxel& t : m) slots.insert(t.slot);
  EXPECT_EQ(slots, (std::set<int>{0, 1, 2, 3, 4, 5, 7, 8, 9, 11}));
  for (int s = 0; s < 48; ++s) EXPECT_EQ(is_thermal_pad_slot(s), s % 12 == 6 || s % 12 == 10);
  EXPECT_EQ(triangle_centre_slot(4), 51);
}

TEST(TriangleModule, CentreAtTheCentroidCornersTowardTheVertices) {
  const double a = 0.7;
  const auto m = triangle_module_layout(a);
  EXPECT_LT(site(m, 3).norm(), 1e-15);
  Vec2 mean = Vec2::Zero();
  for (const ModuleTaxel& t : m) mean += t.offset;
  EXPECT_LT((mean / kTaxelsPerTriangle).norm(), 1e-12);
  const Vec2 c1 = site(m, 1), c5 = site(m, 5), c9 = site(m, 9);
  EXPECT_NEAR(std::atan2(c1.y(), c1.x()), a, 1e-12);
  for (const Vec2& c : {c1, c5, c9}) EXPECT_NEAR(c.norm(), std::sqrt(3.0) * kTaxelPitch, 1e-12);
  EXPECT_NEAR((c1 - c5).norm(), 3 * kTaxelPitch, 1e-12);
  EXPECT_NEAR((c5 - c9).norm(), 3 * kTaxelPitch, 1e-12);
}

TEST(TriangleModule, TaxelsFormALatticeOfOnePitch) {
  const auto m = triangle_module_layout(-1.1, 0.005);
  for (const ModuleTaxel& a : m) {
    double nearest = 1;
    for (const ModuleTaxel& b : m)
      if (a.slot != b.slot) nearest = std::min(nearest, (a.offset - b.offset).norm());
    EXPECT_NEAR(nearest, 0.005, 1e-12) << a.slot;
  }
}

TEST(TriangleModule, SlotsGoCounterClockwiseFromCornerOne) {
  // 1, 2, 4, 5, 7, 8, 9, 11, 0 counter-clockwise (angles increase), as on the real V2.
  const auto m = triangle_module_layout(2.0);
  const int order[9] = {1, 2, 4, 5, 7, 8, 9, 11, 0};
  double last = -1;
  for (int s : order) {
    const Vec2 p = site(m, s);
    double rel = std::atan2(p.y(), p.x()) - 2.0;
    while (rel < -1e-9) rel += 2 * kPi;
    EXPECT_GT(rel, last) << s;
    last = rel;
  }
}

TEST(TriangleModuleTiling, NeighboursShareEdgesAndNeverOverlap) {
  const auto placed = tile_module_strips({{0, 4}, {1, 3}, {0, 4}});
  ASSERT_EQ(placed.size(), 11u);
  // All module vertices: every pair of modules that touches shares two of them.
  std::vector<std::array<Vec2, 3>> verts;
  const double circum = kTriangleSide / std::sqrt(3.0);
  for (const ModulePlacement& p : placed) {
    std::array<Vec2, 3> v;
    for (int k = 0; k < 3; ++k) {
      const double a = p.corner_angle + k * 2 * kPi / 3;
      v[static_cast<std::size_t>(k)] = p.centroid + circum * Vec2(std::cos(a), std::sin(a));
    }
    verts.push_back(v);
  }
  int shared_edges = 0;
  for (std::size_t i = 0; i < verts.size(); ++i)
    for (std::size_t j = i + 1; j < verts.size(); ++j) {
      int common = 0;
      for (const Vec2& a : verts[i])
        for (const Vec2& b : verts[j]) common += (a - b).norm() < 1e-12;
      EXPECT_LE(common, 2);
      shared_edges += common == 2;
      // Centroids of distinct modules are at least the inradius * 2 apart.
      EXPECT_GT((placed[i].centroid - placed[j].centroid).norm(),
                kTriangleSide / std::sqrt(3.0) - 1e-12);
    }
  // Inside the strips 3 + 2 + 3 edges. Across strips 0|1 the modules pointing at each
  // other are rows 1 and 3 of both; across 1|2 row 2 of both: 3 more.
  EXPECT_EQ(shared_edges, 11);
  // Taxels of different modules never come closer than ~one pitch.
  std::vector<Vec2> taxels;
  for (const ModulePlacement& p : placed)
    for (const ModuleTaxel& t : triangle_module_layout(p.corner_angle))
      taxels.push_back(p.centroid + t.offset);
  for (std::size_t i = 0; i < taxels.size(); ++i)
    for (std::size_t j = i + 1; j < taxels.size(); ++j)
      EXPECT_GT((taxels[i] - taxels[j]).norm(), 0.95 * kTaxelPitch);
}

TEST(TriangleModuleTiling, StripsAndRowsArePlacedAsDocumented) {
  const auto placed = tile_module_strips({{0, 2}, {2, 1}});
  ASSERT_EQ(placed.size(), 3u);
  const double w = kTriangleSide * std::sqrt(3.0) / 2;
  EXPECT_EQ(placed[0].strip, 0);
  EXPECT_EQ(placed[2].strip, 1);
  EXPECT_EQ(placed[2].row, 2);
  EXPECT_NEAR(placed[1].centroid.y(), kTriangleSide / 2, 1e-15);
  // Strip 0 centred at -w/2; its row-0 module points to +u, its centroid w/6 back.
  EXPECT_NEAR(placed[0].centroid.x(), -w / 2 - w / 6, 1e-15);
  EXPECT_EQ(placed[0].corner_angle, 0.0);
  EXPECT_NEAR(placed[1].corner_angle, kPi, 1e-15);
  EXPECT_NEAR(placed[2].corner_angle, kPi, 1e-15);  // strip 1, row 2: odd
}

}  // namespace
}  // namespace periskin
