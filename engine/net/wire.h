// The framing of YARP's tcp and fast_tcp carriers: connection headers, messages (index, block
// lengths, blocks), PortCommands and acknowledgements, and a streaming decoder that turns bytes
// as they arrive into those units.
//
// [SECTION] Limits
// [SECTION] Encoding          header, sender name, header reply, message, ack
// [SECTION] PortCommand       the first block of every message ("~D", "~r", "D <envelope>", "q")
// [SECTION] WireDecoder       bytes in any split -> events, with caps
//
// Layouts (../shared/reference/yarp/README.md, all integers little-endian):
//   header        'Y' 'A' int32(7777 + specifier) 'R' 'P'   tcp = 7908 (acks), fast_tcp = 7780
//   sender name   int32(length with NUL) name NUL
//   header reply  'Y' 'A' int32(own port) 'R' 'P'
//   message       'Y' 'A' int32(10) 'R' 'P', nBlocks, nReplies(1), 8 x 0xff,
//                 nBlocks x int32 lengths, int32 reply length (0), the blocks
//   ack           'Y' 'A' int32(0) 'R' 'P'
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace periskin::net {

// ---- [SECTION] Limits ----------------------------------------------------------------------

// Caps on what one peer can make Periskin buffer. A message larger than `max_message_bytes`
// (8 MiB: a 768-slot skin frame is 6 KiB, a 640x480 RGB image 900 KiB) is a protocol error.
struct WireLimits {
  std::size_t max_message_bytes = 8u << 20;
  std::size_t max_blocks = 64;
  std::size_t max_name_bytes = 1024;       // sender names
  std::size_t max_text_reply_bytes = 1u << 20;  // raw text replies (name server on a binary connection)
};

enum class Carrier { Tcp, FastTcp };
const char* carrier_name(Carrier c);  // "tcp", "fast_tcp"
bool carrier_acks(Carrier c);         // tcp acknowledges every message; fast_tcp never does

// ---- [SECTION] Encoding --------------------------------------------------------------------

std::string encode_header(Carrier c);
std::string encode_sender_name(std::string_view name);
std::string encode_header_reply(std::int32_t own_port);
std::string encode_ack();

// One message made of the given blocks (the first is the PortCommand). The split into blocks
// carries no meaning to a receiver; YARP sends a Bottle as one block after the command and a
// Vector as two (its 8-byte header, then the doubles).
std::string encode_message(std::span<const std::string_view> blocks);

// ---- [SECTION] PortCommand -----------------------------------------------------------------

struct PortCommand {
  char key = 'D';        // 'D' data, 'd' data with reply, 'r' reverse, 'a' admin, 'q' quit, '/' ...
  std::string text;      // the whole text for the text form ("D 3 1797090462.36413", "q", "/r2")

  // The envelope of a data command ("3 1797090462.36413"), empty when there is none.
  std::string envelope() const;

  static PortCommand data(std::string envelope = {});  // "~D" or "D <envelope>"
  static PortCommand data_with_reply();                // "~d"
  static PortCommand reverse();                        // "~r"
  static PortCommand quit();                           // text "q"
};

// 8 bytes for a one-character command, else int32 len, '~', 0, 0, 1, then len bytes of text + NUL.
std::string encode_port_command(const PortCommand& c);

// Parses the PortCommand at the start of a message payload; sets `length` to its size.
// Throws Error (field "port command") when malformed.
PortCommand decode_port_command(std::span<const std::uint8_t> payload, std::size_t& length);

// The envelope text of a yarp::os::Stamp: "%d %.15g" of the sequence number and the time.
std::string stamp_envelope(std::int32_t sequence, double time);

// A whole data message for a Bottle or a Vector of doubles, split as YARP splits them.
std::string encode_bottle_message(std::string_view bottle_bytes, const PortCommand& command = PortCommand::data());
std::string encode_vector_message(std::span<const double> values, const PortCommand& command = PortCommand::data());

// ---- [SECTION] WireDecoder -----------------------------------------------------------------

struct WireEvent {
  enum class Kind {
    Header,       // the connecting side's header and sender name (read by the accepting side)
    HeaderReply,  // the accepting side's 'YA' <port> 'RP' (read by the connecting side)
    Message,      // a message: its PortCommand and the content that follows it
    Ack,          // 'YA' 0 0 0 0 'RP'
    Reply,        // a raw reply after a "~d" request: a Bottle, or yarpserver's text lines
  };
  Kind kind = Kind::Message;
  Carrier carrier = Carrier::Tcp;  // Header
  std::string sender;              // Header
  std::int32_t port = 0;           // HeaderReply
  PortCommand command;             // Message
  std::string content;             // Message: the bytes after the PortCommand; Reply: the reply bytes
  bool reply_is_text = false;      // Reply: yarpserver's "... *** end of message\r\n" text
};

// Feed it bytes in any split; take events out in order. Malformed input throws Error (field
// names the unit; column is the byte offset in the stream) and the decoder is then unusable.
class WireDecoder {
 public:
  enum class Role { Accepting, Connecting };
  explicit WireDecoder(Role role, WireLimits limits = {});

  void feed(std::span<const std::uint8_t> bytes);
  void feed(std::string_view bytes);
  std::optional<WireEvent> next();

  // The next unit is a raw reply (after we sent a "~d" request), not a message or an ack.
  void expect_reply() { ++replies_expected_; }
  // Bytes held that do not yet form a whole unit (a peer that stops mid-frame leaves some).
  std::size_t pending_bytes() const { return buffer_.size() - start_; }
  std::uint64_t stream_offset() const { return consumed_; }

 private:
  std::optional<WireEvent> try_header();
  std::optional<WireEvent> try_unit();
  std::optional<WireEvent> try_reply();
  [[noreturn]] void fail(const std::string& field, const std::string& what) const;
  std::span<const std::uint8_t> view() const;
  void consume(std::size_t n);

  Role role_;
  WireLimits limits_;
  bool header_done_ = false;
  int replies_expected_ = 0;
  std::vector<std::uint8_t> buffer_;
  std::size_t start_ = 0;
  std::uint64_t consumed_ = 0;
};

}  // namespace periskin::net
