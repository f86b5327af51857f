// One binary connection, and the text_ack admin client.
#include "net/connection.h"

namespace periskin::net {

// ---- [SECTION] Connection ------------------------------------------------------------------

Connection Connection::open(Socket socket, const std::string& sender, Carrier carrier, Duration timeout,
                            WireLimits limits) {
  Connection c(Stream(std::move(socket)), WireDecoder::Role::Connecting, limits);
  c.carrier_ = carrier;
  c.stream_.write(encode_header(carrier) + encode_sender_name(sender), timeout);
  const WireEvent e = c.next_event(Clock::now() + timeout);
  if (e.kind != WireEvent::Kind::HeaderReply) throw NetError(NetError::Reason::Protocol, "no header reply");
  return c;
}

Connection Connection::open(const Endpoint& to, const std::string& sender, Carrier carrier, Duration timeout,
                            WireLimits limits) {
  return open(Socket::connect(to, timeout), sender, carrier, timeout, limits);
}

Connection Connection::accept(Stream stream, std::int32_t own_port, Duration timeout, WireLimits limits) {
  Connection c(std::move(stream), WireDecoder::Role::Accepting, limits);
  const WireEvent e = c.next_event(Clock::now() + timeout);
  if (e.kind != WireEvent::Kind::Header) throw NetError(NetError::Reason::Protocol, "no header");
  c.carrier_ = e.carrier;
  c.peer_name_ = e.sender;
  c.stream_.write(encode_header_reply(own_port), timeout);
  return c;
}

Connection Connection::accept(Socket socket, std::int32_t own_port, Duration timeout, WireLimits limits) {
  return accept(Stream(std::move(socket)), own_port, timeout, limits);
}

std::optional<WireEvent> Connection::next_event_until(Clock::time_point deadline) {
  for (;;) {
    if (auto e = decoder_.next()) return e;
    const auto left = std::chrono::duration_cast<Duration>(deadline - Clock::now());
    if (left.count() <= 0) return std::nullopt;
    std::string bytes;
    try {
      bytes = stream_.read_available(64 * 1024, left);
    } catch (const NetError& err) {
      if (err.reason() == NetError::Reason::Timeout) return std::nullopt;
      throw;
    }
    if (bytes.empty()) {
      mid_message_ = decoder_.pending_bytes() > 0;
      throw NetError(NetError::Reason::Closed, mid_message_ ? "the peer closed the connection in the middle of a message"
                                                            : "the peer closed the connection");
    }
    decoder_.feed(bytes);
  }
}

WireEvent Connection::next_event(Clock::time_point deadline) {
  auto e = next_event_until(deadline);
  if (!e) throw NetError(NetError::Reason::Timeout, "no answer from the peer in time");
  return *e;
}

void Connection::write_message(std::string_view message, Duration timeout) {
  const auto deadline = Clock::now() + timeout;
  stream_.socket().write_all(message, deadline);
  if (!carrier_acks(carrier_)) return;
  const WireEvent e = next_event(deadline);
  if (e.kind != WireEvent::Kind::Ack) throw NetError(NetError::Reason::Protocol, "expected an acknowledgement");
}

WireEvent Connection::request(const Bottle& request, Duration timeout) {
  const auto deadline = Clock::now() + timeout;
  stream_.socket().write_all(encode_bottle_message(encode_binary(request), PortCommand::data_with_reply()), deadline);
  decoder_.expect_reply();
  WireEvent reply = next_event(deadline);
  if (reply.kind != WireEvent::Kind::Reply) throw NetError(NetError::Reason::Protocol, "expected a reply");
  if (carrier_acks(carrier_)) {
    const WireEvent ack = next_event(deadline);
    if (ack.kind != WireEvent::Kind::Ack) throw NetError(NetError::Reason::Protocol, "expected an acknowledgement");
  }
  return reply;
}

void Connection::reverse(Duration timeout) {
  const std::string cmd = encode_port_command(PortCommand::reverse());
  const std::string_view blocks[] = {cmd};
  write_message(encode_message(blocks), timeout);
}

std::optional<WireEvent> Connection::read_message(Duration timeout) {
  auto e = next_event_until(Clock::now() + timeout);
  if (e && e->kind != WireEvent::Kind::Message) {
    throw NetError(NetError::Reason::Protocol, "expected a message, got an acknowledgement or reply");
  }
  return e;
}

void Connection::finish(std::string_view reply, Duration timeout) {
  std::string out(reply);
  if (carrier_acks(carrier_)) out += encode_ack();
  if (!out.empty()) stream_.write(out, timeout);
}

void Connection::quit(Duration timeout) {
  const std::string cmd = encode_port_command(PortCommand::quit());
  const std::string_view blocks[] = {cmd};
  write_message(encode_message(blocks), timeout);
  close();
}

// ---- [SECTION] Admin client ----------------------------------------------------------------

Bottle admin_request(const Endpoint& to, const Bottle& request, Duration timeout, const std::string& client_name) {
  Stream s(Socket::connect(to, timeout));
  s.write("CONNACK " + client_name + "\r\n", timeout);
  const std::string welcome = s.read_line(timeout);
  if (welcome.rfind("Welcome", 0) != 0) {
    throw NetError(NetError::Reason::Protocol, to.to_string() + " answered '" + welcome + "' to CONNACK");
  }
  s.write("a\r\n" + to_text(request) + "\r\n", timeout);
  const std::string reply = s.read_line(timeout);
  const std::string ack = s.read_line(timeout);
  if (ack != "<ACK>") throw NetError(NetError::Reason::Protocol, to.to_string() + ": expected <ACK>, got '" + ack + "'");
  s.socket().shutdown_write();
  return parse_text(reply, "admin reply from " + to.to_string());
}

TextRpcClient::TextRpcClient(const Endpoint& to, const std::string& name, Duration timeout)
    : stream_(Socket::connect(to, timeout)), timeout_(timeout) {
  stream_.write("CONNACK " + name + "\n", timeout_);
  const std::string welcome = stream_.read_line(timeout_);
  if (welcome.rfind("Welcome", 0) != 0) {
    throw NetError(NetError::Reason::Protocol, to.to_string() + " answered '" + welcome + "' to CONNACK");
  }
}

std::string TextRpcClient::request(const std::string& bottle_text) {
  stream_.write("d\n" + bottle_text + "\n", timeout_);
  const std::string reply = stream_.read_line(timeout_);
  const std::string ack = stream_.read_line(timeout_);
  if (ack != "<ACK>") throw NetError(NetError::Reason::Protocol, "expected <ACK>, got '" + ack + "'");
  return reply;
}

void TextRpcClient::quit() {
  stream_.write("q\n", timeout_);
  const std::string ack = stream_.read_line(timeout_);
  if (ack != "<ACK>") throw NetError(NetError::Reason::Protocol, "expected <ACK>, got '" + ack + "'");
  stream_.socket().close();
}

std::string legacy_connect(const Endpoint& to, const std::string& target, Duration timeout,
                           const std::string& client_name) {
  Stream s(Socket::connect(to, timeout));
  s.write("CONNECT " + client_name + "\r\n", timeout);
  const std::string welcome = s.read_line(timeout);
  if (welcome.rfind("Welcome", 0) != 0) {
    throw NetError(NetError::Reason::Protocol, to.to_string() + " answered '" + welcome + "' to CONNECT");
  }
  s.write(target + "\r\n", timeout);
  const std::string answer = s.read_line(timeout);
  s.write("q\r\n", timeout);
  s.at_end(timeout);  // the port closes first
  return answer;
}

}  // namespace periskin::net
