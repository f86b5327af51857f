// Import and export of the original code's representation files (YARP .ini style,
// peripersonal-space's taxels1D/2D_*.ini; format in ../shared/reference/pps-algorithm.md):
//
//   [l_forearm]                 one group per skin part
//   modality  1D                (or 2D)
//   size      384               slots of the skin part (= length of Mapping)
//   nTaxels   24                virtual taxels that have a representation (= taxel lines)
//   ext       (-0.1 0.2)        2D: (-0.1 0.2 0.0 1.2), D range then TTC range
//   binsNum   (20 1)            2D: (8 4)
//   Mapping   ( taxel2Repr, one int per slot )
//   3 (posHist...) (negHist...) one line per virtual taxel; 2D lists are row-major 8 x 4
//
// The file carries ranges and bins only; everything else (RF, sigma, buffers...)
// comes from `base`. Real files mix tabs and spaces and may end lines with CR; both
// are accepted. Anything malformed (unknown key, wrong list length, nTaxels or size
// that disagree with what follows, a truncated line) throws an Error naming the
// file, line, column and field. One quirk of the real files is read as the original
// reads it: a Mapping shorter than `size` leaves the last slots without a representation,
// with a Warning (in `warnings`, when given). Exporting an imported file gives back the
// same groups, ids, mappings and counts. The format has no end marker, so a file cut at a
// group boundary reads as fewer groups: callers report BodyRepresentation::part_list().
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"

#include "pps/part_representation.h"

namespace periskin {

BodyRepresentation import_ini(std::string_view text, const std::string& file_name,
                              const PpsParams& base = {}, std::vector<Warning>* warnings = nullptr);
BodyRepresentation import_ini_file(const std::filesystem::path& path, const PpsParams& base = {},
                                   std::vector<Warning>* warnings = nullptr);

std::string export_ini(const BodyRepresentation& body);
void export_ini_file(const std::filesystem::path& path, const BodyRepresentation& body);  // atomic

}  // namespace periskin
