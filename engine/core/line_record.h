// One line of a line-oriented file read as a record: a key, then its values
// ("d_bins 8", "ext (-0.1 0.2)", "3 (1 2) (3 4)"). The representation readers (.pps
// and the original .ini) read every line through it, so that both refuse the same
// mistakes with the same words, at the token: "file:line:col: field: what".
//
// [SECTION] LineRecord   typed values of one line, located errors
// [SECTION] KeyLines     the keys of one block, each given once
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "core/text_scanner.h"

namespace periskin {

// ---- [SECTION] LineRecord ----------------------------------------------------------------------
class LineRecord {
 public:
  // `line` must have at least one token. `field` names what the line sets ("l_hand.d_bins").
  LineRecord(const TextScanner& sc, const TextLine& line, std::string field);

  const TextLine& line() const { return line_; }
  const Token& key() const { return line_.tokens[0]; }
  std::size_t size() const { return line_.tokens.size(); }  // the key included
  const Token& token(std::size_t i) const { return line_.tokens[i]; }
  const std::string& field() const { return field_; }

  SourceLocation location() const { return sc_.location(key(), field_); }
  SourceLocation location(std::size_t i) const;  // at token i (the key past the end)
  SourceLocation location(std::size_t i, std::string field) const;
  [[noreturn]] void fail(const std::string& what) const;                    // at the key
  [[noreturn]] void fail_at(std::size_t i, const std::string& what) const;  // at token i

  // Exactly `n` values after the key: "'d_bins' takes 1 value(s), got 2".
  void expect_values(std::size_t n) const;
  // The one value after the key.
  double number() const;
  long long integer(long long lo, long long hi) const;
  std::string word() const;

  // A whole number in [lo, hi] at token i.
  long long integer_at(std::size_t i, long long lo, long long hi, const std::string& field) const;
  // A parenthesised list opening at token i; i ends past the ')'.
  std::vector<double> numbers(std::size_t& i, const std::string& field) const;
  std::vector<long long> integers(std::size_t& i, long long lo, long long hi,
                                  const std::string& field) const;
  // Counts: whole numbers in [0, 2^32).
  std::vector<std::uint32_t> counts(std::size_t& i, const std::string& field) const;
  // Nothing after token i - 1: "unexpected text after <after>".
  void expect_end(std::size_t i, const std::string& after) const;

 private:
  // The tokens of a list opening at token i, checked to be numbers; i ends past the ')'.
  std::vector<const Token*> list(std::size_t& i, const std::string& field, const char* what) const;
  const TextScanner& sc_;
  const TextLine& line_;
  std::string field_;
};

// ---- [SECTION] KeyLines ------------------------------------------------------------------------
// The keys given in one block (a part, a group): each once.
class KeyLines {
 public:
  explicit KeyLines(std::string block) : block_(std::move(block)) {}
  // Notes the record's key; throws at it when the block already had it:
  // "given twice in this part (first on line 12)".
  void add(const LineRecord& r);
  // The line that gave `key`, nullptr when none did.
  const TextLine* line(std::string_view key) const;
  bool has(std::string_view key) const { return line(key) != nullptr; }

 private:
  std::string block_;
  std::map<std::string, const TextLine*, std::less<>> lines_;
};

}  // namespace periskin
