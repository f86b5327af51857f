// Framing of the tcp / fast_tcp carriers.
//
// [SECTION] Encoding
// [SECTION] PortCommand
// [SECTION] WireDecoder
#include "net/wire.h"

#include <cstdio>
#include <cstring>

#include "core/error.h"
#include "net/bottle.h"

namespace periskin::net {

namespace {

constexpr std::int32_t kMagicBase = 7777;
constexpr std::int32_t kSpecTcp = 3 | 128;  // tcp family, acks required
constexpr std::int32_t kSpecFastTcp = 3;

void put_i32(std::string& out, std::int32_t v) {
  const auto u = static_cast<std::uint32_t>(v);
  const char b[4] = {static_cast<char>(u), static_cast<char>(u >> 8), static_cast<char>(u >> 16),
                     static_cast<char>(u >> 24)};
  out.append(b, 4);
}

std::int32_t get_i32(const std::uint8_t* p) {
  return static_cast<std::int32_t>(static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 |
                                   static_cast<std::uint32_t>(p[2]) << 16 |
                                   static_cast<std::uint32_t>(p[3]) << 24);
}

std::string ya_rp(std::int32_t n) {
  std::string out = "YA";
  put_i32(out, n);
  out += "RP";
  return out;
}

bool is_ya_rp(const std::uint8_t* p) { return p[0] == 'Y' && p[1] == 'A' && p[6] == 'R' && p[7] == 'P'; }

}  // namespace

const char* carrier_name(Carrier c) { return c == Carrier::Tcp ? "tcp" : "fast_tcp"; }
bool carrier_acks(Carrier c) { return c == Carrier::Tcp; }

// ---- [SECTION] Encoding --------------------------------------------------------------------

std::string encode_header(Carrier c) {
  return ya_rp(kMagicBase + (c == Carrier::Tcp ? kSpecTcp : kSpecFastTcp));
}

std::string encode_sender_name(std::string_view name) {
  std::string out;
  put_i32(out, static_cast<std::int32_t>(name.size() + 1));
  out += name;
  out += '\0';
  return out;
}

std::string encode_header_reply(std::int32_t own_port) { return ya_rp(own_port); }
std::string encode_ack() { return ya_rp(0); }

std::string encode_message(std::span<const std::string_view> blocks) {
  std::size_t total = 0;
  for (auto b : blocks) total += b.size();
  std::string out;
  out.reserve(18 + 4 * (blocks.size() + 1) + total);
  out += ya_rp(10);
  out.push_back(static_cast<char>(blocks.size()));
  out.push_back(1);
  out.append(8, static_cast<char>(0xff));
  for (auto b : blocks) put_i32(out, static_cast<std::int32_t>(b.size()));
  put_i32(out, 0);
  for (auto b : blocks) out += b;
  return out;
}

// ---- [SECTION] PortCommand -----------------------------------------------------------------

std::string PortCommand::envelope() const {
  if (text.size() > 2 && (text[0] == 'D' || text[0] == 'd') && text[1] == ' ') return text.substr(2);
  return {};
}

PortCommand PortCommand::data(std::string envelope) {
  PortCommand c;
  c.key = 'D';
  if (!envelope.empty()) c.text = "D " + envelope;
  return c;
}
PortCommand PortCommand::data_with_reply() { return PortCommand{'d', {}}; }
PortCommand PortCommand::reverse() { return PortCommand{'r', {}}; }
PortCommand PortCommand::quit() { return PortCommand{'q', "q"}; }

std::string encode_port_command(const PortCommand& c) {
  std::string out;
  if (c.text.empty()) {
    put_i32(out, 0);
    out.push_back('~');
    out.push_back(c.key);
    out.push_back(0);
    out.push_back(1);
    return out;
  }
  put_i32(out, static_cast<std::int32_t>(c.text.size() + 1));
  out.push_back('~');
  out.push_back(0);
  out.push_back(0);
  out.push_back(1);
  out += c.text;
  out.push_back(0);
  return out;
}

PortCommand decode_port_command(std::span<const std::uint8_t> payload, std::size_t& length) {
  auto bad = [](const std::string& what) {
    return Error(what, SourceLocation("message", 0, 0, "port command"));
  };
  if (payload.size() < 8 || payload[4] != '~') throw bad("a message must start with a PortCommand");
  PortCommand c;
  if (payload[5] != 0) {
    c.key = static_cast<char>(payload[5]);
    length = 8;
    return c;
  }
  const std::int32_t n = get_i32(payload.data());
  if (n <= 0 || static_cast<std::size_t>(n) > payload.size() - 8) throw bad("bad PortCommand text length");
  const auto* text = reinterpret_cast<const char*>(payload.data() + 8);
  std::size_t len = static_cast<std::size_t>(n);
  if (text[len - 1] == '\0') --len;
  c.text.assign(text, len);
  // An envelope is printable ASCII; YARP truncates it at the first control character.
  for (std::size_t i = 0; i < c.text.size(); ++i) {
    if (static_cast<unsigned char>(c.text[i]) < 0x20) {
      c.text.resize(i);
      break;
    }
  }
  c.key = c.text.empty() ? '\0' : c.text[0];
  length = 8 + static_cast<std::size_t>(n);
  return c;
}

std::string stamp_envelope(std::int32_t sequence, double time) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%d %.15g", sequence, time);
  return buf;
}

std::string encode_bottle_message(std::string_view bottle_bytes, const PortCommand& command) {
  const std::string cmd = encode_port_command(command);
  const std::string_view blocks[] = {cmd, bottle_bytes};
  return encode_message(blocks);
}

std::string encode_vector_message(std::span<const double> values, const PortCommand& command) {
  const std::string cmd = encode_port_command(command);
  const std::string content = encode_float64_vector(values);
  const std::string_view c(content);
  const std::string_view blocks[] = {cmd, c.substr(0, 8), c.substr(8)};
  return encode_message(blocks);
}

// ---- [SECTION] WireDecoder -----------------------------------------------------------------

WireDecoder::WireDecoder(Role role, WireLimits limits) : role_(role), limits_(limits) {}

void WireDecoder::feed(std::span<const std::uint8_t> bytes) {
  // Compact before growing, so that a long stream keeps one small buffer.
  if (start_ > 0 && start_ >= buffer_.size() / 2) {
    buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(start_));
    start_ = 0;
  }
  buffer_.insert(buffer_.end(), bytes.begin(), bytes.end());
}

void WireDecoder::feed(std::string_view bytes) {
  feed(std::span(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()));
}

std::span<const std::uint8_t> WireDecoder::view() const {
  return std::span(buffer_.data() + start_, buffer_.size() - start_);
}

void WireDecoder::consume(std::size_t n) {
  start_ += n;
  consumed_ += n;
  if (start_ == buffer_.size()) {
    buffer_.clear();
    start_ = 0;
  }
}

void WireDecoder::fail(const std::string& field, const std::string& what) const {
  throw Error(what, SourceLocation("stream", 0, static_cast<int>(consumed_ + 1), field));
}

std::optional<WireEvent> WireDecoder::next() {
  if (!header_done_) return try_header();
  if (replies_expected_ > 0) return try_reply();
  return try_unit();
}

std::optional<WireEvent> WireDecoder::try_header() {
  const auto v = view();
  if (v.size() < 8) return std::nullopt;
  if (!is_ya_rp(v.data())) fail("header", "not a YARP tcp/fast_tcp header");
  const std::int32_t n = get_i32(v.data() + 2);
  WireEvent e;
  if (role_ == Role::Connecting) {
    e.kind = WireEvent::Kind::HeaderReply;
    e.port = n;
    consume(8);
    header_done_ = true;
    return e;
  }
  const std::int32_t spec = n - kMagicBase;
  if (spec == kSpecTcp) {
    e.carrier = Carrier::Tcp;
  } else if (spec == kSpecFastTcp) {
    e.carrier = Carrier::FastTcp;
  } else {
    fail("header", "unsupported carrier (specifier " + std::to_string(spec) + "); tcp and fast_tcp are served");
  }
  if (v.size() < 12) return std::nullopt;
  const std::int32_t len = get_i32(v.data() + 8);
  if (len < 1 || static_cast<std::size_t>(len) > limits_.max_name_bytes) {
    fail("sender name", "bad sender name length " + std::to_string(len));
  }
  if (v.size() < 12 + static_cast<std::size_t>(len)) return std::nullopt;
  std::size_t name_len = static_cast<std::size_t>(len);
  const auto* name = reinterpret_cast<const char*>(v.data() + 12);
  if (name[name_len - 1] == '\0') --name_len;
  e.kind = WireEvent::Kind::Header;
  e.sender.assign(name, name_len);
  consume(12 + static_cast<std::size_t>(len));
  header_done_ = true;
  return e;
}

std::optional<WireEvent> WireDecoder::try_unit() {
  const auto v = view();
  if (v.size() < 8) return std::nullopt;
  if (!is_ya_rp(v.data())) fail("message", "expected 'YA' ... 'RP' (a message or an ack)");
  const std::int32_t n = get_i32(v.data() + 2);
  if (n == 0) {
    consume(8);
    return WireEvent{WireEvent::Kind::Ack, {}, {}, 0, {}, {}, false};
  }
  if (n != 10) fail("message", "unknown unit 'YA' " + std::to_string(n) + " 'RP'");
  if (v.size() < 18) return std::nullopt;
  const std::size_t blocks = v[8];
  const std::size_t replies = v[9];
  if (blocks < 1 || blocks > limits_.max_blocks) fail("message index", "bad block count " + std::to_string(blocks));
  if (replies > limits_.max_blocks) fail("message index", "bad reply count " + std::to_string(replies));
  const std::size_t lengths_end = 18 + 4 * (blocks + replies);
  if (v.size() < lengths_end) return std::nullopt;
  std::size_t total = 0;
  for (std::size_t i = 0; i < blocks + replies; ++i) {
    const std::int32_t len = get_i32(v.data() + 18 + 4 * i);
    if (len < 0) fail("block length", "negative block length");
    total += static_cast<std::size_t>(len);
    if (total > limits_.max_message_bytes) {
      fail("message size", "message larger than " + std::to_string(limits_.max_message_bytes) + " bytes");
    }
  }
  if (v.size() < lengths_end + total) return std::nullopt;
  const auto payload = v.subspan(lengths_end, total);
  WireEvent e;
  e.kind = WireEvent::Kind::Message;
  std::size_t cmd_len = 0;
  try {
    e.command = decode_port_command(payload, cmd_len);
  } catch (const Error& err) {
    fail("port command", err.message());
  }
  e.content.assign(reinterpret_cast<const char*>(payload.data() + cmd_len), payload.size() - cmd_len);
  consume(lengths_end + total);
  return e;
}

std::optional<WireEvent> WireDecoder::try_reply() {
  const auto v = view();
  if (v.size() < 4) return std::nullopt;
  WireEvent e;
  e.kind = WireEvent::Kind::Reply;
  // A peer that has no reply (yarp read) sends only the ack: the reply is empty.
  if (v.size() >= 8 && is_ya_rp(v.data()) && get_i32(v.data() + 2) == 0) {
    --replies_expected_;
    return e;
  }
  const bool bottle = v[1] == 0x01 && v[2] == 0 && v[3] == 0;
  if (bottle) {
    DecodeLimits limits;
    limits.max_values = limits_.max_message_bytes;
    std::size_t n = 0;
    try {
      n = binary_extent(v, limits);
    } catch (const Error& err) {
      fail("reply", err.message());
    }
    if (n == 0) {
      if (v.size() > limits_.max_message_bytes) fail("reply", "reply larger than the message cap");
      return std::nullopt;
    }
    e.content.assign(reinterpret_cast<const char*>(v.data()), n);
    consume(n);
    --replies_expected_;
    return e;
  }
  static constexpr std::string_view kEnd = "*** end of message\r\n";
  const std::string_view text(reinterpret_cast<const char*>(v.data()), v.size());
  const std::size_t end = text.find(kEnd);
  if (end == std::string_view::npos) {
    if (v.size() > limits_.max_text_reply_bytes) fail("reply", "text reply without an end line");
    return std::nullopt;
  }
  e.reply_is_text = true;
  e.content = std::string(text.substr(0, end + kEnd.size()));
  consume(end + kEnd.size());
  --replies_expected_;
  return e;
}

}  // namespace periskin::net
