// A small strict JSON reader (RFC 8259) for the data sets the experiments read (the
// journal's real-robot sessions converted from MATLAB). No package does it for us on
// Debian without a new dependency, and the project's rule for untrusted input needs
// errors at file:line:col with the field, which this gives.
//
// Strict: no comments, no trailing commas, no NaN/Infinity literals (MATLAB's NaN
// arrives as null), no duplicate keys, no text after the value. Caps, so that a
// hostile file cannot exhaust memory or the stack: nesting depth kMaxJsonDepth and
// the input size kMaxJsonBytes; strings and containers are bounded by the input.
//
// [SECTION] Values   [SECTION] Parsing
#pragma once

#include <cstddef>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"

namespace periskin {

inline constexpr int kMaxJsonDepth = 128;
inline constexpr std::size_t kMaxJsonBytes = std::size_t{32} << 20;  // 32 MiB (~200 B per value)

// ---- [SECTION] Values --------------------------------------------------------------------------
class JsonValue {
 public:
  enum class Kind { Null, Bool, Number, String, Array, Object };

  Kind kind() const { return kind_; }
  bool is_null() const { return kind_ == Kind::Null; }
  bool is_number() const { return kind_ == Kind::Number; }
  bool is_string() const { return kind_ == Kind::String; }
  bool is_array() const { return kind_ == Kind::Array; }
  bool is_object() const { return kind_ == Kind::Object; }

  // Where the value starts in its file (line and column), and its path from the root
  // ("E1.taxels.items[2].posH"): what an Error about it names.
  SourceLocation where() const;
  std::string path() const;

  // Typed access; a value of another kind throws Error at the value's location.
  bool as_bool() const;
  double as_number() const;  // null reads as NaN (MATLAB's NaN is written as null)
  const std::string& as_string() const;
  const std::vector<JsonValue>& as_array() const;
  // The member `key` of an object; throws Error when absent.
  const JsonValue& at(std::string_view key) const;
  const JsonValue* find(std::string_view key) const;  // nullptr when absent
  std::vector<std::string> keys() const;              // in file order

  // An array of numbers; an array of arrays of numbers (rows), all rows of one length.
  std::vector<double> as_numbers() const;
  std::vector<std::vector<double>> as_matrix() const;
  // Throws Error at this value: "<path>: <what>".
  [[noreturn]] void fail(const std::string& what) const;

 private:
  friend class JsonParser;
  Kind kind_ = Kind::Null;
  bool bool_ = false;
  double number_ = 0;
  std::string string_;
  std::vector<JsonValue> items_;                              // array items, object values
  std::vector<std::string> names_;                            // object keys, parallel to items_
  std::shared_ptr<std::map<std::string, std::size_t, std::less<>>> index_;  // key -> item
  // Where it is: shared by the siblings, so that a large file costs no string per number.
  std::shared_ptr<const std::string> file_, parent_path_;
  std::string key_;  // its member name in an object; empty for an array item
  int position_ = -1;  // its index in an array
  int line_ = 0, column_ = 0;
};

// ---- [SECTION] Parsing -------------------------------------------------------------------------
// Throws Error with file:line:col and the path of the value being read.
JsonValue parse_json(std::string_view text, const std::string& file_name);
JsonValue read_json_file(const std::string& path);

}  // namespace periskin
