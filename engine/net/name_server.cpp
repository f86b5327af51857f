// The name server: yarpserver's replies, then the sockets.
//
// [SECTION] NameRegistry
// [SECTION] NameServer: connections (one-shot, text session, binary)
#include "net/name_server.h"

#include <algorithm>
#include <charconv>
#include <sstream>

#include "net/wire.h"

namespace periskin::net {

namespace {

constexpr std::string_view kEnd = "*** end of message\r\n";
constexpr std::size_t kMaxConnections = 64;

std::vector<std::string> split_words(std::string_view line) {
  std::vector<std::string> out;
  std::istringstream in{std::string(line)};
  std::string w;
  while (in >> w) out.push_back(w);
  return out;
}

}  // namespace

// ---- [SECTION] NameRegistry ----------------------------------------------------------------

NameRegistry::NameRegistry(Endpoint own, int first_port)
    : own_(std::move(own)), first_port_(first_port > 0 ? first_port : own_.port + 2) {
  entries_["/root"] = Entry{own_.host, own_.port, "tcp", {}};
  entries_["fallback"] = Entry{"224.2.1.1", own_.port, "mcast", {}};
}

std::size_t NameRegistry::size() const {
  std::lock_guard lock(mutex_);
  return entries_.size();
}

std::string NameRegistry::registration_line(const std::string& name, const Entry& e) const {
  return "registration name " + name + " ip " + e.host + " port " + std::to_string(e.port) + " type " +
         e.carrier + "\r\n";
}

int NameRegistry::allocate_port() const {
  for (int p = first_port_;; ++p) {
    const bool used = std::any_of(entries_.begin(), entries_.end(),
                                  [&](const auto& kv) { return kv.second.port == p && kv.second.carrier != "mcast"; });
    if (!used) return p;
  }
}

std::string NameRegistry::handle(std::string_view line, const std::string& peer_host) {
  const auto w = split_words(line);
  std::lock_guard lock(mutex_);
  if (w.empty()) return std::string(kEnd);
  const std::string& cmd = w[0];
  if (cmd == "query" && w.size() >= 2) {
    auto it = entries_.find(w[1]);
    return (it == entries_.end() ? std::string() : registration_line(it->first, it->second)) + std::string(kEnd);
  }
  if (cmd == "register" && w.size() >= 2) {
    Entry e;
    e.carrier = w.size() > 2 && w[2] != "..." ? w[2] : "tcp";
    e.host = w.size() > 3 && w[3] != "..." ? w[3] : peer_host;
    int port = -1;
    if (w.size() > 4) std::from_chars(w[4].data(), w[4].data() + w[4].size(), port);
    entries_.erase(w[1]);
    e.port = port > 0 ? port : allocate_port();
    entries_[w[1]] = e;
    return registration_line(w[1], e) + std::string(kEnd);
  }
  if (cmd == "unregister" && w.size() >= 2) {
    entries_.erase(w[1]);
    return std::string(kEnd);
  }
  if (cmd == "list") {
    std::string out;
    for (const auto& [name, e] : entries_) out += registration_line(name, e);
    return out + std::string(kEnd);
  }
  if (cmd == "set" && w.size() >= 3) {
    std::vector<std::string> values(w.begin() + 3, w.end());
    std::sort(values.begin(), values.end());
    if (auto it = entries_.find(w[1]); it != entries_.end()) it->second.properties[w[2]] = values;
    std::string out = "port " + w[1] + " property " + w[2] + " =";
    for (const auto& v : values) out += " " + v;
    return out + "\r\n" + std::string(kEnd);
  }
  if (cmd == "announce") return "[ok]\r\n";
  return std::string(kEnd);
}

Bottle NameRegistry::query_bottle(const std::string& name) const {
  Bottle b{Value::string("port")};
  auto it = entries_.find(name);
  if (it == entries_.end()) {
    b.push_back(Value::list({Value::string("error"), Value::int32(-2), Value::string("port not known")}));
    return b;
  }
  b.push_back(Value::list({Value::string("name"), Value::string(name)}));
  b.push_back(Value::list({Value::string("ip"), Value::string(it->second.host)}));
  b.push_back(Value::list({Value::string("port_number"), Value::int32(it->second.port)}));
  b.push_back(Value::list({Value::string("carrier"), Value::string(it->second.carrier)}));
  return b;
}

std::string NameRegistry::handle_binary(const Bottle& command, std::string& bottle_reply,
                                        const std::string& peer_host) {
  bottle_reply.clear();
  std::vector<std::string> words;
  for (const Value& v : command) {
    words.push_back(v.is_string() ? v.bytes : to_text(v));
  }
  const bool bot = !words.empty() && words[0] == "bot";
  if (!bot) {
    std::string line;
    for (const auto& w : words) line += (line.empty() ? "" : " ") + w;
    return handle(line, peer_host);
  }
  words.erase(words.begin());
  std::string line;
  for (const auto& w : words) line += (line.empty() ? "" : " ") + w;
  const std::string cmd = words.empty() ? std::string() : words[0];
  const std::string name = words.size() > 1 ? words[1] : std::string();
  if (cmd == "query") {
    std::lock_guard lock(mutex_);
    bottle_reply = encode_binary(query_bottle(name));
    return {};
  }
  if (cmd == "register" || cmd == "unregister") handle(line, peer_host);
  // yarpserver answers these in text: the query Bottle, one line per item.
  Bottle q;
  {
    std::lock_guard lock(mutex_);
    q = query_bottle(name);
  }
  std::string out;
  for (const Value& v : q) {
    if (v.is_list()) {
      std::string l;
      for (const Value& item : v.items) l += (l.empty() ? "" : " ") + (item.is_string() ? item.bytes : to_text(item));
      out += l + "\r\n";
    } else {
      out += (v.is_string() ? v.bytes : to_text(v)) + "\r\n";
    }
  }
  return out + std::string(kEnd);
}

// ---- [SECTION] NameServer: connections (one-shot, text session, binary) --------------------

NameServer::NameServer(const std::string& host, int port)
    : listener_(Listener::listen(host, port)),
      registry_(Endpoint{host, listener_.port()}),
      inbound_(listener_, kMaxConnections,
               [this](Socket s) { serve_name_connection(std::move(s), registry_, listener_.port(), Duration(10000)); }) {
  inbound_.start();
}

NameServer::~NameServer() { stop(); }

void NameServer::stop() { inbound_.stop(); }

void NameServer::serve(Socket socket) { inbound_.serve_here(std::move(socket)); }

void serve_name_connection(Socket socket, NameRegistry& registry, std::int32_t own_port, Duration idle) {
  const std::string peer = socket.peer_address();
  const std::string peer_host = peer.substr(0, peer.find(':'));
  Stream s(std::move(socket));
  try {
    const std::string first = s.peek(8, idle);
    if (first.rfind("NAME_SER", 0) == 0) {
      const std::string line = s.read_line(idle);
      s.write(registry.handle(line.substr(std::string_view("NAME_SERVER ").size()), peer_host), idle);
      s.at_end(idle);  // the client closes first
    } else if (first.rfind("CONNECT ", 0) == 0) {
      const std::string hello = s.read_line(idle);
      s.write("Welcome " + hello.substr(8) + "\r\n", idle);
      for (;;) {
        const std::string kind = s.read_line(idle);
        if (kind == "q") break;
        const std::string line = s.read_line(idle);
        if (kind == "d") s.write(registry.handle(line, peer_host), idle);
      }
    } else if (first.rfind("YA", 0) == 0) {
      WireDecoder dec(WireDecoder::Role::Accepting);
      bool acks = true;
      bool done = false;
      while (!done) {
        const std::string bytes = s.read_available(64 * 1024, idle);
        if (bytes.empty()) break;
        dec.feed(bytes);
        while (auto e = dec.next()) {
          if (e->kind == WireEvent::Kind::Header) {
            acks = carrier_acks(e->carrier);
            s.write(encode_header_reply(own_port), idle);
          } else if (e->kind == WireEvent::Kind::Message) {
            if (e->command.key == 'd') {
              std::string bottle_reply;
              const std::string text = registry.handle_binary(decode_binary(e->content), bottle_reply, peer_host);
              s.write(bottle_reply.empty() ? text : bottle_reply, idle);
            }
            if (acks) s.write(encode_ack(), idle);
            if (e->command.key == 'q') done = true;
          }
        }
      }
    }
  } catch (const Error&) {
    // A peer that misbehaves or goes silent loses its connection; the server goes on.
  }
}

}  // namespace periskin::net
