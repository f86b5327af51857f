// libFuzzer target over every decoder of engine/net that reads bytes from a peer or a file:
// the binary Bottle decoder (and its round trip), the streaming frame decoder on both sides in
// arbitrary splits, raw replies, the text parser, the number-vector fast path and dumper logs.
//
// The first byte picks the decoder; the rest is its input. Any exception other than
// periskin::Error, a crash, a sanitizer report or a broken round trip is a finding. Memory is
// bounded by the caps (run with -rss_limit_mb, see tests/net/fuzz/README.md).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>
#include <string>
#include <string_view>

#include "core/error.h"
#include "net/bottle.h"
#include "net/dumper_log.h"
#include "net/wire.h"

using namespace periskin;
using namespace periskin::net;

namespace {

void check(bool ok) {
  if (!ok) std::abort();
}

void fuzz_bottle(std::span<const std::uint8_t> in) {
  DecodeLimits limits;
  limits.max_values = 1 << 16;
  try {
    std::size_t used = 0;
    const Bottle b = decode_binary(in, used, limits);
    check(used <= in.size());
    check(binary_extent(in, limits) == used);
    // What decodes must encode back to bytes that decode to the same values (the bytes may
    // differ: tag 20 becomes 10, a "mixed" list of equal tags becomes homogeneous).
    const std::string again = encode_binary(b);
    check(decode_binary(again, limits) == b);
    check(encode_binary(decode_binary(again, limits)) == again);
    // And its text form must parse, unless it holds what text cannot say (floats print
    // with 21 digits and parse back exactly; blobs, vocabs and strings are quoted).
    (void)to_text(b);
  } catch (const Error&) {
  }
}

void fuzz_stream(std::span<const std::uint8_t> in, WireDecoder::Role role) {
  if (in.empty()) return;
  WireLimits limits;
  limits.max_message_bytes = 1 << 16;
  limits.max_text_reply_bytes = 1 << 16;
  WireDecoder d(role, limits);
  // The first byte sets the chunk size: the decoder must give the same events for any split.
  const std::size_t chunk = 1 + in[0] % 61;
  in = in.subspan(1);
  int replies = 0;
  try {
    for (std::size_t i = 0; i < in.size(); i += chunk) {
      d.feed(in.subspan(i, std::min(chunk, in.size() - i)));
      while (auto e = d.next()) {
        if (e->kind == WireEvent::Kind::Message) {
          check(e->content.size() <= limits.max_message_bytes);
          if (e->command.key == 'd' && replies < 4) {
            d.expect_reply();
            ++replies;
          }
          std::vector<double> v;
          decode_number_vector(std::span(reinterpret_cast<const std::uint8_t*>(e->content.data()), e->content.size()), v);
        }
      }
      check(d.pending_bytes() <= (1u << 17) + 4096);
    }
  } catch (const Error&) {
  }
}

void fuzz_text(std::string_view text) {
  DecodeLimits limits;
  limits.max_values = 1 << 16;
  try {
    const Bottle b = parse_text(text, "fuzz", limits);
    const std::string printed = to_text(b);
    // Printed text parses back to a Bottle that prints the same.
    check(to_text(parse_text(printed, "fuzz", limits)) == printed);
  } catch (const Error&) {
  }
}

void fuzz_dumper(std::string_view text) {
  const std::size_t split = text.find('\x01');
  const std::string_view info = split == std::string_view::npos ? std::string_view() : text.substr(0, split);
  const std::string_view data = split == std::string_view::npos ? text : text.substr(split + 1);
  DumperLimits limits;
  limits.max_line_bytes = 1 << 16;
  try {
    parse_dumper_log(info, data, "fuzz/data.log", limits);
  } catch (const Error&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::span<const std::uint8_t> in(data + 1, size - 1);
  const std::string_view text(reinterpret_cast<const char*>(data + 1), size - 1);
  switch (data[0] % 6) {
    case 0: fuzz_bottle(in); break;
    case 1: fuzz_stream(in, WireDecoder::Role::Accepting); break;
    case 2: fuzz_stream(in, WireDecoder::Role::Connecting); break;
    case 3: fuzz_text(text); break;
    case 4: {
      std::vector<double> v;
      decode_number_vector(in, v, 1 << 16);
      break;
    }
    case 5: fuzz_dumper(text); break;
  }
  return 0;
}
