// A port served by Periskin.
//
// [SECTION] Outputs (one writer thread each)
// [SECTION] Life: listen, register, accept, close
// [SECTION] Inbound binary connections
// [SECTION] Inbound text connections and admin
#include "net/port.h"

#include <algorithm>

#include "net/wire.h"

namespace periskin::net {

namespace {

constexpr std::size_t kMaxErrors = 32;
constexpr std::size_t kMaxInbound = 64;

struct Target {
  Carrier carrier = Carrier::Tcp;
  std::string name;
};

Target parse_target(const std::string& target) {
  Target t;
  t.name = target;
  const std::size_t sep = target.find(":/");
  if (sep != std::string::npos && sep > 0) {
    const std::string carrier = target.substr(0, sep);
    t.name = target.substr(sep + 2);
    if (carrier == "tcp") {
      t.carrier = Carrier::Tcp;
    } else if (carrier == "fast_tcp") {
      t.carrier = Carrier::FastTcp;
    } else {
      throw Error("carrier '" + carrier + "' is not served (tcp, fast_tcp)", SourceLocation("admin", 0, 0, "carrier"));
    }
  }
  if (t.name.empty() || t.name[0] != '/') {
    throw Error("a port name starts with '/': '" + t.name + "'", SourceLocation("admin", 0, 0, "port name"));
  }
  return t;
}

}  // namespace

// ---- [SECTION] Outputs (one writer thread each) --------------------------------------------

struct Port::Output {
  explicit Output(std::size_t capacity) : queue(capacity) {}
  std::string target;
  std::unique_ptr<Connection> connection;
  BoundedQueue<std::string> queue;
  std::atomic<bool> alive{true};
  std::atomic<bool> stop{false};
  std::atomic<std::uint64_t> sent{0};
  std::mutex error_mutex;
  std::string error;
  std::thread thread;
};

void Port::add_output(std::unique_ptr<Connection> connection, const std::string& target) {
  auto out = std::make_shared<Output>(options_.output_capacity);
  out->target = target;
  out->connection = std::move(connection);
  Output* o = out.get();
  const Duration timeout = options_.timeout;
  out->thread = std::thread([this, o, timeout] {
    while (!o->stop) {
      auto msg = o->queue.pop_for(std::chrono::milliseconds(100));
      if (!msg) continue;
      try {
        o->connection->write_message(*msg, timeout);
        ++o->sent;
      } catch (const Error& e) {
        {
          std::lock_guard lock(o->error_mutex);
          o->error = e.message();
        }
        o->alive = false;
        note_error("output to " + o->target + ": " + e.message());
        return;
      }
    }
  });
  std::lock_guard lock(mutex_);
  outputs_.push_back(std::move(out));
}

void Port::write_message(std::string message) {
  std::vector<std::shared_ptr<Output>> dead;
  {
    std::lock_guard lock(mutex_);
    for (auto& o : outputs_) {
      if (o->alive) o->queue.push(message);
    }
    // A reader that went away is forgotten (its error stays in errors()).
    auto it = std::stable_partition(outputs_.begin(), outputs_.end(), [](const auto& o) { return o->alive.load(); });
    dead.assign(it, outputs_.end());
    outputs_.erase(it, outputs_.end());
  }
  for (auto& o : dead) {
    o->stop = true;
    if (o->thread.joinable()) o->thread.join();
  }
}

void Port::write(const Bottle& b, const std::string& envelope) {
  write_message(encode_bottle_message(encode_binary(b), PortCommand::data(envelope)));
}

void Port::write_vector(std::span<const double> v, const std::string& envelope) {
  write_message(encode_vector_message(v, PortCommand::data(envelope)));
}

void Port::connect_to(const std::string& target) {
  const Target t = parse_target(target);
  if (has_output(t.name)) return;
  if (!options_.name_server) {
    throw Error("no name server to find " + t.name + " in", SourceLocation("admin", 0, 0, "name server"));
  }
  NameClient names(*options_.name_server, NameClientOptions{options_.timeout});
  const auto contact = names.query(t.name);
  if (!contact) throw Error(t.name + " is not registered", SourceLocation("admin", 0, 0, "port name"));
  auto c = std::make_unique<Connection>(
      Connection::open(contact->endpoint(), options_.name, t.carrier, options_.timeout, options_.limits));
  add_output(std::move(c), t.name);
}

bool Port::disconnect_from(const std::string& target) {
  std::shared_ptr<Output> found;
  {
    std::lock_guard lock(mutex_);
    auto it = std::find_if(outputs_.begin(), outputs_.end(), [&](const auto& o) { return o->target == target; });
    if (it == outputs_.end()) return false;
    found = *it;
    outputs_.erase(it);
  }
  found->stop = true;
  if (found->thread.joinable()) found->thread.join();
  found->connection->close();  // as `yarp disconnect` does: no "q"
  return true;
}

bool Port::has_output(const std::string& target) const {
  std::lock_guard lock(mutex_);
  return std::any_of(outputs_.begin(), outputs_.end(),
                     [&](const auto& o) { return o->alive && o->target == target; });
}

std::vector<OutputStatus> Port::outputs() const {
  std::lock_guard lock(mutex_);
  std::vector<OutputStatus> out;
  for (const auto& o : outputs_) {
    OutputStatus s;
    s.target = o->target;
    s.carrier = o->connection->carrier();
    s.alive = o->alive;
    s.sent = o->sent;
    s.dropped = o->queue.dropped();
    std::lock_guard elock(o->error_mutex);
    s.error = o->error;
    out.push_back(s);
  }
  return out;
}

std::vector<std::string> Port::errors() const {
  std::lock_guard lock(mutex_);
  return errors_;
}

void Port::note_error(const std::string& what) {
  std::lock_guard lock(mutex_);
  errors_.push_back(what);
  if (errors_.size() > kMaxErrors) errors_.erase(errors_.begin());
}

void Port::push_input(const std::string& sender, const std::string& envelope, std::string content) {
  Received r;
  r.sequence = ++sequence_;
  r.sender = sender;
  r.envelope = envelope;
  r.content = std::move(content);
  input_.push(std::move(r));
}

void Port::set_reply_handler(std::function<std::optional<Bottle>(const Bottle&)> handler) {
  std::lock_guard lock(mutex_);
  reply_handler_ = std::move(handler);
}

std::optional<Bottle> Port::reply_for(const Bottle& request) {
  std::function<std::optional<Bottle>(const Bottle&)> h;
  {
    std::lock_guard lock(mutex_);
    h = reply_handler_;
  }
  if (!h) return std::nullopt;
  return h(request);
}

// ---- [SECTION] Life: listen, register, accept, close ---------------------------------------

Port::Port(PortOptions options)
    : options_(std::move(options)),
      listener_(Listener::listen(options_.host, options_.port)),
      input_(options_.input_capacity),
      inbound_(listener_, kMaxInbound, [this](Socket s) { dispatch(std::move(s)); },
               [this](const std::string& what) { note_error(what); }) {
  if (options_.name.empty() || options_.name[0] != '/') {
    throw Error("a port name starts with '/': '" + options_.name + "'", SourceLocation("port", 0, 0, "name"));
  }
  if (options_.name_server) {
    NameClient names(*options_.name_server, NameClientOptions{options_.timeout});
    const std::string host = options_.host == "0.0.0.0" ? "127.0.0.1" : options_.host;
    register_like_yarp(names, options_.name, host, listener_.port(), options_.announcement);
    registered_ = true;
  }
  inbound_.start();
}

Port::~Port() { close(); }

void Port::serve(Socket socket) { inbound_.serve_here(std::move(socket)); }

void Port::dispatch(Socket socket) {
  try {
    Stream stream(std::move(socket));
    const std::string first = stream.peek(8, options_.timeout);
    if (first.rfind("YA", 0) == 0) {
      serve_binary(std::move(stream));
    } else if (first.rfind("CONNACK ", 0) == 0) {
      serve_text(std::move(stream), true);
    } else if (first.rfind("CONNECT ", 0) == 0) {
      serve_text(std::move(stream), false);
    } else if (!first.empty()) {
      note_error("connection from " + stream.socket().peer_address() + ": not a YARP carrier (garbage)");
    }
  } catch (const Error& e) {
    note_error("inbound connection: " + e.message());
  }
}

void Port::close() {
  if (closing_.exchange(true)) return;
  inbound_.stop();
  std::vector<std::shared_ptr<Output>> outputs;
  {
    std::lock_guard lock(mutex_);
    outputs.swap(outputs_);
  }
  for (auto& o : outputs) {
    o->stop = true;
    if (o->thread.joinable()) o->thread.join();
    if (o->alive) {
      try {
        o->connection->quit(options_.timeout);
      } catch (const Error&) {
        o->connection->close();
      }
    }
  }
  input_.close();
  if (registered_) {
    try {
      NameClient(*options_.name_server, NameClientOptions{options_.timeout}).unregister(options_.name);
    } catch (const Error&) {
      // The name server went first; nothing more to do.
    }
  }
}

// ---- [SECTION] Inbound binary connections --------------------------------------------------

void Port::serve_binary(Stream stream) {
  auto c = std::make_unique<Connection>(
      Connection::accept(std::move(stream), options_.header_port != 0 ? options_.header_port : listener_.port(),
                         options_.timeout, options_.limits));
  const std::string peer = c->peer_name();
  for (;;) {
    std::optional<WireEvent> m;
    try {
      m = c->read_message(options_.idle);
    } catch (const NetError& e) {
      if (e.reason() == NetError::Reason::Closed && !c->closed_mid_message()) return;  // a plain disconnect
      note_error("input from " + peer + ": " + e.message());
      return;
    } catch (const Error& e) {
      note_error("input from " + peer + ": garbage on the connection: " + e.message());
      return;
    }
    if (closing_) return;
    if (!m) {
      note_error("input from " + peer + ": silent for too long, dropped");
      return;
    }
    const char key = m->command.key;
    if (key == 'r') {
      c->finish({}, options_.timeout);
      add_output(std::move(c), peer);
      return;
    }
    if (key == 'q') {
      c->finish({}, options_.timeout);
      return;
    }
    if (key == 'd') {
      std::string reply;
      try {
        const Bottle request = decode_binary(m->content);
        if (auto r = reply_for(request)) {
          reply = encode_binary(*r);
        } else {
          push_input(peer, m->command.envelope(), std::move(m->content));
        }
      } catch (const Error& e) {
        note_error("request from " + peer + ": " + e.message());
      }
      c->finish(reply, options_.timeout);
      continue;
    }
    if (key == '/') {
      try {
        connect_to(m->command.text);
      } catch (const Error& e) {
        note_error("connect to " + m->command.text + ": " + e.message());
      }
      c->finish({}, options_.timeout);
      continue;
    }
    if (key == 'a') {
      std::string reply;
      try {
        reply = encode_binary(admin(decode_binary(m->content)));
      } catch (const Error& e) {
        note_error("admin from " + peer + ": " + e.message());
      }
      c->finish(reply, options_.timeout);
      continue;
    }
    // 'D' with or without an envelope
    push_input(peer, m->command.envelope(), std::move(m->content));
    c->finish({}, options_.timeout);
  }
}

// ---- [SECTION] Inbound text connections and admin ------------------------------------------

void Port::serve_text(Stream s, bool with_ack) {
  const std::string hello = s.read_line(options_.timeout);
  const std::string peer = hello.substr(8);
  s.write("Welcome " + peer + "\r\n", options_.timeout);
  for (;;) {
    std::string kind;
    try {
      kind = s.read_line(options_.idle);
    } catch (const NetError& e) {
      if (e.reason() != NetError::Reason::Closed) note_error("text connection from " + peer + ": " + e.message());
      return;
    }
    if (closing_) return;
    if (kind == "q") {
      if (with_ack) s.write("<ACK>\r\n", options_.timeout);
      return;
    }
    if (kind == "a" || kind == "d") {
      const std::string line = s.read_line(options_.timeout);
      std::string reply;
      try {
        const Bottle b = parse_text(line, "text from " + peer);
        if (kind == "a") {
          reply = to_text(admin(b));
        } else if (auto r = reply_for(b)) {
          reply = to_text(*r);
        } else {
          push_input(peer, {}, encode_binary(b));
        }
      } catch (const Error& e) {
        note_error("text connection from " + peer + ": " + e.message());
      }
      if (with_ack) {
        s.write(reply + "\r\n<ACK>\r\n", options_.timeout);
      } else if (!reply.empty()) {
        s.write(reply + "\r\n", options_.timeout);
      }
      continue;
    }
    if (!kind.empty() && kind[0] == '/') {
      std::string reply = "Added connection from " + options_.name + " to " + kind + "\r\n";
      try {
        connect_to(kind);
      } catch (const Error& e) {
        reply = "Cannot connect to " + kind + ": " + e.message() + "\r\n";
      }
      s.write(reply, options_.timeout);
    }
  }
}

Bottle Port::admin(const Bottle& request) {
  const std::string cmd = request.empty() ? std::string() : request[0].vocab_text();
  auto arg = [&](std::size_t i) {
    return i < request.size() ? (request[i].is_string() ? request[i].bytes : to_text(request[i])) : std::string();
  };
  if (cmd == "list" && request.size() >= 2 && request[1].vocab_text() == "out") {
    const std::string target = arg(2);
    std::lock_guard lock(mutex_);
    for (const auto& o : outputs_) {
      if (o->alive && o->target == target) {
        return {Value::list({Value::string("from"), Value::string(options_.name)}),
                Value::list({Value::string("to"), Value::string(o->target)}),
                Value::list({Value::string("carrier"), Value::string(carrier_name(o->connection->carrier()))})};
      }
    }
    return {};
  }
  if (cmd == "add") {
    const std::string target = arg(1);
    try {
      connect_to(target);
      return {Value::int32(0), Value::string("Added connection from " + options_.name + " to " + target + "\r\n")};
    } catch (const Error& e) {
      note_error("admin [add] " + target + ": " + e.message());
      return {Value::int32(-1), Value::string("Cannot connect to " + target + ": " + e.message() + "\r\n")};
    }
  }
  if (cmd == "del") {
    const std::string target = arg(1);
    if (disconnect_from(target)) {
      return {Value::int32(0), Value::string("Removed connection from " + options_.name + " to " + target + "\r\n")};
    }
    return {Value::int32(-1), Value::string("Could not find an outgoing connection to " + target + "\r\n")};
  }
  return {Value::int32(-1), Value::string("Periskin ports answer [list] [out], [add] and [del]\r\n")};
}

}  // namespace periskin::net
