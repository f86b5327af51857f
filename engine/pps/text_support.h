// Small pieces shared by the two representation file formats (pps_file, ini_format)
// on top of core/line_record: the taxel lines both write, exact number formatting.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/line_record.h"
#include "core/text_scanner.h"
#include "core/validation.h"

namespace periskin::pps_text {

using periskin::format_number;  // core/validation.h

// A whole number in [lo, hi] from a Number token; throws Error at the token otherwise.
long long read_integer(const TextScanner& sc, const Token& t, const std::string& field,
                       long long lo, long long hi);

// A parenthesised list of counts (non-negative whole numbers below 2^32) starting at
// tokens[i]; advances i. Throws Error naming the offending token.
std::vector<std::uint32_t> read_count_list(const TextScanner& sc, const TextLine& line,
                                           std::size_t& i, const std::string& field);

// One virtual taxel's histograms: "<id> (positive counts) (negative counts)".
struct TaxelCounts {
  const TextLine* line = nullptr;
  std::size_t id_token = 0;  // where the id is on the line
  int id = 0;
  std::vector<std::uint32_t> positive, negative;
};
// Reads the id at token `id_token` of the record and the two lists after it, up to the
// end of the line. `field` names the part ("l_hand"); errors name "l_hand.taxel 3".
TaxelCounts read_taxel_counts(const LineRecord& r, std::size_t id_token, const std::string& part);
// The ids in file order; a repeated id is an Error at its second line.
std::vector<int> taxel_ids(const TextScanner& sc, const std::vector<TaxelCounts>& taxels,
                           const std::string& part);
// Every histogram has `bins` counts; an Error at the taxel's line otherwise.
void check_bin_counts(const TextScanner& sc, const std::vector<TaxelCounts>& taxels,
                      std::size_t bins, const std::string& part, const std::string& what);

// "(a b c)" with the numbers written by format_number, separated by `sep`.
std::string format_list(const std::vector<double>& values, const char* sep = " ");
std::string format_counts(const std::vector<std::uint32_t>& values, const char* sep = " ");
std::string format_ints(const std::vector<int>& values, const char* sep = " ");

}  // namespace periskin::pps_text
