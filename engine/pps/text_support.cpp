#include "pps/text_support.h"

#include <charconv>
#include <cmath>
#include <limits>

#include "core/error.h"

namespace periskin::pps_text {

std::string format_number(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

long long read_integer(const TextScanner& sc, const Token& t, const std::string& field,
                       long long lo, long long hi) {
  if (t.kind != Token::Kind::Number)
    throw Error("expected a whole number, got '" + t.text + "'", sc.location(t, field));
  if (std::floor(t.number) != t.number)
    throw Error("expected a whole number, got " + t.text, sc.location(t, field));
  if (t.number < static_cast<double>(lo) || t.number > static_cast<double>(hi))
    throw Error(t.text + " is out of [" + std::to_string(lo) + ", " + std::to_string(hi) + "]",
                sc.location(t, field));
  return static_cast<long long>(t.number);
}

std::vector<std::uint32_t> read_count_list(const TextScanner& sc, const TextLine& line,
                                           std::size_t& i, const std::string& field) {
  const auto& tk = line.tokens;
  if (i >= tk.size() || tk[i].kind != Token::Kind::Open) {
    const SourceLocation where =
        i < tk.size() ? sc.location(tk[i], field) : sc.location(line, field);
    throw Error("expected '(' to open a list of counts", where);
  }
  const Token& open = tk[i];
  ++i;
  std::vector<std::uint32_t> out;
  while (i < tk.size() && tk[i].kind != Token::Kind::Close) {
    out.push_back(static_cast<std::uint32_t>(
        read_integer(sc, tk[i], field, 0, std::numeric_limits<std::uint32_t>::max())));
    ++i;
  }
  if (i >= tk.size()) throw Error("list opened here is never closed", sc.location(open, field));
  ++i;
  return out;
}

namespace {
template <typename T, typename F>
std::string join(const std::vector<T>& values, const char* sep, F&& fmt) {
  std::string s = "(";
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (k) s += sep;
    s += fmt(values[k]);
  }
  return s + ")";
}
}  // namespace

std::string format_list(const std::vector<double>& values, const char* sep) {
  return join(values, sep, [](double v) { return format_number(v); });
}
std::string format_counts(const std::vector<std::uint32_t>& values, const char* sep) {
  return join(values, sep, [](std::uint32_t v) { return std::to_string(v); });
}
std::string format_ints(const std::vector<int>& values, const char* sep) {
  return join(values, sep, [](int v) { return std::to_string(v); });
}

}  // namespace periskin::pps_text
