#include "core/line_record.h"

#include <cmath>
#include <limits>

#include "core/error.h"

namespace periskin {

// ---- [SECTION] LineRecord ----------------------------------------------------------------------
LineRecord::LineRecord(const TextScanner& sc, const TextLine& line, std::string field)
    : sc_(sc), line_(line), field_(std::move(field)) {}

SourceLocation LineRecord::location(std::size_t i) const {
  return location(i, field_);
}

SourceLocation LineRecord::location(std::size_t i, std::string field) const {
  return sc_.location(i < size() ? token(i) : key(), std::move(field));
}

void LineRecord::fail(const std::string& what) const {
  throw Error(what, location());
}

void LineRecord::fail_at(std::size_t i, const std::string& what) const {
  throw Error(what, location(i));
}

void LineRecord::expect_values(std::size_t n) const {
  if (size() != n + 1)
    throw Error("'" + key().text + "' takes " + std::to_string(n) + " value(s), got " +
                    std::to_string(size() - 1),
                location(size() > n + 1 ? n + 1 : 0));
}

double LineRecord::number() const {
  expect_values(1);
  if (token(1).kind != Token::Kind::Number)
    fail_at(1, "expected a number, got '" + token(1).text + "'");
  return token(1).number;
}

long long LineRecord::integer(long long lo, long long hi) const {
  expect_values(1);
  return integer_at(1, lo, hi, field_);
}

std::string LineRecord::word() const {
  expect_values(1);
  if (token(1).kind != Token::Kind::Word)
    fail_at(1, "expected a word, got '" + token(1).text + "'");
  return token(1).text;
}

long long LineRecord::integer_at(std::size_t i, long long lo, long long hi,
                                 const std::string& field) const {
  if (i >= size()) throw Error("expected a whole number", location(i, field));
  const Token& t = token(i);
  if (t.kind != Token::Kind::Number)
    throw Error("expected a whole number, got '" + t.text + "'", location(i, field));
  if (std::floor(t.number) != t.number)
    throw Error("expected a whole number, got " + t.text, location(i, field));
  if (t.number < static_cast<double>(lo) || t.number > static_cast<double>(hi))
    throw Error(t.text + " is out of [" + std::to_string(lo) + ", " + std::to_string(hi) + "]",
                location(i, field));
  return static_cast<long long>(t.number);
}

std::vector<const Token*> LineRecord::list(std::size_t& i, const std::string& field,
                                           const char* what) const {
  if (i >= size() || token(i).kind != Token::Kind::Open)
    throw Error(std::string("expected '(' to open a list of ") + what,
                i < size() ? location(i, field) : sc_.location(line_, field));
  const std::size_t open = i++;
  std::vector<const Token*> out;
  for (; i < size() && token(i).kind != Token::Kind::Close; ++i) out.push_back(&token(i));
  if (i >= size()) throw Error("list opened here is never closed", location(open, field));
  ++i;  // past ')'
  return out;
}

std::vector<double> LineRecord::numbers(std::size_t& i, const std::string& field) const {
  std::vector<double> out;
  for (const Token* t : list(i, field, "numbers")) {
    if (t->kind != Token::Kind::Number)
      throw Error("expected a number in the list, got '" + t->text + "'", sc_.location(*t, field));
    out.push_back(t->number);
  }
  return out;
}

std::vector<long long> LineRecord::integers(std::size_t& i, long long lo, long long hi,
                                            const std::string& field) const {
  const std::size_t first = i + 1;
  const auto tokens = list(i, field, "whole numbers");
  std::vector<long long> out;
  out.reserve(tokens.size());
  for (std::size_t k = 0; k < tokens.size(); ++k)
    out.push_back(integer_at(first + k, lo, hi, field));
  return out;
}

std::vector<std::uint32_t> LineRecord::counts(std::size_t& i, const std::string& field) const {
  const std::size_t first = i + 1;
  const auto tokens = list(i, field, "counts");
  std::vector<std::uint32_t> out;
  out.reserve(tokens.size());
  for (std::size_t k = 0; k < tokens.size(); ++k)
    out.push_back(static_cast<std::uint32_t>(
        integer_at(first + k, 0, std::numeric_limits<std::uint32_t>::max(), field)));
  return out;
}

void LineRecord::expect_end(std::size_t i, const std::string& after) const {
  if (i < size()) fail_at(i, "unexpected text after " + after);
}

// ---- [SECTION] KeyLines ------------------------------------------------------------------------
void KeyLines::add(const LineRecord& r) {
  const auto [it, fresh] = lines_.emplace(r.key().text, &r.line());
  if (!fresh)
    r.fail("'" + r.key().text + "' is given twice in this " + block_ + " (first on line " +
           std::to_string(it->second->number) + ")");
}

const TextLine* KeyLines::line(std::string_view key) const {
  const auto it = lines_.find(key);
  return it == lines_.end() ? nullptr : it->second;
}

}  // namespace periskin
