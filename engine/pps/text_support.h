// Small pieces shared by the two representation file formats (pps_file, ini_format):
// exact number formatting and checked integer reading on top of core/text_scanner.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/text_scanner.h"

namespace periskin::pps_text {

// The shortest text that reads back as exactly `v` ("0.2", "-0.1", "1e-05").
std::string format_number(double v);

// A whole number in [lo, hi] from a Number token; throws Error at the token otherwise.
long long read_integer(const TextScanner& sc, const Token& t, const std::string& field,
                       long long lo, long long hi);

// A parenthesised list of counts (non-negative whole numbers below 2^32) starting at
// tokens[i]; advances i. Throws Error naming the offending token.
std::vector<std::uint32_t> read_count_list(const TextScanner& sc, const TextLine& line,
                                           std::size_t& i, const std::string& field);

// "(a b c)" with the numbers written by format_number, separated by `sep`.
std::string format_list(const std::vector<double>& values, const char* sep = " ");
std::string format_counts(const std::vector<std::uint32_t>& values, const char* sep = " ");
std::string format_ints(const std::vector<int>& values, const char* sep = " ");

}  // namespace periskin::pps_text
