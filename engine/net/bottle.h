// YARP Bottles: the values that travel on YARP ports, and their binary and text forms.
//
// [SECTION] Values       a Bottle is a list of Values (numbers, vocabs, strings, blobs, lists, dicts)
// [SECTION] Limits       caps on what a decoder may allocate for one Bottle
// [SECTION] Binary       YARP 3.x wire form (tags, homogeneous lists), decoding with caps
// [SECTION] Text         the form `yarp read` prints and `yarp write` parses
//
// The binary form follows YARP 3.12.3 as captured in ../shared/reference/yarp/: a top-level
// int32 tag LIST|sub (sub = the items' common primitive tag, else 0 and every item carries its
// own tag), an int32 count, the items. float64 is written with tag 10 and tag 20 is read as
// float64 too (no 3.x tag uses 20). Strings and blobs have an int32 length and no NUL.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace periskin::net {

// ---- [SECTION] Values ----------------------------------------------------------------------

struct Value;
using Bottle = std::vector<Value>;

// The wire tags of YARP 3.x.
namespace tag {
inline constexpr std::int32_t kInt8 = 32;
inline constexpr std::int32_t kInt16 = 64;
inline constexpr std::int32_t kInt32 = 1;
inline constexpr std::int32_t kInt64 = 1 + 16;
inline constexpr std::int32_t kVocab = 1 + 8;
inline constexpr std::int32_t kFloat32 = 128;
inline constexpr std::int32_t kFloat64 = 2 + 8;
inline constexpr std::int32_t kFloat64Alt = 20;  // accepted when reading, never written
inline constexpr std::int32_t kString = 4;
inline constexpr std::int32_t kBlob = 4 + 8;
inline constexpr std::int32_t kList = 256;
inline constexpr std::int32_t kDict = 512;
}  // namespace tag

struct Value {
  enum class Kind : std::uint8_t { Int8, Int16, Int32, Int64, Vocab, Float32, Float64, String, Blob, List, Dict };

  Kind kind = Kind::Int32;
  std::int64_t integer = 0;  // Int8..Int64, Vocab (the four characters, little-endian)
  double real = 0;           // Float32 (rounded to float), Float64
  std::string bytes;         // String, Blob
  Bottle items;              // List; Dict: (key value) lists

  static Value int32(std::int32_t v);
  static Value int64(std::int64_t v);
  static Value float64(double v);
  static Value float32(float v);
  static Value string(std::string_view s);
  static Value blob(std::string_view b);
  static Value vocab(std::string_view chars);  // up to 4 characters, e.g. "get"
  static Value list(Bottle items);
  static Value dict(Bottle key_value_lists);

  bool is_integer() const;
  bool is_real() const { return kind == Kind::Float32 || kind == Kind::Float64; }
  bool is_number() const { return is_integer() || is_real(); }
  bool is_list() const { return kind == Kind::List; }
  bool is_string() const { return kind == Kind::String; }
  // The number as a double (integers converted); 0 for anything else.
  double as_double() const;
  // A vocab's characters ("get"); empty for other kinds.
  std::string vocab_text() const;

  friend bool operator==(const Value& a, const Value& b);
};

// ---- [SECTION] Limits ----------------------------------------------------------------------

// What one decode may cost. A peer controls every count on the wire; these caps keep a
// hostile or broken one from making Periskin allocate without bound or recurse deeply.
struct DecodeLimits {
  std::size_t max_values = 1'000'000;  // values in one Bottle, nested ones included
  int max_depth = 32;                  // nesting of lists and dicts
};

// ---- [SECTION] Binary ----------------------------------------------------------------------

// Appends the YARP 3.x serialization of `b` (a top-level Bottle) to `out`.
void encode_binary(const Bottle& b, std::string& out);
std::string encode_binary(const Bottle& b);

// Decodes one top-level Bottle from the start of `data`. Sets `consumed` to its length
// (tcp replies carry no length, so the decoder is what finds the end). Throws Error with the
// byte offset (as column) and the field on truncation, bad tags, bad counts or exceeded limits.
Bottle decode_binary(std::span<const std::uint8_t> data, std::size_t& consumed,
                     const DecodeLimits& limits = {});
// The length of the top-level Bottle at the start of `data`, or 0 when `data` holds only the
// beginning of one (a stream still arriving). Throws Error when what is there is malformed.
std::size_t binary_extent(std::span<const std::uint8_t> data, const DecodeLimits& limits = {});
// Decodes and requires that the Bottle fills `data` exactly.
Bottle decode_binary(std::span<const std::uint8_t> data, const DecodeLimits& limits = {});
Bottle decode_binary(std::string_view data, const DecodeLimits& limits = {});

// The fast path for the skin and joint ports: a Bottle (or yarp::sig::Vector) made only of
// numbers, written homogeneous (tag LIST|FLOAT64, LIST|INT32...) or mixed. Fills `out` and
// returns true; returns false (and leaves `out` unspecified) when the content is anything else
// or malformed. `max_count` caps the count read from the wire.
bool decode_number_vector(std::span<const std::uint8_t> data, std::vector<double>& out,
                          std::size_t max_count = 1 << 20);

// The serialization of a yarp::sig::Vector (identical to a Bottle of float64).
std::string encode_float64_vector(std::span<const double> v);

// ---- [SECTION] Text ------------------------------------------------------------------------

// YARP's Bottle::toString(): items separated by one space, float64 as %.21g with ".0" added to
// integral values, vocabs as [get], blobs as {0 1 255}, strings quoted when they must be.
std::string to_text(const Bottle& b);
std::string to_text(const Value& v);

// Parses a line as `yarp write` does: numbers (int32, int64 when larger, float64 when they have
// a '.', an exponent, inf or nan), words and "quoted strings" (\" \\ \n \r \t \0 escapes),
// [vocab], {blob bytes}, (nested lists). Throws Error naming `source` and the column.
Bottle parse_text(std::string_view line, const std::string& source = "bottle text",
                  const DecodeLimits& limits = {});

}  // namespace periskin::net
