// The iCub skin's triangular module and the tiling of a skin patch with modules.
//
// A module is a triangle about 3 cm on a side with 12 slots: slot 3 is its centre,
// slots 6 and 10 are thermal pads (no pressure), and the other 9 sit around the
// centre on a triangular lattice of pitch 6.4 mm: six at one pitch (a hexagon), and
// the three corner taxels at sqrt(3) pitches, towards the triangle's vertices. Going
// counter-clockwise seen from outside the skin, from the corner taxel slot 1:
// 1 (corner), 2, 4, 5 (corner), 7, 8, 9 (corner), 11, 0 - the order the real V2
// forearm modules have in their calibration file.
//
// Patches are tiled in the plane of the unrolled surface (u, v), with the skin
// normal along u x v: strips of modules side by side along u, each strip a row of
// triangles along v that alternate pointing to +u and -u, sharing edges.
#pragma once

#include <array>
#include <vector>

#include "core/math.h"

namespace periskin {

inline constexpr int kSlotsPerTriangle = 12;
inline constexpr int kTaxelsPerTriangle = 10;
inline constexpr int kTriangleCentreSlot = 3;
inline constexpr double kTaxelPitch = 0.0064;  // m
// About 3 cm; 30.3 mm puts the taxels that face each other across the edge of two
// neighbouring modules one pitch apart, so a patch reads as one lattice.
inline constexpr double kTriangleSide = 0.032;  // m

// True for slots 6 and 10 of a module (`slot` is the part's slot; slot % 12 is used).
constexpr bool is_thermal_pad_slot(int slot) {
  const int s = slot % kSlotsPerTriangle;
  return s == 6 || s == 10;
}

// The representative (virtual taxel) of a module: its centre, slot 12k + 3.
constexpr int triangle_centre_slot(int triangle) {
  return triangle * kSlotsPerTriangle + kTriangleCentreSlot;
}

struct ModuleTaxel {
  int slot = 0;  // 0..11 within the module
  Vec2 offset;   // from the module's centroid, in the (u, v) plane, m
};

// The 10 pressure taxels of a module whose slot-1 corner points along `corner_angle`
// (rad, from +u towards +v).
std::array<ModuleTaxel, kTaxelsPerTriangle> triangle_module_layout(double corner_angle,
                                                                   double pitch = kTaxelPitch);

// One strip of a patch: its rows first_row .. first_row + rows - 1.
struct ModuleStrip {
  int first_row = 0;
  int rows = 0;
};

struct ModulePlacement {
  int strip = 0, row = 0;
  Vec2 centroid;            // (u, v), m
  double corner_angle = 0;  // direction of the module's slot-1 corner (its vertex)
};

// Places modules of side `side` on strips 0..n-1 of width side*sqrt(3)/2, strip j
// centred on u = (j - (n-1)/2) * width, row r at v = r * side / 2. The module at
// (j, r) points to +u when j + r is even, to -u otherwise, so neighbours share
// edges (across strips too). Placements come strip by strip, rows ascending.
std::vector<ModulePlacement> tile_module_strips(const std::vector<ModuleStrip>& strips,
                                                double side = kTriangleSide);

}  // namespace periskin
