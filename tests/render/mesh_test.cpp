#include "render/mesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <tuple>

namespace periskin {
namespace {

using Key = std::tuple<long, long, long>;
Key weld(const Vec3f& p) {
  return {std::lround(p.x() * 1e5), std::lround(p.y() * 1e5), std::lround(p.z() * 1e5)};
}

// Every edge (between welded positions) is used exactly once in each
// direction: the surface is closed and consistently wound.
void expect_closed(const MeshData& m, const char* what) {
  std::map<std::pair<Key, Key>, int> directed;
  for (std::size_t t = 0; t < m.indices.size(); t += 3)
    for (int e = 0; e < 3; ++e) {
      const Key a = weld(m.positions[m.indices[t + e]]);
      const Key b = weld(m.positions[m.indices[t + (e + 1) % 3]]);
      ++directed[{a, b}];
    }
  int bad = 0;
  for (const auto& [edge, count] : directed) {
    const auto back = directed.find({edge.second, edge.first});
    if (count != 1 || back == directed.end() || back->second != 1) ++bad;
  }
  EXPECT_EQ(bad, 0) << what << ": edges not shared by exactly two opposite triangles";
}

// A convex mesh centred on `centre`: faces wound counter-clockwise seen from
// outside, normals unit and outward.
void expect_outward(const MeshData& m, const Vec3f& centre, const char* what) {
  ASSERT_EQ(m.positions.size(), m.normals.size()) << what;
  ASSERT_EQ(m.indices.size() % 3, 0u) << what;
  ASSERT_GT(m.triangle_count(), 0u) << what;
  int inward_faces = 0, inward_normals = 0;
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    const Vec3f& a = m.positions[m.indices[t]];
    const Vec3f& b = m.positions[m.indices[t + 1]];
    const Vec3f& c = m.positions[m.indices[t + 2]];
    const Vec3f face = (b - a).cross(c - a);
    if (face.dot((a + b + c) / 3 - centre) <= 0) ++inward_faces;
  }
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    EXPECT_NEAR(m.normals[i].norm(), 1.0f, 1e-5f) << what;
    if (m.normals[i].dot(m.positions[i] - centre) < -1e-6f) ++inward_normals;
  }
  EXPECT_EQ(inward_faces, 0) << what;
  EXPECT_EQ(inward_normals, 0) << what;
}

TEST(Mesh, BoxIsTheUnitCube) {
  const MeshData m = make_box_mesh();
  EXPECT_EQ(m.triangle_count(), 12u);
  for (const Vec3f& p : m.positions) EXPECT_FLOAT_EQ(p.cwiseAbs().maxCoeff(), 0.5f);
  expect_closed(m, "box");
  expect_outward(m, Vec3f::Zero(), "box");
}

TEST(Mesh, SphereVerticesLieOnTheUnitSphereWithRadialNormals) {
  const MeshData m = make_sphere_mesh(24, 12);
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    EXPECT_NEAR(m.positions[i].norm(), 1.0f, 1e-5f);
    EXPECT_GT(m.normals[i].dot(m.positions[i]), 0.9999f);
  }
  expect_closed(m, "sphere");
  expect_outward(m, Vec3f::Zero(), "sphere");
}

TEST(Mesh, TaperedCylinderHasItsRadiiAtEachEnd) {
  const double rb = 0.042, rt = 0.033, len = 0.14;
  const MeshData m = make_tapered_cylinder_mesh(rb, rt, len, 32);
  for (const Vec3f& p : m.positions) {
    const double r = std::hypot(p.x(), p.y());
    EXPECT_NEAR(std::abs(p.z()), len / 2, 1e-6);
    EXPECT_LE(r, (p.z() < 0 ? rb : rt) + 1e-6);
  }
  expect_closed(m, "tapered cylinder");
  expect_outward(m, Vec3f::Zero(), "tapered cylinder");
  // The wall's normals lean towards the narrow end.
  bool found_wall = false;
  for (std::size_t i = 0; i < m.positions.size(); ++i)
    if (std::abs(m.normals[i].z()) < 0.9f) {
      found_wall = true;
      EXPECT_NEAR(m.normals[i].z(), (rb - rt) / std::hypot(len, rb - rt), 1e-5);
    }
  EXPECT_TRUE(found_wall);
}

TEST(Mesh, ConeIsACylinderWithAZeroRadius) {
  const MeshData m = make_tapered_cylinder_mesh(1, 0, 1, 16);
  expect_closed(m, "cone");
  expect_outward(m, Vec3f(0, 0, -0.25f), "cone");
}

TEST(Mesh, CapsuleIsACylinderWithHemisphericalEnds) {
  const double r = 0.03, len = 0.1;
  const MeshData m = make_capsule_mesh(r, len, 24, 6);
  for (const Vec3f& p : m.positions) {
    const double z = std::max(0.0, std::abs(double(p.z())) - len / 2);
    EXPECT_NEAR(std::hypot(std::hypot(p.x(), p.y()), z), r, 1e-6);
  }
  float top = -1;
  for (const Vec3f& p : m.positions) top = std::max(top, p.z());
  EXPECT_NEAR(top, len / 2 + r, 1e-6);
  expect_closed(m, "capsule");
  expect_outward(m, Vec3f::Zero(), "capsule");
}

TEST(Mesh, DiscAndRingFacePlusZ) {
  for (const MeshData& m : {make_disc_mesh(12), make_ring_mesh(1.2, 1.6, 12)}) {
    ASSERT_GT(m.triangle_count(), 0u);
    for (std::size_t t = 0; t < m.indices.size(); t += 3) {
      const Vec3f& a = m.positions[m.indices[t]];
      const Vec3f face =
          (m.positions[m.indices[t + 1]] - a).cross(m.positions[m.indices[t + 2]] - a);
      EXPECT_GT(face.z(), 0);
    }
    for (const Vec3f& n : m.normals) EXPECT_EQ(n, Vec3f::UnitZ());
  }
  for (const Vec3f& p : make_disc_mesh(12).positions) EXPECT_LE(p.norm(), 1.0f + 1e-6f);
  for (const Vec3f& p : make_ring_mesh(1.2, 1.6, 12).positions) {
    EXPECT_GE(p.norm(), 1.2f - 1e-5f);
    EXPECT_LE(p.norm(), 1.6f + 1e-5f);
  }
}

TEST(Mesh, ConeTemplateHasAWallAndAFarCap) {
  const MeshData m = make_cone_template_mesh(16, 3);
  int wall = 0, cap = 0;
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    if (m.normals[i].z() > 0.5f) {
      ++cap;
      EXPECT_FLOAT_EQ(m.positions[i].z(), 1.0f);
      EXPECT_LE(m.positions[i].head<2>().norm(), 1.0f + 1e-6f);
    } else {
      ++wall;
      EXPECT_NEAR(m.positions[i].head<2>().norm(), 1.0f, 1e-6f);
      EXPECT_TRUE(m.positions[i].z() == 0.0f || m.positions[i].z() == 1.0f);
    }
  }
  EXPECT_GT(wall, 0);
  EXPECT_GT(cap, 0);
  // Wall faces point away from the axis; cap faces along +z.
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    const Vec3f& a = m.positions[m.indices[t]];
    const Vec3f& b = m.positions[m.indices[t + 1]];
    const Vec3f& c = m.positions[m.indices[t + 2]];
    const Vec3f face = (b - a).cross(c - a);
    const Vec3f mid = (a + b + c) / 3;
    if (m.normals[m.indices[t]].z() > 0.5f)
      EXPECT_GT(face.z(), 0);
    else
      EXPECT_GT(face.dot(Vec3f(mid.x(), mid.y(), 0)), 0);
  }
}

}  // namespace
}  // namespace periskin
