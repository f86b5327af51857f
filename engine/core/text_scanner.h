// Line and token scanning for the plain-text formats of the iCub world
// (skinGui position files, YARP .ini representation files, bottle text).
//
// The scanner never throws on its own; parsers use `location()` to build an
// Error that names the file, line and column of the offending token.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"

namespace periskin {

struct Token {
  enum class Kind { Word, Number, Open, Close, String };
  Kind kind = Kind::Word;
  std::string text;    // as written (String: without quotes)
  double number = 0;   // valid when kind == Number
  int line = 0;        // 1-based
  int column = 0;      // 1-based

  bool is_word(std::string_view w) const { return kind == Kind::Word && text == w; }
};

// One line of a file, split into tokens: words, numbers, '(' ')' and "quoted strings".
// Comments start with '#' or "//" outside quotes and run to the end of the line.
struct TextLine {
  int number = 0;  // 1-based line number
  std::string_view raw;
  std::vector<Token> tokens;
  bool empty() const { return tokens.empty(); }
};

class TextScanner {
 public:
  TextScanner(std::string_view text, std::string file_name);

  // All lines, including empty ones (their tokens are empty).
  const std::vector<TextLine>& lines() const { return lines_; }
  const std::string& file_name() const { return file_; }

  SourceLocation location(const Token& t, std::string field = {}) const {
    return {file_, t.line, t.column, std::move(field)};
  }
  SourceLocation location(const TextLine& l, std::string field = {}) const {
    return {file_, l.number, 0, std::move(field)};
  }
  // The last line: where something the file lacks (a truncated file) would have been.
  SourceLocation end_location(std::string field = {}) const {
    return {file_, static_cast<int>(lines_.size()), 0, std::move(field)};
  }

  // Parses a number the way the formats write them ("1", "-0.5", "1e-3", "nan" is rejected).
  static std::optional<double> parse_number(std::string_view s);

 private:
  std::string text_;
  std::string file_;
  std::vector<TextLine> lines_;
};

// Helpers for parenthesised lists on one line: "(1 2 3)" starting at tokens[i].
// Returns the numbers and advances i past the closing parenthesis; throws Error
// naming the token when the list is malformed or holds a non-number.
std::vector<double> read_number_list(const TextScanner& sc, const TextLine& line, std::size_t& i,
                                     const std::string& field);

}  // namespace periskin
