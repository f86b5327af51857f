// Every closed primitive but the box is a surface of revolution about z,
// generated from a profile (r, z, normal) by `lathe`. Triangles get their
// winding from the vertex normals, so no generator has to get it right by hand.
#include "render/mesh.h"

#include <algorithm>
#include <cmath>

namespace periskin {

namespace {

struct ProfilePoint {
  double r, z;    // radius and height
  double nr, nz;  // outward normal in the (r, z) half-plane
};

// Appends triangle (a, b, c) wound counter-clockwise around its vertex
// normals; drops degenerate ones (pole rings, zero-length bands).
void add_triangle(MeshData& m, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  const Vec3f& pa = m.positions[a];
  const Vec3f face = (m.positions[b] - pa).cross(m.positions[c] - pa);
  if (face.squaredNorm() < 1e-18f) return;
  const Vec3f reference = m.normals[a] + m.normals[b] + m.normals[c];
  if (face.dot(reference) < 0) std::swap(b, c);
  m.indices.insert(m.indices.end(), {a, b, c});
}

std::uint32_t add_vertex(MeshData& m, const Vec3f& p, const Vec3f& n) {
  m.positions.push_back(p);
  m.normals.push_back(n.normalized());
  return static_cast<std::uint32_t>(m.positions.size() - 1);
}

MeshData lathe(const std::vector<ProfilePoint>& profile, int slices) {
  slices = std::max(slices, 3);
  MeshData m;
  const int ring = slices + 1;  // the seam is duplicated so every ring is a plain strip
  for (const ProfilePoint& p : profile) {
    for (int j = 0; j <= slices; ++j) {
      const double a = 2 * kPi * (j % slices) / slices;
      const double c = std::cos(a), s = std::sin(a);
      add_vertex(m, Vec3f(float(p.r * c), float(p.r * s), float(p.z)),
                 Vec3f(float(p.nr * c), float(p.nr * s), float(p.nz)));
    }
  }
  for (std::size_t i = 0; i + 1 < profile.size(); ++i) {
    for (int j = 0; j < slices; ++j) {
      const auto a = static_cast<std::uint32_t>(i * ring + j);
      const auto b = a + 1, c = a + ring, d = a + ring + 1;
      add_triangle(m, a, c, b);
      add_triangle(m, b, c, d);
    }
  }
  return m;
}

}  // namespace

MeshData make_box_mesh() {
  MeshData m;
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign = -1; sign <= 1; sign += 2) {
      Vec3f n = Vec3f::Zero();
      n[axis] = float(sign);
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      std::uint32_t corner[4];
      for (int k = 0; k < 4; ++k) {
        Vec3f p = n * 0.5f;
        p[u] = (k == 1 || k == 2) ? 0.5f : -0.5f;
        p[v] = (k >= 2) ? 0.5f : -0.5f;
        corner[k] = add_vertex(m, p, n);
      }
      add_triangle(m, corner[0], corner[1], corner[2]);
      add_triangle(m, corner[0], corner[2], corner[3]);
    }
  }
  return m;
}

MeshData make_sphere_mesh(int slices, int stacks) {
  stacks = std::max(stacks, 2);
  std::vector<ProfilePoint> profile;
  for (int k = 0; k <= stacks; ++k) {
    const double t = kPi * k / stacks;
    profile.push_back({std::sin(t), std::cos(t), std::sin(t), std::cos(t)});
  }
  return lathe(profile, slices);
}

MeshData make_tapered_cylinder_mesh(double r_bottom, double r_top, double length, int slices) {
  const double h = length / 2;
  // Side normal of a frustum: perpendicular to the slanted wall.
  const double slope = length > 0 ? (r_bottom - r_top) / length : 0;
  const double len = std::sqrt(1 + slope * slope);
  const ProfilePoint side_top{r_top, h, 1 / len, slope / len};
  const ProfilePoint side_bottom{r_bottom, -h, 1 / len, slope / len};
  return lathe({{0, h, 0, 1},
                {r_top, h, 0, 1},
                side_top,
                side_bottom,
                {r_bottom, -h, 0, -1},
                {0, -h, 0, -1}},
               slices);
}

MeshData make_capsule_mesh(double radius, double length, int slices, int cap_stacks) {
  cap_stacks = std::max(cap_stacks, 2);
  const double h = length / 2;
  std::vector<ProfilePoint> profile;
  for (int k = 0; k <= cap_stacks; ++k) {  // top hemisphere, pole to equator
    const double t = (kPi / 2) * k / cap_stacks;
    profile.push_back({radius * std::sin(t), h + radius * std::cos(t), std::sin(t), std::cos(t)});
  }
  for (int k = cap_stacks; k <= 2 * cap_stacks; ++k) {  // bottom hemisphere, equator to pole
    const double t = (kPi / 2) * k / cap_stacks;
    profile.push_back({radius * std::sin(t), -h + radius * std::cos(t), std::sin(t), std::cos(t)});
  }
  return lathe(profile, slices);
}

MeshData make_disc_mesh(int slices) {
  slices = std::max(slices, 3);
  MeshData m;
  const Vec3f up = Vec3f::UnitZ();
  const std::uint32_t centre = add_vertex(m, Vec3f::Zero(), up);
  for (int j = 0; j < slices; ++j) {
    const double a = 2 * kPi * j / slices;
    add_vertex(m, Vec3f(float(std::cos(a)), float(std::sin(a)), 0), up);
  }
  for (int j = 0; j < slices; ++j) add_triangle(m, centre, 1 + j, 1 + (j + 1) % slices);
  return m;
}

MeshData make_ring_mesh(double inner, double outer, int slices) {
  slices = std::max(slices, 3);
  MeshData m;
  const Vec3f up = Vec3f::UnitZ();
  for (int j = 0; j < slices; ++j) {
    const double a = 2 * kPi * j / slices;
    const float c = float(std::cos(a)), s = float(std::sin(a));
    add_vertex(m, Vec3f(float(inner) * c, float(inner) * s, 0), up);
    add_vertex(m, Vec3f(float(outer) * c, float(outer) * s, 0), up);
  }
  for (int j = 0; j < slices; ++j) {
    const auto a = static_cast<std::uint32_t>(2 * j), b = a + 1;
    const auto c = static_cast<std::uint32_t>(2 * ((j + 1) % slices)), d = c + 1;
    add_triangle(m, a, b, d);
    add_triangle(m, a, d, c);
  }
  return m;
}

MeshData make_cone_template_mesh(int slices, int cap_rings) {
  slices = std::max(slices, 3);
  cap_rings = std::max(cap_rings, 1);
  MeshData m;
  const int ring = slices + 1;
  for (int t = 0; t <= 1; ++t) {  // the wall: near ring (t = 0), far ring (t = 1)
    for (int j = 0; j <= slices; ++j) {
      const double a = 2 * kPi * (j % slices) / slices;
      const float c = float(std::cos(a)), s = float(std::sin(a));
      add_vertex(m, Vec3f(c, s, float(t)), Vec3f(c, s, 0));
    }
  }
  for (int j = 0; j < slices; ++j) {
    const auto a = static_cast<std::uint32_t>(j), b = a + 1, c = a + ring, d = c + 1;
    add_triangle(m, a, c, b);
    add_triangle(m, b, c, d);
  }
  // The far cap, in rings so that the fragment shader gets a smooth radius.
  const auto cap_first = static_cast<std::uint32_t>(m.positions.size());
  for (int k = 0; k <= cap_rings; ++k) {
    const double rho = double(k) / cap_rings;
    for (int j = 0; j <= slices; ++j) {
      const double a = 2 * kPi * (j % slices) / slices;
      add_vertex(m, Vec3f(float(rho * std::cos(a)), float(rho * std::sin(a)), 1), Vec3f::UnitZ());
    }
  }
  for (int k = 0; k < cap_rings; ++k) {
    for (int j = 0; j < slices; ++j) {
      const auto a = cap_first + static_cast<std::uint32_t>(k * ring + j);
      const auto b = a + 1, c = a + ring, d = c + 1;
      add_triangle(m, a, c, b);
      add_triangle(m, b, c, d);
    }
  }
  return m;
}

}  // namespace periskin
