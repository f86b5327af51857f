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

// Parses a position file. `id` is taken from the file's `name` line unless given.
// Throws Error with file:line:col on malformed input.
SkinPart parse_skin_position_file(std::string_view text, const std::string& file_name,
                                  std::optional<SkinPartId> id = std::nullopt);
SkinPart read_skin_position_file(const std::filesystem::path& path,
                                 std::optional<SkinPartId> id = std::nullopt);

std::string format_skin_position_file(const SkinPart& part);
void write_skin_position_file(const std::filesystem::path& path, const SkinPart& part);  // atomic

}  // namespace periskin
