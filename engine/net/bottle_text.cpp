// The text form of Bottles: what `yarp read` prints (Bottle::toString) and what `yarp write`
// and the text carriers parse.
//
// [SECTION] Printing
// [SECTION] Parsing
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/error.h"
#include "net/bottle.h"

namespace periskin::net {

// ---- [SECTION] Printing --------------------------------------------------------------------

namespace {

std::string format_real(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.21g", x);
  std::string s(buf);
  if (std::isfinite(x) && s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

// YARP quotes a string when it could not be read back as the same word: empty, a boolean
// word, a leading digit, '.' or '-', or any character other than letters, digits, '_', '.'
// and '-'.
bool needs_quotes(std::string_view s) {
  if (s.empty() || s == "true" || s == "false") return true;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    const bool letter = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
    if (letter) continue;
    const bool digit_like = (c >= '0' && c <= '9') || c == '.' || c == '-';
    if (!digit_like || i == 0) return true;
  }
  return false;
}

void append_string(std::string_view s, std::string& out) {
  if (!needs_quotes(s)) {
    out += s;
    return;
  }
  out += '"';
  for (char c : s) {
    switch (c) {
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\0': out += "\\0"; break;
      case '\\': out += "\\\\"; break;
      case '"': out += "\\\""; break;
      default: out += c;
    }
  }
  out += '"';
}

void append_value(const Value& v, std::string& out);

void append_items(const Bottle& b, std::string& out) {
  for (std::size_t i = 0; i < b.size(); ++i) {
    if (i) out += ' ';
    append_value(b[i], out);
  }
}

void append_value(const Value& v, std::string& out) {
  switch (v.kind) {
    case Value::Kind::Int8:
    case Value::Kind::Int16:
    case Value::Kind::Int32:
    case Value::Kind::Int64: out += std::to_string(v.integer); break;
    case Value::Kind::Vocab: {
      const auto code = static_cast<std::uint32_t>(v.integer);
      if (code == 0) {
        out += "false";
      } else if (code == '1') {
        out += "true";
      } else {
        out += '[';
        out += v.vocab_text();
        out += ']';
      }
      break;
    }
    case Value::Kind::Float32:
    case Value::Kind::Float64: out += format_real(v.real); break;
    case Value::Kind::String: append_string(v.bytes, out); break;
    case Value::Kind::Blob:
      out += '{';
      for (std::size_t i = 0; i < v.bytes.size(); ++i) {
        if (i) out += ' ';
        out += std::to_string(static_cast<unsigned char>(v.bytes[i]));
      }
      out += '}';
      break;
    case Value::Kind::List:
    case Value::Kind::Dict:
      out += '(';
      append_items(v.items, out);
      out += ')';
      break;
  }
}

}  // namespace

std::string to_text(const Bottle& b) {
  std::string out;
  append_items(b, out);
  return out;
}

std::string to_text(const Value& v) {
  std::string out;
  append_value(v, out);
  return out;
}

// ---- [SECTION] Parsing ---------------------------------------------------------------------

namespace {

class TextReader {
 public:
  TextReader(std::string_view s, const std::string& source, const DecodeLimits& limits)
      : s_(s), source_(source), limits_(limits) {}

  Bottle all() {
    Bottle b = items(0, false);
    return b;
  }

 private:
  [[noreturn]] void fail(std::size_t at, const std::string& field, const std::string& what) const {
    throw Error(what, SourceLocation(source_, 1, static_cast<int>(at) + 1, field));
  }

  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }
  void skip_space() {
    while (pos_ < s_.size() && is_space(s_[pos_])) ++pos_;
  }

  void count_value() {
    if (++values_ > limits_.max_values) fail(pos_, "values", "more than " + std::to_string(limits_.max_values) + " values");
  }

  Bottle items(int depth, bool nested) {
    if (depth > limits_.max_depth) fail(pos_, "depth", "nested deeper than " + std::to_string(limits_.max_depth));
    const std::size_t open_at = pos_ == 0 ? 0 : pos_ - 1;
    Bottle out;
    for (;;) {
      skip_space();
      if (pos_ >= s_.size()) {
        if (nested) fail(open_at, "list", "'(' is not closed");
        return out;
      }
      const char c = s_[pos_];
      if (c == ')') {
        if (!nested) fail(pos_, "list", "')' without '('");
        ++pos_;
        return out;
      }
      count_value();
      out.push_back(value(depth));
    }
  }

  Value value(int depth) {
    const char c = s_[pos_];
    if (c == '(') {
      ++pos_;
      return Value::list(items(depth + 1, true));
    }
    if (c == '"') return quoted();
    if (c == '[') return vocab();
    if (c == '{') return blob();
    return word();
  }

  Value quoted() {
    const std::size_t at = pos_++;
    std::string s;
    while (pos_ < s_.size() && s_[pos_] != '"') {
      char c = s_[pos_++];
      if (c == '\\' && pos_ < s_.size()) {
        const char e = s_[pos_++];
        switch (e) {
          case 'n': c = '\n'; break;
          case 'r': c = '\r'; break;
          case 't': c = '\t'; break;
          case '0': c = '\0'; break;
          default: c = e;
        }
      }
      s += c;
    }
    if (pos_ >= s_.size()) fail(at, "string", "the quote is not closed");
    ++pos_;
    return Value::string(s);
  }

  Value vocab() {
    const std::size_t at = pos_++;
    const std::size_t end = s_.find(']', pos_);
    if (end == std::string_view::npos) fail(at, "vocab", "'[' is not closed");
    const std::string_view chars = s_.substr(pos_, end - pos_);
    if (chars.empty() || chars.size() > 4) fail(at, "vocab", "a vocab has 1 to 4 characters");
    // Printable ones: a control character (a NUL above all) would end the vocab when printed.
    for (char c : chars) {
      if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) fail(at, "vocab", "a vocab's characters are printable");
    }
    pos_ = end + 1;
    return Value::vocab(chars);
  }

  Value blob() {
    const std::size_t at = pos_++;
    std::string bytes;
    for (;;) {
      skip_space();
      if (pos_ >= s_.size()) fail(at, "blob", "'{' is not closed");
      if (s_[pos_] == '}') {
        ++pos_;
        return Value::blob(bytes);
      }
      const std::size_t num_at = pos_;
      int v = -1;
      auto [p, ec] = std::from_chars(s_.data() + pos_, s_.data() + s_.size(), v);
      if (ec != std::errc() || v < 0 || v > 255) fail(num_at, "blob", "a blob byte is 0 to 255");
      pos_ = static_cast<std::size_t>(p - s_.data());
      count_value();
      bytes.push_back(static_cast<char>(v));
    }
  }

  static bool parse_integer(std::string_view w, std::int64_t& out) {
    std::string_view digits = w;
    bool negative = false;
    if (!digits.empty() && (digits[0] == '-' || digits[0] == '+')) {
      negative = digits[0] == '-';
      digits.remove_prefix(1);
    }
    int base = 10;
    if (digits.size() > 2 && digits[0] == '0' && (digits[1] == 'x' || digits[1] == 'X')) {
      base = 16;
      digits.remove_prefix(2);
    }
    if (digits.empty()) return false;
    std::uint64_t v = 0;
    auto [p, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), v, base);
    if (ec != std::errc() || p != digits.data() + digits.size()) return false;
    if (negative) {
      if (v > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()) + 1) return false;
      out = static_cast<std::int64_t>(0 - v);
    } else {
      if (v > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) return false;
      out = static_cast<std::int64_t>(v);
    }
    return true;
  }

  static bool parse_real(std::string_view w, double& out) {
    if (!w.empty() && w[0] == '+') w.remove_prefix(1);
    if (w.empty()) return false;
    auto [p, ec] = std::from_chars(w.data(), w.data() + w.size(), out, std::chars_format::general);
    return ec == std::errc() && p == w.data() + w.size();
  }

  Value word() {
    const std::size_t start = pos_;
    while (pos_ < s_.size() && !is_space(s_[pos_]) && s_[pos_] != '(' && s_[pos_] != ')') ++pos_;
    const std::string_view w = s_.substr(start, pos_ - start);
    const char c = w[0];
    if ((c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.') {
      std::int64_t i = 0;
      if (parse_integer(w, i)) {
        if (i >= std::numeric_limits<std::int32_t>::min() && i <= std::numeric_limits<std::int32_t>::max()) {
          return Value::int32(static_cast<std::int32_t>(i));
        }
        return Value::int64(i);
      }
      double d = 0;
      if (parse_real(w, d)) return Value::float64(d);
    }
    if (w == "true") return Value::vocab("1");
    if (w == "false") {
      Value v = Value::vocab("");
      return v;
    }
    return Value::string(w);
  }

  std::string_view s_;
  const std::string& source_;
  DecodeLimits limits_;
  std::size_t pos_ = 0;
  std::size_t values_ = 0;
};

}  // namespace

Bottle parse_text(std::string_view line, const std::string& source, const DecodeLimits& limits) {
  TextReader r(line, source, limits);
  return r.all();
}

}  // namespace periskin::net
