#include "core/json.h"

#include <charconv>
#include <filesystem>
#include <cmath>
#include <limits>

#include "core/file_io.h"

namespace periskin {

// ---- [SECTION] Values --------------------------------------------------------------------------
namespace {
const char* kind_name(JsonValue::Kind k) {
  switch (k) {
    case JsonValue::Kind::Null:
      return "null";
    case JsonValue::Kind::Bool:
      return "a boolean";
    case JsonValue::Kind::Number:
      return "a number";
    case JsonValue::Kind::String:
      return "a string";
    case JsonValue::Kind::Array:
      return "an array";
    case JsonValue::Kind::Object:
      return "an object";
  }
  return "?";
}
}  // namespace

std::string JsonValue::path() const {
  const std::string parent = parent_path_ ? *parent_path_ : std::string();
  if (position_ >= 0) return parent + "[" + std::to_string(position_) + "]";
  if (key_.empty()) return parent;
  return parent.empty() ? key_ : parent + "." + key_;
}

SourceLocation JsonValue::where() const {
  return SourceLocation(file_ ? *file_ : std::string(), line_, column_, path());
}

void JsonValue::fail(const std::string& what) const {
  throw Error(what, where());
}

bool JsonValue::as_bool() const {
  if (kind_ != Kind::Bool) fail(std::string("expected a boolean, got ") + kind_name(kind_));
  return bool_;
}

double JsonValue::as_number() const {
  if (kind_ == Kind::Null) return std::numeric_limits<double>::quiet_NaN();
  if (kind_ != Kind::Number) fail(std::string("expected a number, got ") + kind_name(kind_));
  return number_;
}

const std::string& JsonValue::as_string() const {
  if (kind_ != Kind::String) fail(std::string("expected a string, got ") + kind_name(kind_));
  return string_;
}

const std::vector<JsonValue>& JsonValue::as_array() const {
  if (kind_ != Kind::Array) fail(std::string("expected an array, got ") + kind_name(kind_));
  return items_;
}

const JsonValue* JsonValue::find(std::string_view key) const {
  if (kind_ != Kind::Object) fail(std::string("expected an object, got ") + kind_name(kind_));
  const auto it = index_->find(key);
  return it == index_->end() ? nullptr : &items_[it->second];
}

const JsonValue& JsonValue::at(std::string_view key) const {
  const JsonValue* v = find(key);
  if (!v) fail("missing member '" + std::string(key) + "'");
  return *v;
}

std::vector<std::string> JsonValue::keys() const {
  if (kind_ != Kind::Object) fail(std::string("expected an object, got ") + kind_name(kind_));
  return names_;
}

std::vector<double> JsonValue::as_numbers() const {
  std::vector<double> out;
  for (const JsonValue& v : as_array()) out.push_back(v.as_number());
  return out;
}

std::vector<std::vector<double>> JsonValue::as_matrix() const {
  std::vector<std::vector<double>> out;
  for (const JsonValue& row : as_array()) {
    out.push_back(row.as_numbers());
    if (out.size() > 1 && out.back().size() != out.front().size())
      row.fail("a row of " + std::to_string(out.back().size()) + " numbers where the first has " +
               std::to_string(out.front().size()));
  }
  return out;
}

// ---- [SECTION] Parsing -------------------------------------------------------------------------
class JsonParser {
 public:
  JsonParser(std::string_view text, const std::string& file)
      : s_(text), file_(file), shared_file_(std::make_shared<const std::string>(file)) {}

  JsonValue run() {
    if (s_.size() > kMaxJsonBytes)
      throw Error("the file holds " + std::to_string(s_.size()) + " bytes, more than the " +
                      std::to_string(kMaxJsonBytes) + " a JSON input may",
                  {file_});
    skip_space();
    JsonValue v = value(std::make_shared<const std::string>(), "", -1, 0);
    skip_space();
    if (i_ != s_.size()) fail_here("text after the JSON value", "");
    return v;
  }

 private:
  [[noreturn]] void fail_here(const std::string& what, const std::string& path) const {
    throw Error(what, SourceLocation(file_, line_, column(), path));
  }
  int column() const { return static_cast<int>(i_ - line_start_) + 1; }

  void skip_space() {
    while (i_ < s_.size()) {
      const char c = s_[i_];
      if (c == '\n') {
        ++i_;
        ++line_;
        line_start_ = i_;
      } else if (c == ' ' || c == '\t' || c == '\r') {
        ++i_;
      } else {
        break;
      }
    }
  }

  // A value whose parent is at `parent` (a shared path), as member `key` or item `position`.
  JsonValue value(const std::shared_ptr<const std::string>& parent, const std::string& key,
                  int position, int depth) {
    JsonValue v;
    v.file_ = shared_file_;
    v.parent_path_ = parent;
    v.key_ = key;
    v.position_ = position;
    v.line_ = line_;
    v.column_ = column();
    if (depth > kMaxJsonDepth)
      fail_here("nested deeper than " + std::to_string(kMaxJsonDepth) + " levels", v.path());
    if (i_ >= s_.size()) fail_here("unexpected end of the file (expected a value)", v.path());
    const char c = s_[i_];
    if (c == '{') {
      object(v, depth);
    } else if (c == '[') {
      array(v, depth);
    } else if (c == '"') {
      v.kind_ = JsonValue::Kind::String;
      v.string_ = string(v.path());
    } else if (c == 't' || c == 'f' || c == 'n') {
      literal(v, v.path());
    } else if (c == '-' || (c >= '0' && c <= '9')) {
      v.kind_ = JsonValue::Kind::Number;
      v.number_ = number(v.path());
    } else {
      fail_here(std::string("unexpected character '") + c + "' (expected a value)", v.path());
    }
    return v;
  }

  void object(JsonValue& v, int depth) {
    v.kind_ = JsonValue::Kind::Object;
    v.index_ = std::make_shared<std::map<std::string, std::size_t, std::less<>>>();
    const auto path = std::make_shared<const std::string>(v.path());
    ++i_;
    skip_space();
    if (i_ < s_.size() && s_[i_] == '}') {
      ++i_;
      return;
    }
    while (true) {
      skip_space();
      if (i_ >= s_.size() || s_[i_] != '"') fail_here("expected a member name in quotes", *path);
      const int key_line = line_, key_col = column();
      std::string key = string(*path);
      const std::string child = path->empty() ? key : *path + "." + key;
      if (v.index_->count(key))
        throw Error("the member '" + key + "' appears twice",
                    SourceLocation(file_, key_line, key_col, child));
      skip_space();
      if (i_ >= s_.size() || s_[i_] != ':') fail_here("expected ':' after the member name", child);
      ++i_;
      skip_space();
      v.index_->emplace(key, v.items_.size());
      v.items_.push_back(value(path, key, -1, depth + 1));
      v.names_.push_back(std::move(key));
      skip_space();
      if (i_ < s_.size() && s_[i_] == ',') {
        ++i_;
        continue;
      }
      if (i_ < s_.size() && s_[i_] == '}') {
        ++i_;
        return;
      }
      fail_here("expected ',' or '}' in the object", *path);
    }
  }

  void array(JsonValue& v, int depth) {
    v.kind_ = JsonValue::Kind::Array;
    const auto path = std::make_shared<const std::string>(v.path());
    ++i_;
    skip_space();
    if (i_ < s_.size() && s_[i_] == ']') {
      ++i_;
      return;
    }
    while (true) {
      skip_space();
      v.items_.push_back(value(path, "", static_cast<int>(v.items_.size()), depth + 1));
      skip_space();
      if (i_ < s_.size() && s_[i_] == ',') {
        ++i_;
        continue;
      }
      if (i_ < s_.size() && s_[i_] == ']') {
        ++i_;
        return;
      }
      fail_here("expected ',' or ']' in the array", *path);
    }
  }

  void literal(JsonValue& v, const std::string& path) {
    const auto take = [&](std::string_view word) {
      if (s_.substr(i_, word.size()) != word) return false;
      i_ += word.size();
      return true;
    };
    if (take("true")) {
      v.kind_ = JsonValue::Kind::Bool;
      v.bool_ = true;
    } else if (take("false")) {
      v.kind_ = JsonValue::Kind::Bool;
    } else if (take("null")) {
      v.kind_ = JsonValue::Kind::Null;
    } else {
      fail_here("unknown literal (expected true, false or null)", path);
    }
  }

  double number(const std::string& path) {
    const std::size_t start = i_;
    const auto digits = [&] {
      const std::size_t from = i_;
      while (i_ < s_.size() && s_[i_] >= '0' && s_[i_] <= '9') ++i_;
      return i_ > from;
    };
    if (s_[i_] == '-') ++i_;
    if (i_ < s_.size() && s_[i_] == '0') {
      ++i_;
    } else if (!digits()) {
      fail_here("a number needs digits", path);
    }
    if (i_ < s_.size() && s_[i_] == '.') {
      ++i_;
      if (!digits()) fail_here("a number needs digits after '.'", path);
    }
    if (i_ < s_.size() && (s_[i_] == 'e' || s_[i_] == 'E')) {
      ++i_;
      if (i_ < s_.size() && (s_[i_] == '+' || s_[i_] == '-')) ++i_;
      if (!digits()) fail_here("a number needs digits in its exponent", path);
    }
    double out = 0;
    const auto r = std::from_chars(s_.data() + start, s_.data() + i_, out);
    if (r.ec != std::errc() || !std::isfinite(out)) fail_here("the number is out of range", path);
    return out;
  }

  std::string string(const std::string& path) {
    ++i_;  // the opening quote
    std::string out;
    while (true) {
      if (i_ >= s_.size()) fail_here("unterminated string", path);
      const char c = s_[i_];
      if (c == '"') {
        ++i_;
        return out;
      }
      if (static_cast<unsigned char>(c) < 0x20) fail_here("control character in a string", path);
      if (c != '\\') {
        out.push_back(c);
        ++i_;
        continue;
      }
      if (++i_ >= s_.size()) fail_here("unterminated escape", path);
      const char e = s_[i_++];
      switch (e) {
        case '"':
        case '\\':
        case '/':
          out.push_back(e);
          break;
        case 'b':
          out.push_back('\b');
          break;
        case 'f':
          out.push_back('\f');
          break;
        case 'n':
          out.push_back('\n');
          break;
        case 'r':
          out.push_back('\r');
          break;
        case 't':
          out.push_back('\t');
          break;
        case 'u':
          utf8(unicode_escape(path), out, path);
          break;
        default:
          fail_here(std::string("unknown escape '\\") + e + "'", path);
      }
    }
  }

  unsigned hex4(const std::string& path) {
    if (i_ + 4 > s_.size()) fail_here("a \\u escape needs 4 hex digits", path);
    unsigned v = 0;
    for (int k = 0; k < 4; ++k) {
      const char h = s_[i_++];
      v <<= 4;
      if (h >= '0' && h <= '9')
        v |= static_cast<unsigned>(h - '0');
      else if (h >= 'a' && h <= 'f')
        v |= static_cast<unsigned>(h - 'a' + 10);
      else if (h >= 'A' && h <= 'F')
        v |= static_cast<unsigned>(h - 'A' + 10);
      else
        fail_here("a \\u escape needs 4 hex digits", path);
    }
    return v;
  }

  unsigned unicode_escape(const std::string& path) {
    unsigned cp = hex4(path);
    if (cp >= 0xD800 && cp <= 0xDBFF) {  // a surrogate pair
      if (s_.substr(i_, 2) != "\\u") fail_here("a lone high surrogate in \\u", path);
      i_ += 2;
      const unsigned lo = hex4(path);
      if (lo < 0xDC00 || lo > 0xDFFF) fail_here("a bad low surrogate in \\u", path);
      cp = 0x10000 + ((cp - 0xD800) << 10) + (lo - 0xDC00);
    } else if (cp >= 0xDC00 && cp <= 0xDFFF) {
      fail_here("a lone low surrogate in \\u", path);
    }
    return cp;
  }

  static void utf8(unsigned cp, std::string& out, const std::string&) {
    if (cp < 0x80) {
      out.push_back(static_cast<char>(cp));
    } else if (cp < 0x800) {
      out.push_back(static_cast<char>(0xC0 | (cp >> 6)));
      out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
    } else if (cp < 0x10000) {
      out.push_back(static_cast<char>(0xE0 | (cp >> 12)));
      out.push_back(static_cast<char>(0x80 | ((cp >> 6) & 0x3F)));
      out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
    } else {
      out.push_back(static_cast<char>(0xF0 | (cp >> 18)));
      out.push_back(static_cast<char>(0x80 | ((cp >> 12) & 0x3F)));
      out.push_back(static_cast<char>(0x80 | ((cp >> 6) & 0x3F)));
      out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
    }
  }

  std::string_view s_;
  std::string file_;
  std::shared_ptr<const std::string> shared_file_;
  std::size_t i_ = 0;
  int line_ = 1;
  std::size_t line_start_ = 0;
};

JsonValue parse_json(std::string_view text, const std::string& file_name) {
  return JsonParser(text, file_name).run();
}

JsonValue read_json_file(const std::string& path) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && size > kMaxJsonBytes)
    throw Error("the file holds " + std::to_string(size) + " bytes, more than the " +
                    std::to_string(kMaxJsonBytes) + " a JSON input may",
                {path});
  return parse_json(read_text_file(path), path);
}

}  // namespace periskin
