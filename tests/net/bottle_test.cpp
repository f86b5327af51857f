// The binary Bottle codec: YARP 3.x layouts on fixtures written here, the 26 real examples of
// bottles.tsv both ways, and the caps that keep a hostile peer from costing memory or time.
#include "net/bottle.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "core/error.h"
#include "trace_replay.h"

namespace periskin::net {
namespace {

std::string bytes(std::initializer_list<int> b) { return testing::byte_string(b); }

TEST(BottleBinary, HomogeneousAndMixedLayoutsAsYarpWritesThem) {
  EXPECT_EQ(encode_binary(Bottle{}), bytes({0, 1, 0, 0, 0, 0, 0, 0}));
  EXPECT_EQ(encode_binary({Value::int32(42)}), bytes({1, 1, 0, 0, 1, 0, 0, 0, 42, 0, 0, 0}));
  EXPECT_EQ(encode_binary({Value::vocab("get"), Value::vocab("axes")}),
            bytes({9, 1, 0, 0, 2, 0, 0, 0, 'g', 'e', 't', 0, 'a', 'x', 'e', 's'}));
  // Mixed: every item carries its tag; strings have no NUL.
  EXPECT_EQ(encode_binary({Value::int32(1), Value::string("ab")}),
            bytes({0, 1, 0, 0, 2, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 4, 0, 0, 0, 2, 0, 0, 0, 'a', 'b'}));
  // A list of lists is never homogeneous at its own level; an empty list is plain LIST.
  EXPECT_EQ(encode_binary({Value::list({})}), bytes({0, 1, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0}));
  // float64 is tag 10.
  EXPECT_EQ(encode_binary({Value::float64(1.0)}).substr(0, 4), bytes({10, 1, 0, 0}));
}

TEST(BottleBinary, ReadsFloat64TaggedTwentyAndRoundTripsEveryKind) {
  // Tag 20 as float64 (some later code uses it); written back as 10.
  const std::string twenty = bytes({0, 1, 0, 0, 1, 0, 0, 0, 20, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0xf8, 0x3f});
  const Bottle b = decode_binary(twenty);
  ASSERT_EQ(b.size(), 1u);
  EXPECT_EQ(b[0].kind, Value::Kind::Float64);
  EXPECT_EQ(b[0].real, 1.5);
  EXPECT_EQ(encode_binary(b).substr(0, 4), bytes({10, 1, 0, 0}));

  Value i8;
  i8.kind = Value::Kind::Int8;
  i8.integer = -3;
  Value i16;
  i16.kind = Value::Kind::Int16;
  i16.integer = -300;
  const Bottle all = {Value::int32(-7), Value::int64(-5000000000LL), Value::vocab("ok"), Value::float32(0.25f),
                      Value::float64(-1e300), Value::string("with \"quote\" and \n"), Value::blob(bytes({0, 255, 7})),
                      i8, i16, Value::list({Value::list({}), Value::string("deep")}),
                      Value::dict({Value::list({Value::string("a"), Value::int32(1)})})};
  EXPECT_EQ(decode_binary(encode_binary(all)), all);
}

TEST(BottleBinary, TruncationBadTagsAndTrailingBytesAreErrorsWithTheOffset) {
  const std::string good = encode_binary({Value::string("hello"), Value::int32(3)});
  for (std::size_t cut = 0; cut < good.size(); ++cut) {
    EXPECT_THROW(decode_binary(good.substr(0, cut)), Error) << cut;
  }
  try {
    decode_binary(bytes({0, 1, 0, 0, 1, 0, 0, 0, 99, 0, 0, 0}));
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.where().column, 9);  // the item's tag
    EXPECT_EQ(e.where().field, "item tag");
  }
  EXPECT_THROW(decode_binary(good + "x"), Error);
  EXPECT_THROW(decode_binary(bytes({5, 0, 0, 0, 0, 0, 0, 0})), Error);  // not a LIST tag
}

TEST(BottleBinary, CountsThatLieAndDeepNestingAreCapped) {
  // A count of 2^31-1 items in 12 bytes must fail at once, not reserve.
  EXPECT_THROW(decode_binary(bytes({1, 1, 0, 0, 0xff, 0xff, 0xff, 0x7f, 1, 0, 0, 0})), Error);
  EXPECT_THROW(decode_binary(bytes({4, 1, 0, 0, 1, 0, 0, 0, 0xff, 0xff, 0xff, 0x7f})), Error);
  // 100 nested lists: beyond the depth cap of 32.
  std::string deep = bytes({0, 1, 0, 0, 1, 0, 0, 0});
  for (int i = 0; i < 100; ++i) deep += bytes({0, 1, 0, 0, 1, 0, 0, 0});
  deep += bytes({0, 1, 0, 0, 0, 0, 0, 0});
  try {
    decode_binary(deep);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.where().field, "depth");
  }
  DecodeLimits few;
  few.max_values = 3;
  EXPECT_THROW(decode_binary(encode_binary({Value::int32(1), Value::int32(2), Value::int32(3), Value::int32(4)}), few),
               Error);
}

TEST(BottleBinary, ExtentFindsTheEndOfAReplyOrAsksForMore) {
  const std::string b = encode_binary({Value::vocab("ok"), Value::string("x")});
  const std::string stream = b + "YA";
  const auto* p = reinterpret_cast<const std::uint8_t*>(stream.data());
  EXPECT_EQ(binary_extent(std::span(p, stream.size())), b.size());
  for (std::size_t n = 0; n < b.size(); ++n) EXPECT_EQ(binary_extent(std::span(p, n)), 0u) << n;
  EXPECT_THROW(binary_extent(std::span(reinterpret_cast<const std::uint8_t*>("\x00\x01\x00\x00\x01\x00\x00\x00\x63\x00\x00\x00"), 12)),
               Error);
}

TEST(BottleBinary, NumberVectorFastPathAcceptsNumbersOnly) {
  const std::vector<double> v = {0, 1.5, -2.25, 255};
  const std::string vec = encode_float64_vector(v);
  std::vector<double> out;
  auto span_of = [](const std::string& s) { return std::span(reinterpret_cast<const std::uint8_t*>(s.data()), s.size()); };
  ASSERT_TRUE(decode_number_vector(span_of(vec), out));
  EXPECT_EQ(out, v);
  ASSERT_TRUE(decode_number_vector(span_of(encode_binary({Value::int32(3), Value::float64(0.5)})), out));
  EXPECT_EQ(out, (std::vector<double>{3, 0.5}));
  ASSERT_TRUE(decode_number_vector(span_of(encode_binary({Value::int32(3), Value::int32(-4)})), out));
  EXPECT_EQ(out, (std::vector<double>{3, -4}));
  EXPECT_FALSE(decode_number_vector(span_of(encode_binary({Value::string("x")})), out));
  EXPECT_FALSE(decode_number_vector(span_of(vec.substr(0, vec.size() - 1)), out));
  EXPECT_FALSE(decode_number_vector(span_of(vec + "z"), out));
  EXPECT_FALSE(decode_number_vector(span_of(vec), out, 3));  // more than max_count
}

// ---- bottles.tsv: the 26 Bottles a real yarp::os::Port wrote -------------------------------

struct Row {
  std::string text, bytes, note;
};

std::vector<Row> rows() {
  std::vector<Row> out;
  const auto p = testing::yarp_reference("bottles.tsv");
  if (p.empty()) return out;
  std::ifstream in(p);
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] == '#') continue;
    std::istringstream cols(line);
    Row r;
    std::string hex, b;
    std::getline(cols, r.text, '\t');
    std::getline(cols, hex, '\t');
    std::getline(cols, r.note, '\t');
    std::istringstream hs(hex);
    while (hs >> b) r.bytes.push_back(static_cast<char>(std::stoi(b, nullptr, 16)));
    out.push_back(r);
  }
  return out;
}

TEST(BottleTsv, EveryRowDecodesPrintsAndEncodesBackToTheSameBytes) {
  PERISKIN_REQUIRE_TRACE(tsv, "bottles.tsv");
  const auto all = rows();
  ASSERT_EQ(all.size(), 26u);
  for (const Row& r : all) {
    const Bottle b = decode_binary(r.bytes);
    EXPECT_EQ(encode_binary(b), r.bytes) << r.note;
    EXPECT_EQ(to_text(b), r.text) << r.note;
  }
}

TEST(BottleTsv, TextThatParsesUnambiguouslyEncodesToTheRecordedBytes) {
  PERISKIN_REQUIRE_TRACE(tsv, "bottles.tsv");
  // The text form loses float32 (printed like float64) and dicts (printed like lists); the
  // other rows go text -> Bottle -> bytes exactly.
  int checked = 0;
  for (const Row& r : rows()) {
    const Bottle b = decode_binary(r.bytes);
    bool lossy = false;
    std::function<void(const Bottle&)> scan = [&](const Bottle& x) {
      for (const Value& v : x) {
        if (v.kind == Value::Kind::Float32 || v.kind == Value::Kind::Dict) lossy = true;
        if (v.is_list()) scan(v.items);
      }
    };
    scan(b);
    if (lossy) continue;
    EXPECT_EQ(encode_binary(parse_text(r.text)), r.bytes) << r.note;
    ++checked;
  }
  EXPECT_EQ(checked, 23);
}

}  // namespace
}  // namespace periskin::net
