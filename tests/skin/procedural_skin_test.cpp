#include "skin/procedural_skin.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <map>
#include <set>

#include "robot/icub_body.h"
#include "skin/position_file.h"
#include "skin/triangle_module.h"
#include "support/icub.h"
#include "support/test_support.h"

namespace periskin {
namespace {

using testing::icub;
const SkinModel& skin() { return testing::icub_skin(); }

const SkinPart& part(SkinPartId id) {
  const SkinPart* p = skin().find(id);
  if (!p) throw std::runtime_error("missing part");
  return *p;
}

Iso3 link_pose(const std::string& link, const JointVector& q) {
  return icub().link_poses(q)[static_cast<std::size_t>(*icub().link_index(link))];
}

// Positions with duplicates (closer than 0.5 mm) merged: the real V2 files repeat
// the same position for several taxels of a module.
std::vector<Vec3> distinct_positions(const SkinPart& p) {
  std::vector<Vec3> out;
  for (const Taxel& t : p.taxels) {
    const bool dup = std::any_of(out.begin(), out.end(),
                                 [&](const Vec3& q) { return (q - t.position).norm() < 5e-4; });
    if (!dup) out.push_back(t.position);
  }
  return out;
}

std::vector<double> nearest_neighbour_distances(const std::vector<Vec3>& pts) {
  std::vector<double> d;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    double best = 1e9;
    for (std::size_t j = 0; j < pts.size(); ++j)
      if (i != j) best = std::min(best, (pts[i] - pts[j]).norm());
    d.push_back(best);
  }
  return d;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

struct Box3 {
  Vec3 lo = Vec3::Constant(1e9), hi = Vec3::Constant(-1e9);
  void add(const Vec3& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
};

Box3 bounds(const SkinPart& p) {
  Box3 b;
  for (const Taxel& t : p.taxels) b.add(t.position);
  return b;
}

// Distance of a link-frame point to the surface of a cover, and the outward
// surface normal there.
double surface_distance(const BodyShape& s, const Vec3& p, Vec3& normal) {
  const Vec3 l = s.local.inverse() * p;
  const Mat3& r = s.local.linear();
  switch (s.kind) {
    case BodyShape::Kind::Cylinder: {
      const double half = 0.5 * s.size.z();
      const double slope = (s.size.y() - s.size.x()) / s.size.z();
      const double radius = s.size.x() + slope * (l.z() + half);
      const double rho = std::hypot(l.x(), l.y());
      normal = r * Vec3(l.x() / rho, l.y() / rho, -slope).normalized();
      if (std::abs(l.z()) > half) return 1e9;
      return std::abs(rho - radius) / std::sqrt(1 + slope * slope);
    }
    case BodyShape::Kind::Capsule: {
      const double half = 0.5 * s.size.z();
      const Vec3 axis_point(0, 0, std::clamp(l.z(), -half, half));
      normal = r * (l - axis_point).normalized();
      return std::abs((l - axis_point).norm() - s.size.x());
    }
    case BodyShape::Kind::Box: {
      const Vec3 half = 0.5 * s.size;
      const Vec3 out = l.cwiseAbs() - half;
      int face = 0;
      out.maxCoeff(&face);
      Vec3 n = Vec3::Zero();
      n[face] = l[face] > 0 ? 1 : -1;
      normal = r * n;
      return std::abs(out[face]);
    }
    default:
      normal = Vec3::Zero();
      return 1e9;
  }
}

std::vector<const BodyShape*> covers_on(const std::string& link) {
  std::vector<const BodyShape*> out;
  for (const BodyShape& s : icub().shapes())
    if (s.skin_cover && icub().links()[static_cast<std::size_t>(s.link)].name == link)
      out.push_back(&s);
  return out;
}

TEST(ProceduralSkin, HasTheSevenPartsWithTheirSlotsAndTaxelCounts) {
  ASSERT_EQ(skin().parts().size(), 7u);
  for (std::size_t i = 0; i < 7; ++i) EXPECT_EQ(skin().parts()[i].id, kAllSkinParts[i]);
  const std::map<SkinPartId, std::pair<int, std::size_t>> expected = {
      {SkinPartId::LeftHand, {192, 104}},     {SkinPartId::RightHand, {192, 104}},
      {SkinPartId::LeftForearm, {384, 240}},  {SkinPartId::RightForearm, {384, 240}},
      {SkinPartId::LeftUpperArm, {768, 350}}, {SkinPartId::RightUpperArm, {768, 350}},
      {SkinPartId::Torso, {768, 440}}};
  int total = 0;
  for (const SkinPart& p : skin().parts()) {
    EXPECT_EQ(p.num_slots, expected.at(p.id).first) << p.name;
    EXPECT_EQ(p.taxels.size(), expected.at(p.id).second) << p.name;
    EXPECT_EQ(p.name, skin_part_name(p.id));
    EXPECT_EQ(p.link, skin_part_link(p.id));
    EXPECT_EQ(p.source, "procedural");
    EXPECT_TRUE(icub().link_index(p.link).has_value()) << p.link;
    total += static_cast<int>(p.taxels.size());
    std::cout << "[ figures  ] " << p.name << ": " << p.taxels.size() << " taxels, "
              << p.virtual_taxels.size() << " virtual taxels\n";
  }
  EXPECT_EQ(skin().total_taxels(), total);
}

TEST(ProceduralSkin, TriangleModulesFollowTheIcubIndexing) {
  for (const SkinPartId id :
       {SkinPartId::LeftForearm, SkinPartId::RightUpperArm, SkinPartId::Torso}) {
    const SkinPart& p = part(id);
    std::map<int, int> per_triangle;
    for (const Taxel& t : p.taxels) {
      EXPECT_FALSE(is_thermal_pad_slot(t.slot)) << p.name << " slot " << t.slot;
      EXPECT_EQ(t.representative, triangle_centre_slot(SkinPart::triangle_of(t.slot)));
      ++per_triangle[SkinPart::triangle_of(t.slot)];
    }
    std::vector<int> centres;
    for (const auto& [tri, n] : per_triangle) {
      EXPECT_EQ(n, kTaxelsPerTriangle) << p.name << " triangle " << tri;
      centres.push_back(triangle_centre_slot(tri));
    }
    EXPECT_EQ(p.virtual_taxels, centres) << p.name;
    for (int s = 0; s < p.num_slots; ++s) {
      const bool present = p.taxel_at_slot(s) != nullptr;
      EXPECT_EQ(p.taxel2repr[static_cast<std::size_t>(s)],
                present ? triangle_centre_slot(s / 12) : -1);
    }
  }
}

TEST(ProceduralSkin, ForearmIsV2Like) {
  // The reference's V2 virtual taxels: 12k+3 of triangles 0-15 (bottom patch, slots
  // 0-191) and of 16, 17, 19, 22, 24, 25, 28, 29 (the top patch).
  std::vector<int> v2;
  for (int k = 0; k < 16; ++k) v2.push_back(12 * k + 3);
  for (int k : {16, 17, 19, 22, 24, 25, 28, 29}) v2.push_back(12 * k + 3);
  for (const SkinPartId id : {SkinPartId::LeftForearm, SkinPartId::RightForearm}) {
    const SkinPart& p = part(id);
    EXPECT_EQ(p.virtual_taxels, v2) << p.name;
    // The two patches face opposite sides of the forearm; at home the 16-module
    // patch faces down (the "bottom" patch).
    const Iso3 f = link_pose(p.link, icub().home());
    Vec3 bottom = Vec3::Zero(), top = Vec3::Zero();
    for (const Taxel& t : p.taxels) (t.slot < 192 ? bottom : top) += f.linear() * t.normal;
    EXPECT_LT(bottom.normalized().z(), -0.7) << p.name;
    EXPECT_GT(top.normalized().z(), 0.7) << p.name;
  }
}

TEST(ProceduralSkin, HandHasThePalmAndFiveFingertips) {
  const std::set<int> thermal = {107, 119, 131, 139};
  const std::map<SkinPartId, std::vector<int>> palm_virtual = {
      {SkinPartId::LeftHand, {99, 101, 109, 122, 134}},
      {SkinPartId::RightHand, {101, 103, 118, 124, 137}}};
  for (const auto& [id, palm_reps] : palm_virtual) {
    const SkinPart& p = part(id);
    std::vector<int> expected = {9, 21, 33, 45, 57};
    expected.insert(expected.end(), palm_reps.begin(), palm_reps.end());
    EXPECT_EQ(p.virtual_taxels, expected) << p.name;
    int palm = 0, tips = 0;
    const double normal_z = id == SkinPartId::LeftHand ? -1 : 1;  // as the real V2.1 files
    for (const Taxel& t : p.taxels) {
      if (t.slot < 60) {
        ++tips;
        EXPECT_EQ(t.representative, 12 * (t.slot / 12) + 9);
        continue;
      }
      ++palm;
      EXPECT_GE(t.slot, 96);
      EXPECT_LT(t.slot, 144);
      EXPECT_FALSE(thermal.count(t.slot)) << t.slot;
      EXPECT_NEAR(t.position.z(), 0.0, 1e-12);  // the palm is the plane z = 0 of frame 9
      EXPECT_NEAR(t.normal.z(), normal_z, 1e-12);
      // A region's taxels gather around their representative.
      const Taxel* rep = p.taxel_at_slot(t.representative);
      ASSERT_NE(rep, nullptr);
      EXPECT_LT((rep->position - t.position).norm(), 0.016) << p.name << " slot " << t.slot;
    }
    EXPECT_EQ(palm, 44);
    EXPECT_EQ(tips, 60);
  }
}

TEST(ProceduralSkin, TaxelsLieOnTheirCoversWithOutwardNormals) {
  for (const SkinPart& p : skin().parts()) {
    const auto covers = covers_on(p.link);
    ASSERT_FALSE(covers.empty()) << p.name;
    for (const Taxel& t : p.taxels) {
      double best = 1e9;
      Vec3 best_normal = Vec3::Zero();
      for (const BodyShape* c : covers) {
        Vec3 n;
        const double d = surface_distance(*c, t.position, n);
        if (d < best) best = d, best_normal = n;
      }
      EXPECT_LT(best, 5e-5) << p.name << " slot " << t.slot;
      EXPECT_GT(t.normal.dot(best_normal), 0.999) << p.name << " slot " << t.slot;
      EXPECT_NEAR(t.normal.norm(), 1.0, 1e-12);
    }
  }
}

TEST(ProceduralSkin, ModulesReadAsTrianglesAtTheTaxelPitch) {
  for (const SkinPartId id :
       {SkinPartId::LeftForearm, SkinPartId::LeftUpperArm, SkinPartId::Torso}) {
    const SkinPart& p = part(id);
    for (const int centre : p.virtual_taxels) {
      const int tri = centre / 12;
      Vec3 mean = Vec3::Zero();
      for (int s = 12 * tri; s < 12 * tri + 12; ++s)
        if (const Taxel* t = p.taxel_at_slot(s)) mean += t->position;
      mean /= kTaxelsPerTriangle;
      EXPECT_LT((p.taxel_at_slot(centre)->position - mean).norm(), 1e-3) << p.name << " " << tri;
      const Vec3 a = p.taxel_at_slot(12 * tri + 1)->position,
                 b = p.taxel_at_slot(12 * tri + 5)->position,
                 c = p.taxel_at_slot(12 * tri + 9)->position;
      for (const double side : {(a - b).norm(), (b - c).norm(), (c - a).norm()})
        EXPECT_NEAR(side, 3 * kTaxelPitch, 0.05 * 3 * kTaxelPitch) << p.name << " " << tri;
    }
    // Neighbours sit one pitch apart, within and across modules; none overlap.
    const auto nn = nearest_neighbour_distances(distinct_positions(p));
    EXPECT_EQ(nn.size(), p.taxels.size());
    for (double d : nn) {
      EXPECT_GT(d, 0.9 * kTaxelPitch) << p.name;
      EXPECT_LT(d, 1.1 * kTaxelPitch) << p.name;
    }
  }
}

TEST(ProceduralSkin, RightPartsMirrorTheLeftOnes) {
  const JointVector& q = icub().home();
  for (const auto& [l, r] : {std::pair{SkinPartId::LeftForearm, SkinPartId::RightForearm},
                             std::pair{SkinPartId::LeftUpperArm, SkinPartId::RightUpperArm},
                             std::pair{SkinPartId::LeftHand, SkinPartId::RightHand}}) {
    const SkinPart& lp = part(l);
    const SkinPart& rp = part(r);
    const Iso3 lf = link_pose(lp.link, q), rf = link_pose(rp.link, q);
    ASSERT_EQ(lp.taxels.size(), rp.taxels.size());
    // Same places on the two sides (slots may differ on the palms).
    std::vector<Vec3> right;
    for (const Taxel& t : rp.taxels) right.push_back(rf * t.position);
    for (const Taxel& t : lp.taxels) {
      const Vec3 m = mirror_sagittal(Vec3(lf * t.position));
      const double d = std::min_element(right.begin(), right.end(),
                                        [&](const Vec3& a, const Vec3& b) {
                                          return (a - m).norm() < (b - m).norm();
                                        })
                           ->
                           operator-(m)
                           .norm();
      EXPECT_LT(d, 1e-9) << lp.name << " slot " << t.slot;
      if (l != SkinPartId::LeftHand) {
        const Taxel* twin = rp.taxel_at_slot(t.slot);
        ASSERT_NE(twin, nullptr);
        EXPECT_LT((rf * twin->position - m).norm(), 1e-9);
      }
    }
  }
}

TEST(ProceduralSkin, IsDeterministic) {
  const SkinModel again = make_procedural_skin(icub());
  ASSERT_EQ(again.parts().size(), skin().parts().size());
  for (std::size_t i = 0; i < again.parts().size(); ++i) {
    const SkinPart& a = again.parts()[i];
    const SkinPart& b = skin().parts()[i];
    ASSERT_EQ(a.taxels.size(), b.taxels.size());
    for (std::size_t k = 0; k < a.taxels.size(); ++k) {
      EXPECT_EQ(a.taxels[k].slot, b.taxels[k].slot);
      EXPECT_EQ(a.taxels[k].position, b.taxels[k].position);
    }
  }
  const SkinPart one = make_procedural_part(icub(), SkinPartId::RightHand);
  EXPECT_EQ(one.taxels.size(), part(SkinPartId::RightHand).taxels.size());
}

// ---- against the real robot's calibration (../shared/data; skipped when absent)

// Radial direction from the forearm's axis (the frame's y axis: wrist to elbow).
Vec3 radial_from_forearm_axis(const Vec3& p) {
  return Vec3(p.x(), 0, p.z());
}

void compare_forearm(const SkinPart& mine, const SkinPart& real) {
  const Box3 a = bounds(mine), b = bounds(real);
  const Vec3 dlo = (a.lo - b.lo).cwiseAbs(), dhi = (a.hi - b.hi).cwiseAbs();
  std::cout << "[ figures  ] " << mine.name << " bbox procedural lo " << a.lo.transpose() << " hi "
            << a.hi.transpose() << " | real lo " << b.lo.transpose() << " hi " << b.hi.transpose()
            << " | |diff| lo " << dlo.transpose() << " hi " << dhi.transpose() << "\n";
  EXPECT_LT(dlo.maxCoeff(), 0.015) << mine.name;
  EXPECT_LT(dhi.maxCoeff(), 0.015) << mine.name;
  // Normals point away from the forearm axis, in both.
  for (const SkinPart* p : {&mine, &real}) {
    int outward = 0;
    for (const Taxel& t : p->taxels)
      outward += t.normal.dot(radial_from_forearm_axis(t.position)) > 0;
    EXPECT_EQ(outward, static_cast<int>(p->taxels.size())) << p->name << " from " << p->source;
  }
  const double m = median(nearest_neighbour_distances(distinct_positions(mine)));
  const double r = median(nearest_neighbour_distances(distinct_positions(real)));
  std::cout << "[ figures  ] " << mine.name << " nearest-neighbour median: procedural " << m * 1e3
            << " mm, real " << r * 1e3 << " mm, ratio " << m / r << "\n";
  EXPECT_NEAR(m / r, 1.0, 0.2);
}

TEST(ProceduralSkinVsReal, LeftForearmMatchesTheRealV2) {
  PERISKIN_REQUIRE_SHARED(path, "icub-skin-positions/left_forearm_V2.txt");
  compare_forearm(part(SkinPartId::LeftForearm), read_skin_position_file(path));
}

TEST(ProceduralSkinVsReal, RightForearmMatchesTheRealV2) {
  PERISKIN_REQUIRE_SHARED(path, "icub-skin-positions/right_forearm_V2.txt");
  compare_forearm(part(SkinPartId::RightForearm), read_skin_position_file(path));
}

// The other parts share the real files' frames: their taxel clouds overlap ours and
// both face away from the same body axis (`axis_point`, `axis` in the link frame;
// zero axis = the direction `axis_point` itself, for a flat patch).
void compare_frames(SkinPartId id, const std::string& file, double tolerance,
                    const Vec3& axis_point, const Vec3& axis) {
  const auto path = testing::shared_data("icub-skin-positions/" + file);
  if (path.empty())
    GTEST_SKIP() << "../shared/data/icub-skin-positions/" << file << " is absent: skipped";
  const SkinPart real = read_skin_position_file(path, id);
  const SkinPart& mine = part(id);
  const Box3 a = bounds(mine), b = bounds(real);
  const Vec3 centre_diff = 0.5 * (a.lo + a.hi) - 0.5 * (b.lo + b.hi);
  std::cout << "[ figures  ] " << mine.name << " vs " << file << ": bbox centre diff "
            << centre_diff.transpose() << " m, size procedural " << (a.hi - a.lo).transpose()
            << " real " << (b.hi - b.lo).transpose() << "\n";
  EXPECT_LT(centre_diff.cwiseAbs().maxCoeff(), tolerance) << file;
  for (const SkinPart* p : {&mine, &real}) {
    int outward = 0;
    for (const Taxel& t : p->taxels) {
      Vec3 away = t.position - axis_point;
      away -= away.dot(axis) * axis;
      if (axis.isZero()) away = axis_point;
      outward += t.normal.dot(away) > 0;
    }
    EXPECT_GT(outward, 0.95 * static_cast<double>(p->taxels.size()))
        << p->name << " from " << p->source;
  }
}

TEST(ProceduralSkinVsReal, TorsoSharesTheRealChestFrame) {
  // The chest frame's x points forward: the skin faces +x.
  compare_frames(SkinPartId::Torso, "torso.txt", 0.02, Vec3::UnitX(), Vec3::Zero());
}

TEST(ProceduralSkinVsReal, UpperArmSharesTheRealLinkFiveFrame) {
  // Frame 5: the upper arm's axis is parallel to y through (-0.015, 0, 0).
  compare_frames(SkinPartId::LeftUpperArm, "left_arm_mesh.txt", 0.02, Vec3(-0.015, 0, 0),
                 Vec3::UnitY());
}

TEST(ProceduralSkinVsReal, PalmsShareTheRealHandFrame) {
  for (const auto& [id, file] : {std::pair{SkinPartId::LeftHand, "left_hand_V2_1.txt"},
                                 std::pair{SkinPartId::RightHand, "right_hand_V2_1.txt"}}) {
    const auto path = testing::shared_data(std::string("icub-skin-positions/") + file);
    if (path.empty()) GTEST_SKIP() << file << " is absent: skipped";
    const SkinPart real = read_skin_position_file(path);
    SkinPart palm = part(id);
    std::erase_if(palm.taxels, [](const Taxel& t) { return t.slot < 96; });
    const Box3 a = bounds(palm), b = bounds(real);
    std::cout << "[ figures  ] " << palm.name << " palm bbox |diff| lo "
              << (a.lo - b.lo).cwiseAbs().transpose() << " hi "
              << (a.hi - b.hi).cwiseAbs().transpose() << "\n";
    EXPECT_LT((a.lo - b.lo).cwiseAbs().maxCoeff(), 0.008) << file;
    EXPECT_LT((a.hi - b.hi).cwiseAbs().maxCoeff(), 0.008) << file;
    for (const Taxel& t : real.taxels) EXPECT_GT(t.normal.dot(palm.taxels[0].normal), 0.99);
  }
}

}  // namespace
}  // namespace periskin
