// The YARP name server, from the client's side: where it is, and register / unregister /
// query / list / set / announce.
//
// [SECTION] Finding the name server   flags, then YARP's configuration files and environment
// [SECTION] Contacts                  "registration name /x ip 127.0.0.1 port 10002 type tcp"
// [SECTION] NameClient                one-shot "NAME_SERVER <command>" connections (what YARP
//                                     uses) or one text-carrier session ("CONNECT <name>")
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "net/socket.h"

namespace periskin::net {

// ---- [SECTION] Finding the name server -----------------------------------------------------

struct NameServerAddress {
  Endpoint endpoint;
  std::string found_in;  // "--name-server", the conf file's path, ... (shown in the Connect panel)
};

// What the search may read; the defaults read the process environment.
struct NameServerSearch {
  std::optional<Endpoint> flag;  // --name-server HOST:PORT wins over everything
  // YARP's variables: YARP_CONFIG_HOME (the configuration directory), XDG_CONFIG_HOME and HOME
  // (its defaults: $XDG_CONFIG_HOME/yarp, ~/.config/yarp), YARP_NAMESPACE (else the first word
  // of yarp_namespace.conf, else /root).
  std::map<std::string, std::string> environment;
  bool use_process_environment = true;
};

// The configuration directory, the namespace and the conf file YARP would read: "yarp.conf" for
// /root, else the namespace with every character other than a letter or digit made '_' plus
// ".conf" ("/icub" -> "_icub.conf").
std::filesystem::path yarp_config_home(const NameServerSearch& search);
std::string yarp_namespace(const NameServerSearch& search);
std::filesystem::path yarp_conf_file(const NameServerSearch& search);

// Parses "HOST PORT [mode]" (the conf file's first line) or "HOST:PORT" (a flag). Throws Error
// naming `source` and the column on anything else.
Endpoint parse_name_server_conf(std::string_view text, const std::string& source);
Endpoint parse_host_port(std::string_view text, const std::string& source);

// The flag if given, else the conf file. Throws Error saying where it looked when neither is there.
NameServerAddress find_name_server(const NameServerSearch& search = {});

// ---- [SECTION] Contacts --------------------------------------------------------------------

struct Contact {
  std::string name;
  std::string host;
  int port = 0;
  std::string carrier = "tcp";
  Endpoint endpoint() const { return {host, port}; }
};

// The "registration name ... ip ... port ... type ..." lines of a reply (other lines ignored).
std::vector<Contact> parse_registrations(std::string_view reply);

// ---- [SECTION] NameClient ------------------------------------------------------------------

struct NameClientOptions {
  Duration timeout{2000};  // per command: connect, send, whole reply
  // YARP's own client ends "register" and "set" lines with "\r\n" and the others with "\n";
  // yarpserver accepts both. false: every line ends with "\n".
  bool yarp_line_endings = true;
  // false: one-shot connections (YARP's way). true: one text-carrier session, `session_name`.
  bool text_session = false;
  std::string session_name = "/periskin";
};

class NameClient {
 public:
  explicit NameClient(Endpoint server, NameClientOptions options = {});

  std::optional<Contact> query(const std::string& name);
  // Registers `name`; host "..." and port -1 let the server choose (what YARP ports send).
  Contact register_port(const std::string& name, const std::string& carrier = "...",
                        const std::string& host = "...", int port = -1);
  void unregister(const std::string& name);
  std::vector<Contact> list();
  // "set <name> <key> <values...>": offers, accepts, ips, process.
  void set(const std::string& name, const std::string& key, const std::vector<std::string>& values);
  // "announce <name>": answered "[ok]".
  bool announce(const std::string& name);

  // One raw command; returns the reply text up to and including "*** end of message\r\n".
  std::string command(const std::string& line, bool crlf = false);
  const Endpoint& server() const { return server_; }

 private:
  std::string exchange(const std::string& line, bool crlf, bool reply_is_one_line);
  Endpoint server_;
  NameClientOptions options_;
  std::optional<Stream> session_;
};

// The registration sequence of a YARP port (nameserver-yarp-client.trace): query, register,
// set offers / accepts / ips / process, announce. Returns the registered contact.
struct PortAnnouncement {
  std::vector<std::string> offers{"tcp", "fast_tcp", "text", "text_ack"};
  std::vector<std::string> accepts{"tcp", "fast_tcp", "text", "text_ack"};
  std::vector<std::string> ips{"127.0.0.1"};
  int process_id = 0;  // 0: this process
};
Contact register_like_yarp(NameClient& client, const std::string& name, const std::string& host,
                           int port, const PortAnnouncement& announcement = {});

}  // namespace periskin::net
