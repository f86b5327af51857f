// Import and export of iCub skinGui position files (positions/*.txt), so that a
// real robot's calibration replaces the procedural one part by part.
//
//   name l_forearm
//   spatial_sampling taxel
//   taxel2Repr ( one int per slot )
//   [calibration]
//   x y z nx ny nz        one row per slot, metres, link frame; all zeros = absent
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "skin/skin_model.h"

namespace periskin {

// Parses a position file. `id` is taken from the file's `name` line unless given
// ("chest" is read as the torso). Throws Error with file:line:col and the field on
// malformed input: unknown or missing name, missing [calibration], a row count or a
// taxel2Repr length other than the part's slot count, a row without exactly six
// numbers, a non-number (nan and inf included), a coordinate beyond 2 m.
//
// Real files mix tabs and spaces, end lines with spaces, may spread taxel2Repr over
// several lines and use -1 or -2 for thermal pads. A slot carries a pressure taxel
// when its row is not all zeros and it is not a thermal pad: taxel2Repr -2; on the
// hands, taxel2Repr -1 (the palm's pads 107, 119, 131, 139 have positions); on the
// other parts, slot 12k+6 or 12k+10 of a triangular module. Normals are normalised;
// rows that give a position with a zero normal (the real V1 "nomesh" files) get one
// estimated from the neighbouring taxels (the plane through them, turned away from
// the middle of the part).
SkinPart parse_skin_position_file(std::string_view text, const std::string& file_name,
                                  std::optional<SkinPartId> id = std::nullopt);
SkinPart read_skin_position_file(const std::filesystem::path& path,
                                 std::optional<SkinPartId> id = std::nullopt);

// The skinGui format with the part's taxel2repr; rows of absent slots and thermal
// pads are zeros. Numbers are written in the shortest form that reads back exactly.
std::string format_skin_position_file(const SkinPart& part);
void write_skin_position_file(const std::filesystem::path& path, const SkinPart& part);  // atomic

}  // namespace periskin
