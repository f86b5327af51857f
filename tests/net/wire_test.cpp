// Framing: headers, messages, PortCommands, acks, and the streaming decoder on any split.
#include "net/wire.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "net/bottle.h"
#include "trace_replay.h"

namespace periskin::net {
namespace {

std::string bytes(std::initializer_list<int> b) { return testing::byte_string(b); }

TEST(Wire, HeadersAndCommandsAreTheDocumentedBytes) {
  EXPECT_EQ(encode_header(Carrier::Tcp), bytes({'Y', 'A', 0xe4, 0x1e, 0, 0, 'R', 'P'}));
  EXPECT_EQ(encode_header(Carrier::FastTcp), bytes({'Y', 'A', 0x64, 0x1e, 0, 0, 'R', 'P'}));
  EXPECT_EQ(encode_sender_name("/bw:o"), bytes({6, 0, 0, 0, '/', 'b', 'w', ':', 'o', 0}));
  EXPECT_EQ(encode_ack(), bytes({'Y', 'A', 0, 0, 0, 0, 'R', 'P'}));
  EXPECT_EQ(encode_port_command(PortCommand::quit()), bytes({2, 0, 0, 0, '~', 0, 0, 1, 'q', 0}));
  EXPECT_EQ(encode_port_command(PortCommand::reverse()), bytes({0, 0, 0, 0, '~', 'r', 0, 1}));
  EXPECT_EQ(encode_port_command(PortCommand::data()), bytes({0, 0, 0, 0, '~', 'D', 0, 1}));
  EXPECT_EQ(stamp_envelope(180, 1797090313.34482), "180 1797090313.34482");
  const std::string cmd = encode_port_command(PortCommand::data("3 1.5"));
  EXPECT_EQ(cmd, bytes({8, 0, 0, 0, '~', 0, 0, 1, 'D', ' ', '3', ' ', '1', '.', '5', 0}));
}

TEST(Wire, AVectorTravelsInThreeBlocksAndABottleInTwo) {
  const std::vector<double> v = {1, 2};
  const std::string m = encode_vector_message(v, PortCommand::data("1 2.5"));
  // YA 10 RP, 3 blocks, 1 reply length; lengths 16 (command), 8 (header), 16 (doubles), 0.
  EXPECT_EQ(m.substr(0, 10), bytes({'Y', 'A', 10, 0, 0, 0, 'R', 'P', 3, 1}));
  EXPECT_EQ(m.substr(18, 16), bytes({16, 0, 0, 0, 8, 0, 0, 0, 16, 0, 0, 0, 0, 0, 0, 0}));
  const std::string b = encode_bottle_message(encode_binary({Value::int32(1)}));
  EXPECT_EQ(b[8], 2);
}

TEST(Wire, DecoderYieldsTheSameEventsWhateverTheSplit) {
  std::string stream = encode_header(Carrier::Tcp) + encode_sender_name("/writer");
  const std::vector<double> v = {0.5, -1};
  stream += encode_vector_message(v, PortCommand::data("7 12.5"));
  stream += encode_bottle_message(encode_binary({Value::string("hi")}));
  stream += encode_ack();
  for (std::size_t chunk : {std::size_t(1), std::size_t(3), std::size_t(7), stream.size()}) {
    WireDecoder d(WireDecoder::Role::Accepting);
    std::vector<WireEvent> events;
    for (std::size_t i = 0; i < stream.size(); i += chunk) {
      d.feed(std::string_view(stream).substr(i, chunk));
      while (auto e = d.next()) events.push_back(*e);
    }
    ASSERT_EQ(events.size(), 4u) << chunk;
    EXPECT_EQ(events[0].kind, WireEvent::Kind::Header);
    EXPECT_EQ(events[0].sender, "/writer");
    EXPECT_EQ(events[0].carrier, Carrier::Tcp);
    EXPECT_EQ(events[1].command.envelope(), "7 12.5");
    EXPECT_EQ(decode_binary(events[1].content), (Bottle{Value::float64(0.5), Value::float64(-1)}));
    EXPECT_EQ(to_text(decode_binary(events[2].content)), "hi");
    EXPECT_EQ(events[3].kind, WireEvent::Kind::Ack);
    EXPECT_EQ(d.pending_bytes(), 0u);
  }
}

TEST(Wire, RepliesAreFoundByTheirOwnLength) {
  WireDecoder d(WireDecoder::Role::Connecting);
  d.feed(encode_header_reply(10002));
  ASSERT_EQ(d.next()->port, 10002);
  const std::string reply = encode_binary({Value::vocab("ok")});
  d.expect_reply();
  d.feed(reply.substr(0, 5));
  EXPECT_FALSE(d.next());
  d.feed(reply.substr(5) + encode_ack());
  auto r = d.next();
  ASSERT_TRUE(r);
  EXPECT_EQ(r->kind, WireEvent::Kind::Reply);
  EXPECT_EQ(r->content, reply);
  EXPECT_EQ(d.next()->kind, WireEvent::Kind::Ack);
  // yarpserver's text on a binary connection, and a peer with no reply at all.
  d.expect_reply();
  d.feed("port\r\nerror -2 port not known\r\n*** end of message\r\n" + encode_ack());
  r = d.next();
  ASSERT_TRUE(r);
  EXPECT_TRUE(r->reply_is_text);
  EXPECT_EQ(d.next()->kind, WireEvent::Kind::Ack);
  d.expect_reply();
  d.feed(encode_ack());
  r = d.next();
  ASSERT_TRUE(r);
  EXPECT_TRUE(r->content.empty());
  EXPECT_EQ(d.next()->kind, WireEvent::Kind::Ack);
}

TEST(Wire, GarbageAndOversizedFramesAreErrorsNotAllocations) {
  {
    WireDecoder d(WireDecoder::Role::Accepting);
    d.feed(std::string("GET / HTTP/1.1\r\n"));
    EXPECT_THROW(d.next(), Error);
  }
  {
    WireDecoder d(WireDecoder::Role::Accepting);
    d.feed(bytes({'Y', 'A', 0x61, 0x1e, 0, 0, 'R', 'P'}));  // 7777+0: not tcp
    EXPECT_THROW(d.next(), Error);
  }
  {
    // A message that announces 2 GiB: refused from its index, before any of it arrives.
    WireLimits small;
    small.max_message_bytes = 1 << 20;
    WireDecoder d(WireDecoder::Role::Connecting, small);
    d.feed(encode_header_reply(1));
    d.next();
    d.feed(bytes({'Y', 'A', 10, 0, 0, 0, 'R', 'P', 1, 1, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff,
                  0xff, 0x7f, 0, 0, 0, 0}));
    try {
      d.next();
      FAIL();
    } catch (const Error& e) {
      EXPECT_EQ(e.where().field, "message size");
    }
  }
  {
    WireDecoder d(WireDecoder::Role::Accepting);
    d.feed(encode_header(Carrier::FastTcp));
    d.feed(bytes({0xff, 0xff, 0xff, 0x7f}));  // a 2 GiB sender name
    EXPECT_THROW(d.next(), Error);
  }
}

}  // namespace
}  // namespace periskin::net
