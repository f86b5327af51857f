// The name-server client and YARP's way of finding the name server.
#include "net/name_client.h"

#include <unistd.h>

#include <cctype>
#include <charconv>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace periskin::net {

// ---- [SECTION] Finding the name server -----------------------------------------------------

namespace {

std::string env(const NameServerSearch& s, const std::string& key) {
  if (auto it = s.environment.find(key); it != s.environment.end()) return it->second;
  if (s.use_process_environment) {
    if (const char* v = std::getenv(key.c_str())) return v;
  }
  return {};
}

std::string first_word(std::string_view text) {
  std::size_t i = 0;
  while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
  std::size_t j = i;
  while (j < text.size() && !std::isspace(static_cast<unsigned char>(text[j]))) ++j;
  return std::string(text.substr(i, j - i));
}

std::optional<std::string> read_small_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return std::nullopt;
  std::string text(64 * 1024, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  return text;
}

bool parse_port(std::string_view s, int& port) {
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), port);
  return ec == std::errc() && p == s.data() + s.size() && port > 0 && port <= 65535;
}

}  // namespace

std::filesystem::path yarp_config_home(const NameServerSearch& s) {
  if (std::string v = env(s, "YARP_CONFIG_HOME"); !v.empty()) return v;
  if (std::string v = env(s, "XDG_CONFIG_HOME"); !v.empty()) return std::filesystem::path(v) / "yarp";
  if (std::string v = env(s, "HOME"); !v.empty()) return std::filesystem::path(v) / ".config" / "yarp";
  return {};
}

std::string yarp_namespace(const NameServerSearch& s) {
  std::string ns = first_word(env(s, "YARP_NAMESPACE"));
  if (ns.empty()) {
    if (auto text = read_small_file(yarp_config_home(s) / "yarp_namespace.conf")) ns = first_word(*text);
  }
  return ns.empty() ? "/root" : ns;
}

std::filesystem::path yarp_conf_file(const NameServerSearch& s) {
  const std::string ns = yarp_namespace(s);
  std::string file = "yarp.conf";
  if (ns != "/root") {
    file = ns;
    for (char& c : file) {
      const bool keep = (c >= '0' && c <= '9') || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
      if (!keep) c = '_';
    }
    file += ".conf";
  }
  return yarp_config_home(s) / file;
}

Endpoint parse_name_server_conf(std::string_view text, const std::string& source) {
  std::istringstream in{std::string(text)};
  std::string host, port_text;
  in >> host >> port_text;
  if (host.empty()) throw Error("empty: expected 'HOST PORT [mode]'", SourceLocation(source, 1, 1, "host"));
  Endpoint e;
  e.host = host;
  const std::size_t col = text.find(port_text, text.find(host) + host.size());
  if (!parse_port(port_text, e.port)) {
    throw Error("expected a port number 1..65535 after the host, got '" + port_text + "'",
                SourceLocation(source, 1, static_cast<int>(col == std::string_view::npos ? 0 : col + 1), "port"));
  }
  return e;
}

Endpoint parse_host_port(std::string_view text, const std::string& source) {
  const std::size_t colon = text.rfind(':');
  if (colon == std::string_view::npos || colon == 0) {
    throw Error("expected HOST:PORT, got '" + std::string(text) + "'", SourceLocation(source, 0, 1, "name server"));
  }
  Endpoint e;
  e.host = std::string(text.substr(0, colon));
  if (!parse_port(text.substr(colon + 1), e.port)) {
    throw Error("expected a port number 1..65535 after ':'",
                SourceLocation(source, 0, static_cast<int>(colon) + 2, "name server"));
  }
  return e;
}

NameServerAddress find_name_server(const NameServerSearch& s) {
  if (s.flag) return {*s.flag, "--name-server"};
  const std::filesystem::path conf = yarp_conf_file(s);
  if (auto text = read_small_file(conf)) {
    return {parse_name_server_conf(*text, conf.string()), conf.string()};
  }
  throw Error("no name server: give --name-server HOST:PORT, or write 'HOST PORT yarp' to " + conf.string() +
                  " (what `yarp conf HOST PORT` does)",
              SourceLocation(conf.string(), 0, 0, "name server"));
}

// ---- [SECTION] Contacts --------------------------------------------------------------------

std::vector<Contact> parse_registrations(std::string_view reply) {
  std::vector<Contact> out;
  std::istringstream in{std::string(reply)};
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string w;
    words >> w;
    if (w != "registration") continue;
    Contact c;
    std::string key;
    while (words >> key) {
      std::string value;
      if (!(words >> value)) break;
      if (key == "name") c.name = value;
      else if (key == "ip") c.host = value;
      else if (key == "port") parse_port(value, c.port);
      else if (key == "type") c.carrier = value;
    }
    if (!c.name.empty()) out.push_back(c);
  }
  return out;
}

// ---- [SECTION] NameClient ------------------------------------------------------------------

NameClient::NameClient(Endpoint server, NameClientOptions options)
    : server_(std::move(server)), options_(std::move(options)) {}

std::string NameClient::exchange(const std::string& line, bool crlf, bool reply_is_one_line) {
  const std::string eol = (crlf && options_.yarp_line_endings) ? "\r\n" : "\n";
  static constexpr std::string_view kEnd = "*** end of message";
  auto read_reply = [&](Stream& s) {
    std::string reply;
    for (;;) {
      std::string l = s.read_line(options_.timeout);
      reply += l + "\r\n";
      if (reply_is_one_line || l == kEnd) return reply;
      if (reply.size() > 4u << 20) throw NetError(NetError::Reason::Protocol, "name server reply too long");
    }
  };
  try {
    if (options_.text_session) {
      if (!session_) {
        session_.emplace(Socket::connect(server_, options_.timeout));
        session_->write("CONNECT " + options_.session_name + "\n", options_.timeout);
        const std::string welcome = session_->read_line(options_.timeout);
        if (welcome.rfind("Welcome", 0) != 0) {
          throw NetError(NetError::Reason::Protocol, "name server answered '" + welcome + "' to CONNECT");
        }
      }
      session_->write("d\n" + line + eol, options_.timeout);
      return read_reply(*session_);
    }
    Stream s(Socket::connect(server_, options_.timeout));
    s.write("NAME_SERVER " + line + eol, options_.timeout);
    std::string reply = read_reply(s);
    s.socket().shutdown_write();
    return reply;
  } catch (const NetError& e) {
    session_.reset();
    throw NetError(e.reason(), "name server " + server_.to_string() + ": " + e.message());
  }
}

std::string NameClient::command(const std::string& line, bool crlf) { return exchange(line, crlf, false); }

std::optional<Contact> NameClient::query(const std::string& name) {
  auto regs = parse_registrations(exchange("query " + name, false, false));
  for (auto& c : regs) {
    if (c.name == name) return c;
  }
  return std::nullopt;
}

Contact NameClient::register_port(const std::string& name, const std::string& carrier, const std::string& host,
                                  int port) {
  const std::string line = "register " + name + " " + carrier + " " + host + " " + std::to_string(port);
  auto regs = parse_registrations(exchange(line, true, false));
  for (auto& c : regs) {
    if (c.name == name) return c;
  }
  throw NetError(NetError::Reason::Protocol, "name server " + server_.to_string() + " did not register " + name);
}

void NameClient::unregister(const std::string& name) { exchange("unregister " + name, false, false); }

std::vector<Contact> NameClient::list() { return parse_registrations(exchange("list", false, false)); }

void NameClient::set(const std::string& name, const std::string& key, const std::vector<std::string>& values) {
  std::string line = "set " + name + " " + key;
  for (const auto& v : values) line += " " + v;
  exchange(line, true, false);
}

bool NameClient::announce(const std::string& name) {
  return exchange("announce " + name, false, true).rfind("[ok]", 0) == 0;
}

Contact register_like_yarp(NameClient& client, const std::string& name, const std::string& host, int port,
                           const PortAnnouncement& a) {
  client.query(name);
  const Contact c = port < 0 ? client.register_port(name, "...", host, -1)
                             : client.register_port(name, "tcp", host, port);
  client.set(name, "offers", a.offers);
  client.set(name, "accepts", a.accepts);
  client.set(name, "ips", a.ips);
  client.set(name, "process", {std::to_string(a.process_id != 0 ? a.process_id : static_cast<int>(::getpid()))});
  client.announce(name);
  return c;
}

}  // namespace periskin::net
