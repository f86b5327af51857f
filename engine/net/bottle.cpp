// Bottle values and the YARP 3.x binary form.
//
// [SECTION] Values
// [SECTION] Little-endian primitives
// [SECTION] Encoding
// [SECTION] Decoding (with caps)
// [SECTION] Number vectors (the skin and joint fast path)
#include "net/bottle.h"

#include <algorithm>
#include <bit>
#include <cstring>
#include <limits>

#include "core/error.h"

namespace periskin::net {

// ---- [SECTION] Values ----------------------------------------------------------------------

Value Value::int32(std::int32_t v) {
  Value r;
  r.kind = Kind::Int32;
  r.integer = v;
  return r;
}
Value Value::int64(std::int64_t v) {
  Value r;
  r.kind = Kind::Int64;
  r.integer = v;
  return r;
}
Value Value::float64(double v) {
  Value r;
  r.kind = Kind::Float64;
  r.real = v;
  return r;
}
Value Value::float32(float v) {
  Value r;
  r.kind = Kind::Float32;
  r.real = v;
  return r;
}
Value Value::string(std::string_view s) {
  Value r;
  r.kind = Kind::String;
  r.bytes = std::string(s);
  return r;
}
Value Value::blob(std::string_view b) {
  Value r;
  r.kind = Kind::Blob;
  r.bytes = std::string(b);
  return r;
}
Value Value::vocab(std::string_view chars) {
  Value r;
  r.kind = Kind::Vocab;
  std::uint32_t code = 0;
  for (std::size_t i = 0; i < chars.size() && i < 4; ++i) {
    code |= static_cast<std::uint32_t>(static_cast<unsigned char>(chars[i])) << (8 * i);
  }
  r.integer = static_cast<std::int32_t>(code);
  return r;
}
Value Value::list(Bottle items) {
  Value r;
  r.kind = Kind::List;
  r.items = std::move(items);
  return r;
}
Value Value::dict(Bottle key_value_lists) {
  Value r;
  r.kind = Kind::Dict;
  r.items = std::move(key_value_lists);
  return r;
}

bool Value::is_integer() const {
  return kind == Kind::Int8 || kind == Kind::Int16 || kind == Kind::Int32 || kind == Kind::Int64;
}

double Value::as_double() const {
  if (is_integer()) return static_cast<double>(integer);
  if (is_real()) return real;
  return 0;
}

std::string Value::vocab_text() const {
  if (kind != Kind::Vocab) return {};
  std::string s;
  const auto code = static_cast<std::uint32_t>(integer);
  for (int i = 0; i < 4; ++i) {
    const char c = static_cast<char>((code >> (8 * i)) & 0xff);
    if (c == 0) break;
    s += c;
  }
  return s;
}

bool operator==(const Value& a, const Value& b) {
  if (a.kind != b.kind) return false;
  switch (a.kind) {
    case Value::Kind::Float32:
    case Value::Kind::Float64:
      // Bitwise, so that NaN payloads and signed zeros round-trip visibly.
      return std::bit_cast<std::uint64_t>(a.real) == std::bit_cast<std::uint64_t>(b.real);
    case Value::Kind::String:
    case Value::Kind::Blob:
      return a.bytes == b.bytes;
    case Value::Kind::List:
    case Value::Kind::Dict:
      return a.items == b.items;
    default:
      return a.integer == b.integer;
  }
}

// ---- [SECTION] Little-endian primitives ----------------------------------------------------

namespace {

void put_u32(std::string& out, std::uint32_t v) {
  const char b[4] = {static_cast<char>(v), static_cast<char>(v >> 8), static_cast<char>(v >> 16),
                     static_cast<char>(v >> 24)};
  out.append(b, 4);
}
void put_i32(std::string& out, std::int32_t v) { put_u32(out, static_cast<std::uint32_t>(v)); }
void put_u64(std::string& out, std::uint64_t v) {
  put_u32(out, static_cast<std::uint32_t>(v));
  put_u32(out, static_cast<std::uint32_t>(v >> 32));
}

std::uint32_t get_u32(const std::uint8_t* p) {
  return static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 |
         static_cast<std::uint32_t>(p[2]) << 16 | static_cast<std::uint32_t>(p[3]) << 24;
}
std::uint64_t get_u64(const std::uint8_t* p) {
  return static_cast<std::uint64_t>(get_u32(p)) | static_cast<std::uint64_t>(get_u32(p + 4)) << 32;
}

bool is_primitive_tag(std::int32_t t) {
  switch (t) {
    case tag::kInt8:
    case tag::kInt16:
    case tag::kInt32:
    case tag::kInt64:
    case tag::kVocab:
    case tag::kFloat32:
    case tag::kFloat64:
    case tag::kFloat64Alt:
    case tag::kString:
    case tag::kBlob:
      return true;
    default:
      return false;
  }
}

// ---- [SECTION] Encoding --------------------------------------------------------------------

std::int32_t primitive_tag(const Value& v) {
  switch (v.kind) {
    case Value::Kind::Int8: return tag::kInt8;
    case Value::Kind::Int16: return tag::kInt16;
    case Value::Kind::Int32: return tag::kInt32;
    case Value::Kind::Int64: return tag::kInt64;
    case Value::Kind::Vocab: return tag::kVocab;
    case Value::Kind::Float32: return tag::kFloat32;
    case Value::Kind::Float64: return tag::kFloat64;
    case Value::Kind::String: return tag::kString;
    case Value::Kind::Blob: return tag::kBlob;
    default: return 0;
  }
}

// The common primitive tag of the items, or 0 when they differ, are lists, or there are none
// (YARP writes an empty list as plain LIST and never makes lists "homogeneous").
std::int32_t common_tag(const Bottle& items) {
  if (items.empty()) return 0;
  const std::int32_t first = primitive_tag(items.front());
  if (first == 0) return 0;
  for (const Value& v : items) {
    if (primitive_tag(v) != first) return 0;
  }
  return first;
}

std::int32_t item_tag(const Value& v) {
  if (v.kind == Value::Kind::List) return tag::kList | common_tag(v.items);
  if (v.kind == Value::Kind::Dict) return tag::kList | tag::kDict;
  return primitive_tag(v);
}

void encode_items(const Bottle& items, std::int32_t sub, std::string& out);

void encode_body(const Value& v, std::string& out) {
  switch (v.kind) {
    case Value::Kind::Int8: out.push_back(static_cast<char>(v.integer)); break;
    case Value::Kind::Int16:
      out.push_back(static_cast<char>(v.integer));
      out.push_back(static_cast<char>(v.integer >> 8));
      break;
    case Value::Kind::Int32:
    case Value::Kind::Vocab: put_i32(out, static_cast<std::int32_t>(v.integer)); break;
    case Value::Kind::Int64: put_u64(out, static_cast<std::uint64_t>(v.integer)); break;
    case Value::Kind::Float32:
      put_u32(out, std::bit_cast<std::uint32_t>(static_cast<float>(v.real)));
      break;
    case Value::Kind::Float64: put_u64(out, std::bit_cast<std::uint64_t>(v.real)); break;
    case Value::Kind::String:
    case Value::Kind::Blob:
      put_i32(out, static_cast<std::int32_t>(v.bytes.size()));
      out += v.bytes;
      break;
    case Value::Kind::List: encode_items(v.items, common_tag(v.items), out); break;
    case Value::Kind::Dict: encode_binary(v.items, out); break;
  }
}

void encode_items(const Bottle& items, std::int32_t sub, std::string& out) {
  put_i32(out, static_cast<std::int32_t>(items.size()));
  for (const Value& v : items) {
    if (sub == 0) put_i32(out, item_tag(v));
    encode_body(v, out);
  }
}

}  // namespace

void encode_binary(const Bottle& b, std::string& out) {
  const std::int32_t sub = common_tag(b);
  put_i32(out, tag::kList | sub);
  encode_items(b, sub, out);
}

std::string encode_binary(const Bottle& b) {
  std::string out;
  encode_binary(b, out);
  return out;
}

std::string encode_float64_vector(std::span<const double> v) {
  std::string out;
  out.reserve(8 + 8 * v.size());
  put_i32(out, tag::kList | tag::kFloat64);
  put_i32(out, static_cast<std::int32_t>(v.size()));
  if constexpr (std::endian::native == std::endian::little) {
    out.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(double));
  } else {
    for (double d : v) put_u64(out, std::bit_cast<std::uint64_t>(d));
  }
  return out;
}

// ---- [SECTION] Decoding (with caps) --------------------------------------------------------

namespace {

// Thrown (and caught inside this file) when a stream holds only part of a Bottle.
struct NeedMoreBytes {};

class BinaryReader {
 public:
  BinaryReader(std::span<const std::uint8_t> data, const DecodeLimits& limits, bool partial_ok = false)
      : data_(data), limits_(limits), partial_ok_(partial_ok) {}

  std::size_t position() const { return pos_; }

  Bottle top_level(int depth) {
    const std::size_t at = pos_;
    const std::int32_t t = i32("bottle tag");
    if ((t & tag::kList) == 0 || (t & ~(tag::kList | 0xff)) != 0) {
      fail(at, "bottle tag", "not a Bottle tag (" + std::to_string(t) + ")");
    }
    const std::int32_t sub = t & 0xff;
    if (sub != 0 && !is_primitive_tag(sub)) {
      fail(at, "bottle tag", "unknown item tag " + std::to_string(sub));
    }
    return items(sub, depth);
  }

 private:
  [[noreturn]] void fail(std::size_t at, const std::string& field, const std::string& what) const {
    throw Error(what, SourceLocation("bottle", 0, static_cast<int>(at) + 1, field));
  }

  void need(std::size_t n, const char* field) const {
    if (data_.size() - pos_ < n && partial_ok_) throw NeedMoreBytes{};
    if (data_.size() - pos_ < n) fail(pos_, field, "truncated (" + std::to_string(n) + " more bytes needed)");
  }
  std::int32_t i32(const char* field) {
    need(4, field);
    const auto v = static_cast<std::int32_t>(get_u32(data_.data() + pos_));
    pos_ += 4;
    return v;
  }

  void count_value(std::size_t at) {
    if (++values_ > limits_.max_values) {
      fail(at, "values", "more than " + std::to_string(limits_.max_values) + " values");
    }
  }

  Bottle items(std::int32_t sub, int depth) {
    if (depth > limits_.max_depth) {
      fail(pos_, "depth", "nested deeper than " + std::to_string(limits_.max_depth));
    }
    const std::size_t at = pos_;
    const std::int32_t n = i32("count");
    // Every item takes at least one byte: a count larger than what is left is a lie, and
    // must not be trusted for a reservation.
    const std::size_t left = data_.size() - pos_;
    if (n < 0 || (!partial_ok_ && static_cast<std::size_t>(n) > left)) {
      fail(at, "count", "bad count " + std::to_string(n));
    }
    if (static_cast<std::size_t>(n) > limits_.max_values - values_) {
      fail(at, "values", "more than " + std::to_string(limits_.max_values) + " values");
    }
    Bottle out;
    out.reserve(std::min(static_cast<std::size_t>(n), left));
    for (std::int32_t k = 0; k < n; ++k) {
      const std::size_t item_at = pos_;
      const std::int32_t t = sub != 0 ? sub : i32("item tag");
      count_value(item_at);
      out.push_back(item(t, depth, item_at));
    }
    return out;
  }

  Value item(std::int32_t t, int depth, std::size_t at) {
    Value v;
    switch (t) {
      case tag::kInt8:
        need(1, "int8");
        v.kind = Value::Kind::Int8;
        v.integer = static_cast<std::int8_t>(data_[pos_]);
        pos_ += 1;
        return v;
      case tag::kInt16:
        need(2, "int16");
        v.kind = Value::Kind::Int16;
        v.integer = static_cast<std::int16_t>(data_[pos_] | data_[pos_ + 1] << 8);
        pos_ += 2;
        return v;
      case tag::kInt32:
        v.kind = Value::Kind::Int32;
        v.integer = i32("int32");
        return v;
      case tag::kVocab:
        v.kind = Value::Kind::Vocab;
        v.integer = i32("vocab");
        return v;
      case tag::kInt64:
        need(8, "int64");
        v.kind = Value::Kind::Int64;
        v.integer = static_cast<std::int64_t>(get_u64(data_.data() + pos_));
        pos_ += 8;
        return v;
      case tag::kFloat32:
        need(4, "float32");
        v.kind = Value::Kind::Float32;
        v.real = std::bit_cast<float>(get_u32(data_.data() + pos_));
        pos_ += 4;
        return v;
      case tag::kFloat64:
      case tag::kFloat64Alt:
        need(8, "float64");
        v.kind = Value::Kind::Float64;
        v.real = std::bit_cast<double>(get_u64(data_.data() + pos_));
        pos_ += 8;
        return v;
      case tag::kString:
      case tag::kBlob: {
        const char* field = t == tag::kString ? "string length" : "blob length";
        const std::size_t len_at = pos_;
        const std::int32_t n = i32(field);
        if (n < 0) fail(len_at, field, "bad length " + std::to_string(n));
        need(static_cast<std::size_t>(n), field);
        v.kind = t == tag::kString ? Value::Kind::String : Value::Kind::Blob;
        v.bytes.assign(reinterpret_cast<const char*>(data_.data() + pos_), static_cast<std::size_t>(n));
        pos_ += static_cast<std::size_t>(n);
        return v;
      }
      default:
        break;
    }
    if ((t & tag::kList) != 0 && (t & tag::kDict) != 0 && (t & 0xff) == 0 && (t & ~0x3ff) == 0) {
      v.kind = Value::Kind::Dict;
      v.items = top_level(depth + 1);
      return v;
    }
    if ((t & tag::kList) != 0 && (t & ~(tag::kList | 0xff)) == 0) {
      const std::int32_t sub = t & 0xff;
      if (sub != 0 && !is_primitive_tag(sub)) fail(at, "item tag", "unknown list item tag " + std::to_string(sub));
      v.kind = Value::Kind::List;
      v.items = items(sub, depth + 1);
      return v;
    }
    fail(at, "item tag", "unknown tag " + std::to_string(t));
  }

  std::span<const std::uint8_t> data_;
  DecodeLimits limits_;
  bool partial_ok_ = false;
  std::size_t pos_ = 0;
  std::size_t values_ = 0;
};

}  // namespace

std::size_t binary_extent(std::span<const std::uint8_t> data, const DecodeLimits& limits) {
  BinaryReader r(data, limits, true);
  try {
    r.top_level(0);
  } catch (const NeedMoreBytes&) {
    return 0;
  }
  return r.position();
}

Bottle decode_binary(std::span<const std::uint8_t> data, std::size_t& consumed,
                     const DecodeLimits& limits) {
  BinaryReader r(data, limits);
  Bottle b = r.top_level(0);
  consumed = r.position();
  return b;
}

Bottle decode_binary(std::span<const std::uint8_t> data, const DecodeLimits& limits) {
  std::size_t used = 0;
  Bottle b = decode_binary(data, used, limits);
  if (used != data.size()) {
    throw Error(std::to_string(data.size() - used) + " bytes after the end of the Bottle",
                SourceLocation("bottle", 0, static_cast<int>(used) + 1, "end"));
  }
  return b;
}

Bottle decode_binary(std::string_view data, const DecodeLimits& limits) {
  return decode_binary(std::span(reinterpret_cast<const std::uint8_t*>(data.data()), data.size()), limits);
}

// ---- [SECTION] Number vectors (the skin and joint fast path) -------------------------------

namespace {

bool read_number(const std::uint8_t*& p, const std::uint8_t* end, std::int32_t t, double& out) {
  const auto left = static_cast<std::size_t>(end - p);
  switch (t) {
    case tag::kFloat64:
    case tag::kFloat64Alt:
      if (left < 8) return false;
      out = std::bit_cast<double>(get_u64(p));
      p += 8;
      return true;
    case tag::kInt32:
      if (left < 4) return false;
      out = static_cast<std::int32_t>(get_u32(p));
      p += 4;
      return true;
    case tag::kFloat32:
      if (left < 4) return false;
      out = std::bit_cast<float>(get_u32(p));
      p += 4;
      return true;
    case tag::kInt64:
      if (left < 8) return false;
      out = static_cast<double>(static_cast<std::int64_t>(get_u64(p)));
      p += 8;
      return true;
    case tag::kInt16:
      if (left < 2) return false;
      out = static_cast<std::int16_t>(p[0] | p[1] << 8);
      p += 2;
      return true;
    case tag::kInt8:
      if (left < 1) return false;
      out = static_cast<std::int8_t>(p[0]);
      p += 1;
      return true;
    default:
      return false;
  }
}

}  // namespace

bool decode_number_vector(std::span<const std::uint8_t> data, std::vector<double>& out,
                          std::size_t max_count) {
  if (data.size() < 8) return false;
  const std::uint8_t* p = data.data();
  const std::uint8_t* end = p + data.size();
  const auto t = static_cast<std::int32_t>(get_u32(p));
  const auto n = static_cast<std::int32_t>(get_u32(p + 4));
  p += 8;
  if ((t & ~(tag::kList | 0xff)) != 0 || (t & tag::kList) == 0) return false;
  if (n < 0 || static_cast<std::size_t>(n) > max_count || static_cast<std::size_t>(n) > data.size()) return false;
  const std::int32_t sub = t & 0xff;
  out.resize(static_cast<std::size_t>(n));
  if (sub == tag::kFloat64 || sub == tag::kFloat64Alt) {
    if (static_cast<std::size_t>(end - p) != static_cast<std::size_t>(n) * 8) return false;
    if (n == 0) return true;  // an empty vector's data() may be null, which memcpy must not get
    if constexpr (std::endian::native == std::endian::little) {
      std::memcpy(out.data(), p, static_cast<std::size_t>(n) * 8);
    } else {
      for (std::int32_t i = 0; i < n; ++i) out[static_cast<std::size_t>(i)] = std::bit_cast<double>(get_u64(p + 8 * i));
    }
    return true;
  }
  for (std::int32_t i = 0; i < n; ++i) {
    std::int32_t item = sub;
    if (item == 0) {
      if (end - p < 4) return false;
      item = static_cast<std::int32_t>(get_u32(p));
      p += 4;
    }
    if (!read_number(p, end, item, out[static_cast<std::size_t>(i)])) return false;
  }
  return p == end;
}

}  // namespace periskin::net
