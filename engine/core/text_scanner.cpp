#include "core/text_scanner.h"

#include <cctype>
#include <charconv>
#include <cmath>

#include "core/line_record.h"

namespace periskin {

std::optional<double> TextScanner::parse_number(std::string_view s) {
  if (s.empty()) return std::nullopt;
  if (s.front() == '+') s.remove_prefix(1);
  double v = 0;
  const char* b = s.data();
  const char* e = s.data() + s.size();
  auto [p, ec] = std::from_chars(b, e, v, std::chars_format::general);
  if (ec != std::errc() || p != e || !std::isfinite(v)) return std::nullopt;
  return v;
}

TextScanner::TextScanner(std::string_view text, std::string file_name)
    : text_(text), file_(std::move(file_name)) {
  std::string_view all(text_);
  int line_no = 0;
  std::size_t start = 0;
  while (start <= all.size()) {
    std::size_t end = all.find('\n', start);
    if (end == std::string_view::npos) end = all.size();
    std::string_view raw = all.substr(start, end - start);
    if (!raw.empty() && raw.back() == '\r') raw.remove_suffix(1);
    ++line_no;
    TextLine tl;
    tl.number = line_no;
    tl.raw = raw;
    std::size_t i = 0;
    while (i < raw.size()) {
      const char c = raw[i];
      if (std::isspace(static_cast<unsigned char>(c))) {
        ++i;
        continue;
      }
      if (c == '#' || (c == '/' && i + 1 < raw.size() && raw[i + 1] == '/')) break;
      Token t;
      t.line = line_no;
      t.column = static_cast<int>(i) + 1;
      if (c == '(' || c == ')') {
        t.kind = c == '(' ? Token::Kind::Open : Token::Kind::Close;
        t.text = std::string(1, c);
        ++i;
      } else if (c == '"') {
        std::size_t j = i + 1;
        std::string s;
        while (j < raw.size() && raw[j] != '"') {
          if (raw[j] == '\\' && j + 1 < raw.size()) ++j;
          s += raw[j++];
        }
        t.kind = Token::Kind::String;
        t.text = std::move(s);
        i = j < raw.size() ? j + 1 : j;
      } else {
        std::size_t j = i;
        while (j < raw.size() && !std::isspace(static_cast<unsigned char>(raw[j])) && raw[j] != '(' &&
               raw[j] != ')' && raw[j] != '"')
          ++j;
        t.text = std::string(raw.substr(i, j - i));
        if (auto v = parse_number(t.text)) {
          t.kind = Token::Kind::Number;
          t.number = *v;
        } else {
          t.kind = Token::Kind::Word;
        }
        i = j;
      }
      tl.tokens.push_back(std::move(t));
    }
    lines_.push_back(std::move(tl));
    if (end == all.size()) break;
    start = end + 1;
  }
}

std::vector<double> read_number_list(const TextScanner& sc, const TextLine& line, std::size_t& i,
                                     const std::string& field) {
  return LineRecord(sc, line, field).numbers(i, field);
}

}  // namespace periskin
