// One binary tcp / fast_tcp connection, on either side, and the text_ack admin client.
//
// [SECTION] Connection     header exchange, messages, acks, replies, reversal, close
// [SECTION] Admin client   what `yarp connect` / `yarp disconnect` send to an output port
//
// Who acks what (../shared/reference/yarp/README.md): on tcp the receiver of every message
// sends 'YA' 0 'RP' after it has processed the message and written any reply; fast_tcp has no
// acks. After "~r" the connecting side becomes the reader of its own connection.
#pragma once

#include <optional>
#include <string>

#include "net/bottle.h"
#include "net/socket.h"
#include "net/wire.h"

namespace periskin::net {

// ---- [SECTION] Connection ------------------------------------------------------------------

class Connection {
 public:
  // The connecting side: sends the header and `sender` name, reads the header reply.
  static Connection open(Socket socket, const std::string& sender, Carrier carrier, Duration timeout,
                         WireLimits limits = {});
  static Connection open(const Endpoint& to, const std::string& sender, Carrier carrier, Duration timeout,
                         WireLimits limits = {});
  // The accepting side: reads the header and sender name, answers with `own_port`.
  static Connection accept(Socket socket, std::int32_t own_port, Duration timeout, WireLimits limits = {});
  // The accepting side when the first bytes were already read (the port server peeks at them).
  static Connection accept(Stream stream, std::int32_t own_port, Duration timeout, WireLimits limits = {});

  Carrier carrier() const { return carrier_; }
  const std::string& peer_name() const { return peer_name_; }  // the sender name (accepting side)
  Socket& socket() { return stream_.socket(); }

  // Writes one encoded message (see wire.h) and, on tcp, waits for its ack.
  void write_message(std::string_view message, Duration timeout);
  // Writes a "~d" request with `request` and returns the raw reply (a Bottle's bytes, empty when
  // the peer has none, or yarpserver's text); on tcp also reads the ack.
  WireEvent request(const Bottle& request, Duration timeout);
  // Sends "~r": from now on the peer writes and we read (and ack on tcp).
  void reverse(Duration timeout);

  // The next message, waiting up to `timeout` (nothing on timeout). Throws NetError Closed when
  // the peer closed (with `mid_message` set when it stopped inside a unit) and Error on garbage.
  std::optional<WireEvent> read_message(Duration timeout);
  // After read_message: writes `reply` (raw, may be empty) and the ack on tcp.
  void finish(std::string_view reply, Duration timeout);

  // Sends "q", waits for its ack on tcp, closes. close() just closes (what `yarp disconnect` does).
  void quit(Duration timeout);
  void close() { stream_.socket().close(); }
  bool closed_mid_message() const { return mid_message_; }

 private:
  Connection(Stream stream, WireDecoder::Role role, WireLimits limits)
      : stream_(std::move(stream)), decoder_(role, limits) {}
  WireEvent next_event(Clock::time_point deadline);
  std::optional<WireEvent> next_event_until(Clock::time_point deadline);

  Stream stream_;
  WireDecoder decoder_;
  Carrier carrier_ = Carrier::Tcp;
  std::string peer_name_;
  bool mid_message_ = false;
};

// ---- [SECTION] Admin client ----------------------------------------------------------------

// One text_ack admin request ("CONNACK <name>", "a", the Bottle in text) to the port at `to`;
// returns the reply Bottle (empty when the port has none to give).
Bottle admin_request(const Endpoint& to, const Bottle& request, Duration timeout,
                     const std::string& client_name = "admin");

// RPC on the text_ack carrier: "CONNACK <name>", then per request "d" and the Bottle in text,
// answered by one reply line and "<ACK>"; "q" ends it.
class TextRpcClient {
 public:
  TextRpcClient(const Endpoint& to, const std::string& name, Duration timeout);
  std::string request(const std::string& bottle_text);  // the reply line
  void quit();

 private:
  Stream stream_;
  Duration timeout_;
};

// The legacy port command on the text carrier: asks the output port at `to` to connect to
// `target` ("/r2"); returns its answer line ("Added connection from /pub:o to /r2").
std::string legacy_connect(const Endpoint& to, const std::string& target, Duration timeout,
                           const std::string& client_name = "/periskin");

}  // namespace periskin::net
