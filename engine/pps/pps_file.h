// Periskin's own file format for learned representations: the parameters and the
// counts of every part, in plain text so that a diff shows what learning changed.
//
//   # comment
//   periskin_pps 1                       format name and version
//   part l_forearm                       one block per skin part
//   modality 1D
//   rf_preset original                   original, later or custom (absent: custom, as the
//                                        files written before the presets existed meant)
//   fields virtual                       virtual or every_taxel (absent: every_taxel)
//   rf_shape cone                        the custom geometry (kept whatever the preset)
//   rf_half_angle_deg 40
//   ...                                  every PpsParams member (see format_representation)
//   mapping (3 3 3 ... -1)               taxel2Repr, one int per slot
//   taxel 3 (pos counts) (neg counts)    one line per virtual taxel; 2D: row-major D x TTC
//   end_part
//   end                                  a file without it is truncated
//
// Saving is atomic (write_file_atomic). Loading parses the whole file first and
// throws an Error naming file, line, column and field on anything malformed; the
// `_into` form only replaces the target after a complete, valid parse, so a failed
// load leaves the current representation untouched.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "pps/part_representation.h"

namespace periskin {

inline constexpr int kPpsFileVersion = 1;

std::string format_representation(const BodyRepresentation& body);
BodyRepresentation parse_representation(std::string_view text, const std::string& file_name);

void save_representation(const std::filesystem::path& path, const BodyRepresentation& body);
BodyRepresentation load_representation(const std::filesystem::path& path);
void load_representation_into(const std::filesystem::path& path, BodyRepresentation& target);

}  // namespace periskin
