// Triangle meshes of the primitives the renderer draws, generated on the CPU
// (no GL here, so they are tested for closure and orientation without a
// context). Triangles are counter-clockwise seen from outside; normals point out.
#pragma once

#include <cstdint>
#include <vector>

#include "core/math.h"

namespace periskin {

struct MeshData {
  std::vector<Vec3f> positions;
  std::vector<Vec3f> normals;          // unit, one per position
  std::vector<std::uint32_t> indices;  // three per triangle
  std::size_t triangle_count() const { return indices.size() / 3; }
};

// Unit cube [-0.5, 0.5]^3 (scaled by a Box's full extents), flat faces.
MeshData make_box_mesh();
// Unit sphere (scaled by a Sphere's radius or an Ellipsoid's semi-axes).
MeshData make_sphere_mesh(int slices = 40, int stacks = 20);
// Closed tapered cylinder along z, centred: radius `r_bottom` at z = -length/2,
// `r_top` at +length/2 (either may be 0, giving a cone).
MeshData make_tapered_cylinder_mesh(double r_bottom, double r_top, double length, int slices = 40);
// Capsule along z: a cylinder of `radius` and straight `length`, centred,
// closed by hemispheres.
MeshData make_capsule_mesh(double radius, double length, int slices = 40, int cap_stacks = 10);
// Unit disc in the xy plane facing +z (centre vertex + rim), for taxels.
MeshData make_disc_mesh(int slices = 20);
// Flat annulus in the xy plane facing +z, radii relative to 1 (taxel outline).
MeshData make_ring_mesh(double inner, double outer, int slices = 24);
// The receptive-field cone template: a side wall with vertices (cos a, sin a, t),
// t = 0 at the near end and 1 at the far end, plus a far cap of vertices
// (rho cos a, rho sin a, 1). Normals mark the part: (cos a, sin a, 0) on the
// wall, (0, 0, 1) on the cap; the vertex shader shapes it from the cone's
// start, length and half angle.
MeshData make_cone_template_mesh(int slices = 48, int cap_rings = 4);

}  // namespace periskin
