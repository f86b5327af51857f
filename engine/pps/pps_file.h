// Periskin's own file format for learned representations: the parameters and the
// counts of every part, in plain text so that a diff shows what learning changed.
//
//   # comment
//   periskin_pps 2                       format name and version
//   parts 2                              how many part blocks follow
//   part l_forearm                       one block per skin part
//   modality 1D
//   rf_preset original                   original, later or custom (absent: custom, as the
//                                        files written before the presets existed meant)
//   fields virtual                       virtual or every_taxel (absent: every_taxel)
//   rf_shape cone                        the custom geometry (kept whatever the preset)
//   rf_half_angle_deg 40
//   ...                                  every PpsParams member (see format_representation)
//   slots 384                            how many values the mapping has
//   mapping (3 3 3 ... -1)               taxel2Repr, one int per slot
//   taxels 24                            how many taxel lines follow
//   taxel 3 (pos counts) (neg counts)    one line per virtual taxel; 2D: row-major D x TTC
//   end_part
//   checksum 0123456789abcdef            over every line from "parts" to the last end_part
//   end                                  a file without it is truncated
//
// Version 2 detects what version 1 could not: a deleted taxel line (the counts), a
// deleted parameter line (every key is required) and any other edit of the body (the
// checksum: FNV-1a, 64 bits, over the lines' tokens, so that re-indenting or CR/LF line
// ends do not count as edits). Version 1 files (no counts, no checksum, missing keys
// default) are still read.
//
// Saving is atomic (write_file_atomic). Loading parses the whole file first and
// throws an Error naming file, line, column and field on anything malformed; the
// `_into` form only replaces the target after a complete, valid parse, so a failed
// load leaves the current representation untouched.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "pps/part_representation.h"

namespace periskin {

inline constexpr int kPpsFileVersion = 2;

std::string format_representation(const BodyRepresentation& body);
BodyRepresentation parse_representation(std::string_view text, const std::string& file_name);

void save_representation(const std::filesystem::path& path, const BodyRepresentation& body);
BodyRepresentation load_representation(const std::filesystem::path& path);
void load_representation_into(const std::filesystem::path& path, BodyRepresentation& target);

}  // namespace periskin
