// Byte-exact replay of every trace in ../shared/reference/yarp/, in both directions: for every
// recorded connection, an in-process peer plays one side over a loopback socket and Periskin
// the other, and every byte Periskin sends must be the recorded one. The peer's bytes are the
// recording's, except a query reply's port number where Periskin must be sent to the harness.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <thread>

#include "net/bottle.h"
#include "net/connection.h"
#include "net/name_client.h"
#include "net/name_server.h"
#include "net/port.h"
#include "net/remote_reader.h"
#include "net/wire.h"
#include "trace_replay.h"

namespace periskin::testing {
namespace {

using namespace periskin::net;

const Duration kWait(5000);

template <class Context = const char*>
void expect_exact(const ReplayReport& r, const Context& context = "") {
  EXPECT_TRUE(r.byte_exact) << context << ": " << r.first_difference;
  EXPECT_GT(r.bytes_compared, 0u) << context;
}

std::vector<TraceConnection> pick(const std::vector<TraceConnection>& all, std::initializer_list<int> numbers) {
  std::vector<TraceConnection> out;
  for (int n : numbers) out.push_back(all.at(static_cast<std::size_t>(n - 1)));
  return out;
}

NameClientOptions plain_client() {
  NameClientOptions o;
  o.timeout = kWait;
  o.yarp_line_endings = false;  // the traces' own client ended every line with "\n"
  return o;
}

// Waits for a condition another thread makes true (bounded; no fixed sleep).
template <class F>
bool eventually(F f) {
  const auto until = Clock::now() + kWait;
  while (Clock::now() < until) {
    if (f()) return true;
    std::this_thread::yield();
  }
  return f();
}

// yarpserver at 127.0.0.1:10000 with the ports that were registered when the trace was made.
void seed(NameRegistry& reg, std::initializer_list<std::pair<const char*, int>> ports) {
  for (const auto& [name, port] : ports) reg.handle(std::string("register ") + name + " tcp 127.0.0.1 " + std::to_string(port));
}
const Endpoint kRecordedServer{"127.0.0.1", 10000};

ReplayReport serve_names(const TraceConnection& c, NameRegistry& reg) {
  return replay_as_acceptor(c, [&](Socket s) { serve_name_connection(std::move(s), reg, 10000, kWait); });
}

std::vector<double> skin_frame(int frame) {
  std::vector<double> v(384);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = frame + 0.25 * static_cast<double>(i);
  return v;
}

Bottle bottle_one(int counter) {
  return {Value::int32(counter), Value::float64(3.14), Value::string("hello world"), Value::vocab("ok"),
          Value::list({Value::int32(1), Value::int32(2), Value::int32(3)}),
          Value::list({Value::string("x"), Value::float64(-0.5), Value::list({Value::vocab("is"), Value::int32(-7)})})};
}
Bottle bottle_two() { return {Value::vocab("set"), Value::vocab("pos"), Value::int32(3), Value::float64(-12.5)}; }
Bottle bottle_three() {
  return {Value::string("left_forearm"), Value::list({Value::float64(0.1), Value::float64(0.2), Value::float64(0.3)}),
          Value::int64(5000000000LL), Value::float32(1.5f), Value::string("")};
}

PortOptions port_named(const std::string& name, std::int32_t header_port = 0) {
  PortOptions o;
  o.name = name;
  o.header_port = header_port;
  o.timeout = kWait;
  return o;
}

// ---- nameserver-text.trace ------------------------------------------------------------------

TEST(TraceReplay, NameServerTextClient) {
  PERISKIN_REQUIRE_TRACE(path, "nameserver-text.trace");
  const auto all = read_trace(path);
  ASSERT_EQ(all.size(), 9u);
  expect_exact(replay_as_opener(pick(all, {1}), [](const Endpoint& ep) {
    NameClientOptions o = plain_client();
    o.text_session = true;
    o.session_name = "/tracer";
    NameClient nc(ep, o);
    const auto demo = nc.query("/demo/out:o");
    ASSERT_TRUE(demo);
    EXPECT_EQ(demo->port, 10002);
    EXPECT_FALSE(nc.query("/no/such/port"));
    EXPECT_EQ(nc.register_port("/tracer/in:i", "tcp", "127.0.0.1", 23456).port, 23456);
    EXPECT_TRUE(nc.query("/tracer/in:i"));
    nc.unregister("/tracer/in:i");
    EXPECT_FALSE(nc.query("/tracer/in:i"));
    EXPECT_EQ(nc.list().size(), 3u);
  }));
  expect_exact(replay_as_opener(pick(all, {2, 3, 4, 5, 6, 7, 8, 9}), [](const Endpoint& ep) {
    NameClient nc(ep, plain_client());
    EXPECT_TRUE(nc.query("/demo/out:o"));
    EXPECT_FALSE(nc.query("/no/such/port"));
    EXPECT_EQ(nc.register_port("/tracer/b:o", "tcp", "127.0.0.1", 23457).port, 23457);
    EXPECT_TRUE(nc.query("/tracer/b:o"));
    nc.unregister("/tracer/b:o");
    const auto list = nc.list();
    ASSERT_EQ(list.size(), 3u);
    EXPECT_EQ(list[2].carrier, "mcast");
    EXPECT_EQ(nc.register_port("/tracer/auto", "...", "127.0.0.1", -1).port, 10003);
    nc.unregister("/tracer/auto");
  }));
}

TEST(TraceReplay, NameServerTextServer) {
  PERISKIN_REQUIRE_TRACE(path, "nameserver-text.trace");
  NameRegistry reg(kRecordedServer);
  seed(reg, {{"/demo/out:o", 10002}});
  for (const auto& c : read_trace(path)) expect_exact(serve_names(c, reg), c.description);
}

// ---- nameserver-yarp-client.trace -------------------------------------------------------------

TEST(TraceReplay, NameServerYarpPortStartupClient) {
  PERISKIN_REQUIRE_TRACE(path, "nameserver-yarp-client.trace");
  const auto all = read_trace(path);
  ASSERT_EQ(all.size(), 10u);
  expect_exact(replay_as_opener(all, [](const Endpoint& ep) {
    NameClient nc(ep, NameClientOptions{kWait});
    PortAnnouncement a;
    a.offers = {"http", "name_ser", "local", "tcp", "fast_tcp", "mcast", "udp", "text", "text_ack"};
    a.accepts = a.offers;
    a.ips = {"127.0.0.1", "::1"};
    a.process_id = 27545;
    EXPECT_EQ(register_like_yarp(nc, "/demo/out:o", "127.0.0.1", -1, a).port, 10002);
    EXPECT_TRUE(nc.query("/demo/out:o"));
    EXPECT_EQ(nc.list().size(), 3u);
    nc.unregister("/demo/out:o");
  }));
}

TEST(TraceReplay, NameServerYarpPortStartupServer) {
  PERISKIN_REQUIRE_TRACE(path, "nameserver-yarp-client.trace");
  NameRegistry reg(kRecordedServer);
  seed(reg, {});
  for (const auto& c : read_trace(path)) expect_exact(serve_names(c, reg), c.description);
}

// ---- nameserver-binary.trace ------------------------------------------------------------------

TEST(TraceReplay, NameServerBinaryClient) {
  PERISKIN_REQUIRE_TRACE(path, "nameserver-binary.trace");
  expect_exact(replay_as_opener(read_trace(path), [](const Endpoint& ep) {
    Connection c = Connection::open(ep, "/tracer", Carrier::Tcp, kWait);
    auto s = [](const char* t) { return Value::string(t); };
    const WireEvent plain = c.request({s("query"), s("/demo/out:o")}, kWait);
    EXPECT_TRUE(plain.reply_is_text);
    EXPECT_EQ(parse_registrations(plain.content).at(0).port, 10002);
    const WireEvent bot = c.request({s("bot"), s("query"), s("/demo/out:o")}, kWait);
    EXPECT_EQ(to_text(decode_binary(bot.content)),
              "port (name \"/demo/out:o\") (ip \"127.0.0.1\") (port_number 10002) (carrier tcp)");
    const WireEvent missing = c.request({s("bot"), s("query"), s("/no/such/port")}, kWait);
    EXPECT_EQ(to_text(decode_binary(missing.content)), "port (error -2 \"port not known\")");
    c.request({s("bot"), s("register"), s("/tracer/c:o"), s("tcp"), s("127.0.0.1"), Value::int32(23458)}, kWait);
    c.request({s("bot"), s("query"), s("/tracer/c:o")}, kWait);
    const WireEvent gone = c.request({s("bot"), s("unregister"), s("/tracer/c:o")}, kWait);
    EXPECT_NE(gone.content.find("port not known"), std::string::npos);
  }));
}

TEST(TraceReplay, NameServerBinaryServer) {
  PERISKIN_REQUIRE_TRACE(path, "nameserver-binary.trace");
  NameRegistry reg(kRecordedServer);
  seed(reg, {{"/demo/out:o", 10002}});
  for (const auto& c : read_trace(path)) expect_exact(serve_names(c, reg), c.description);
}

// ---- read-vector-*.trace: a skin *_comp port read with "~r" -------------------------------------

struct VectorTrace {
  const char* file;
  Carrier carrier;
  const char* reader;
  int first_frame;
  const char* times[3];
};

const VectorTrace kVectorTraces[] = {
    {"read-vector-fast_tcp.trace", Carrier::FastTcp, "/tracer/skin_fast:i", 138,
     {"1797090312.49592", "1797090312.51624", "1797090312.53657"}},
    {"read-vector-tcp.trace", Carrier::Tcp, "/tracer/skin_tcp:i", 180,
     {"1797090313.34482", "1797090313.36521", "1797090313.38556"}},
};

TEST(TraceReplay, ReadVectorRemoteReader) {
  for (const auto& t : kVectorTraces) {
    PERISKIN_REQUIRE_TRACE(path, t.file);
    const auto all = read_trace(path);
    ASSERT_EQ(all.size(), 2u);
    const PeerRewrite to_harness = [](const std::string& b) { return b; };
    int harness_port = 0;
    expect_exact(replay_as_opener(
        all,
        [&](const Endpoint& ep) {
          harness_port = ep.port;
          RemoteReaderOptions o;
          o.source = "/icub/skin/left_forearm_comp";
          o.reader_name = t.reader;
          o.name_server = ep;
          o.carrier = t.carrier;
          o.timeout = kWait;
          RemoteReader reader(o);
          for (int k = 0; k < 3; ++k) {
            auto m = reader.messages().pop_for(kWait);
            ASSERT_TRUE(m) << t.file << " frame " << k << ": " << reader.status().last_error;
            EXPECT_EQ(m->envelope, std::to_string(t.first_frame + k) + " " + t.times[k]);
            std::vector<double> v;
            ASSERT_TRUE(decode_number_vector(
                std::span(reinterpret_cast<const std::uint8_t*>(m->content.data()), m->content.size()), v));
            EXPECT_EQ(v, skin_frame(t.first_frame + k));
          }
          EXPECT_EQ(reader.status().state, LinkState::Connected);
          reader.stop();
        },
        [&](const std::string& b) { return point_registrations_at(b, harness_port); }), t.file);
  }
}

TEST(TraceReplay, ReadVectorPublisherPort) {
  for (const auto& t : kVectorTraces) {
    PERISKIN_REQUIRE_TRACE(path, t.file);
    const auto all = read_trace(path);
    NameRegistry reg(kRecordedServer);
  seed(reg, {{"/icub/skin/left_forearm_comp", 10003}});
    expect_exact(serve_names(all[0], reg));
    Port port(port_named("/icub/skin/left_forearm_comp", 10003));
    expect_exact(replay_as_acceptor(all[1], [&](Socket s) {
      port.serve(std::move(s));
      ASSERT_TRUE(eventually([&] { return port.has_output(t.reader); }));
      for (int k = 0; k < 3; ++k) {
        port.write_vector(skin_frame(t.first_frame + k), std::to_string(t.first_frame + k) + " " + t.times[k]);
      }
    }), t.file);
  }
}

// ---- read-bottle.trace ------------------------------------------------------------------------

TEST(TraceReplay, ReadBottleRemoteReader) {
  PERISKIN_REQUIRE_TRACE(path, "read-bottle.trace");
  const auto all = read_trace(path);
  ASSERT_EQ(all.size(), 4u);
  const std::vector<Bottle> fast = {bottle_three(), bottle_one(48), bottle_two()};
  const std::vector<Bottle> tcp = {bottle_two(), bottle_three(), bottle_one(60)};
  struct Case {
    std::vector<TraceConnection> conns;
    Carrier carrier;
    const char* reader;
    const std::vector<Bottle>* expected;
  };
  for (const Case& c : {Case{pick(all, {1, 2}), Carrier::FastTcp, "/tracer/bottles_fast:i", &fast},
                        Case{pick(all, {3, 4}), Carrier::Tcp, "/tracer/bottles_tcp:i", &tcp}}) {
    int harness_port = 0;
    expect_exact(replay_as_opener(
        c.conns,
        [&](const Endpoint& ep) {
          harness_port = ep.port;
          RemoteReaderOptions o;
          o.source = "/demo/bottles:o";
          o.reader_name = c.reader;
          o.name_server = ep;
          o.carrier = c.carrier;
          RemoteReader reader(o);
          for (const Bottle& want : *c.expected) {
            auto m = reader.messages().pop_for(kWait);
            ASSERT_TRUE(m);
            EXPECT_EQ(decode_binary(m->content), want);
            EXPECT_EQ(m->envelope, "");
          }
          reader.stop();
        },
        [&](const std::string& b) { return point_registrations_at(b, harness_port); }));
  }
}

TEST(TraceReplay, ReadBottlePublisherPort) {
  PERISKIN_REQUIRE_TRACE(path, "read-bottle.trace");
  const auto all = read_trace(path);
  NameRegistry reg(kRecordedServer);
  seed(reg, {{"/demo/bottles:o", 10002}});
  expect_exact(serve_names(all[0], reg));
  expect_exact(serve_names(all[2], reg));
  struct Case {
    const TraceConnection* conn;
    const char* reader;
    std::vector<Bottle> frames;
  };
  for (const Case& c : {Case{&all[1], "/tracer/bottles_fast:i", {bottle_three(), bottle_one(48), bottle_two()}},
                        Case{&all[3], "/tracer/bottles_tcp:i", {bottle_two(), bottle_three(), bottle_one(60)}}}) {
    Port port(port_named("/demo/bottles:o", 10002));
    expect_exact(replay_as_acceptor(*c.conn, [&](Socket s) {
      port.serve(std::move(s));
      ASSERT_TRUE(eventually([&] { return port.has_output(c.reader); }));
      for (const Bottle& b : c.frames) port.write(b);
    }));
  }
}

// ---- write-bottles.trace and bottles.tsv -------------------------------------------------------

struct TsvRow {
  std::string text;
  std::string bytes;
  std::string note;
};

std::vector<TsvRow> read_tsv(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::vector<TsvRow> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] == '#') continue;
    std::istringstream cols(line);
    TsvRow r;
    std::string hex;
    std::getline(cols, r.text, '\t');
    std::getline(cols, hex, '\t');
    std::getline(cols, r.note, '\t');
    std::istringstream hs(hex);
    std::string b;
    while (hs >> b) r.bytes.push_back(static_cast<char>(std::stoi(b, nullptr, 16)));
    rows.push_back(r);
  }
  return rows;
}

TEST(TraceReplay, WriteBottlesWriter) {
  PERISKIN_REQUIRE_TRACE(path, "write-bottles.trace");
  PERISKIN_REQUIRE_TRACE(tsv, "bottles.tsv");
  const auto rows = read_tsv(tsv);
  ASSERT_EQ(rows.size(), 26u);
  expect_exact(replay_as_opener(read_trace(path), [&](const Endpoint& ep) {
    NameClient(ep, plain_client()).register_port("/fake/bottles:i", "tcp", "127.0.0.1", 45995);
    Connection c = Connection::open(ep, "/bw:o", Carrier::Tcp, kWait);
    for (std::size_t i = 0; i + 1 < rows.size(); ++i) {
      c.write_message(encode_bottle_message(encode_binary(decode_binary(rows[i].bytes))), kWait);
    }
    std::vector<double> v;
    for (const Value& x : decode_binary(rows.back().bytes)) v.push_back(x.real);
    c.write_message(encode_vector_message(v), kWait);
    c.quit(kWait);
  }));
}

TEST(TraceReplay, WriteBottlesReaderPort) {
  PERISKIN_REQUIRE_TRACE(path, "write-bottles.trace");
  PERISKIN_REQUIRE_TRACE(tsv, "bottles.tsv");
  const auto all = read_trace(path);
  const auto rows = read_tsv(tsv);
  NameRegistry reg(kRecordedServer);
  seed(reg, {});
  expect_exact(serve_names(all[0], reg));
  Port port(port_named("/fake/bottles:i", 45995));
  expect_exact(replay_as_acceptor(all[1], [&](Socket s) { port.serve(std::move(s)); }));
  const auto got = port.input().drain();
  ASSERT_EQ(got.size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(got[i].content, rows[i].bytes) << rows[i].note;
    EXPECT_EQ(got[i].sender, "/bw:o");
  }
  EXPECT_TRUE(port.errors().empty());
}

// ---- incoming-connection.trace -----------------------------------------------------------------

const char* kTyped[] = {"1 2 3", "hello \"two words\" 3.5 (nested 1 2) [ok]", "-7 0.25 [set] ((a 1) (b 2.5))"};

TEST(TraceReplay, IncomingConnectionOpenerSide) {
  PERISKIN_REQUIRE_TRACE(path, "incoming-connection.trace");
  const auto all = read_trace(path);
  ASSERT_EQ(all.size(), 23u);
  auto names = [](std::function<void(NameClient&)> f) {
    return [f](const Endpoint& ep) {
      NameClient nc(ep, plain_client());
      f(nc);
    };
  };
  // Part A: a writer like `yarp write`, a Stamp'ed Vector publisher ended by a disconnect.
  expect_exact(replay_as_opener(pick(all, {1}), names([](NameClient& nc) {
    nc.register_port("/fake/in:i", "tcp", "127.0.0.1", 39643);
  })));
  expect_exact(replay_as_opener(pick(all, {2}), [](const Endpoint& ep) {
    Connection c = Connection::open(ep, "/writer", Carrier::Tcp, kWait);
    for (const char* line : kTyped) c.write_message(encode_bottle_message(encode_binary(parse_text(line))), kWait);
    c.quit(kWait);
  }));
  expect_exact(replay_as_opener(pick(all, {3}), [](const Endpoint& ep) {
    Connection c = Connection::open(ep, "/skin/small:o", Carrier::Tcp, kWait);
    const char* stamps[] = {"3 1797090462.36413", "4 1797090462.86438", "5 1797090463.36465"};
    for (int k = 0; k < 3; ++k) {
      const double f = 3 + k;
      const std::vector<double> v = {f, f + 0.25, f + 0.5, f + 0.75};
      c.write_message(encode_vector_message(v, PortCommand::data(stamps[k])), kWait);
    }
    c.close();
  }));
  // Part B: `yarp connect` against a Periskin output port, and what that port then does.
  expect_exact(replay_as_opener(pick(all, {4}), names([](NameClient& nc) {
    nc.register_port("/fake/out:o", "tcp", "127.0.0.1", 38233);
  })));
  expect_exact(replay_as_opener(pick(all, {5, 6}), names([](NameClient& nc) {
    EXPECT_TRUE(nc.query("/fake/out:o"));
    EXPECT_TRUE(nc.query("/r"));
  })));
  expect_exact(replay_as_opener(pick(all, {7}), [](const Endpoint& ep) {
    EXPECT_TRUE(admin_request(ep, parse_text("[list] [out] \"/r\""), kWait).empty());
  }));
  expect_exact(replay_as_opener(pick(all, {8}), [](const Endpoint& ep) {
    const Bottle reply = admin_request(ep, parse_text("[add] \"tcp://r\""), kWait);
    ASSERT_EQ(reply.size(), 2u);
    EXPECT_EQ(reply[0].integer, 0);
    EXPECT_EQ(reply[1].bytes, "Added connection from /fake/out:o to tcp://r\r\n");
  }));
  expect_exact(replay_as_opener(pick(all, {9}), [](const Endpoint& ep) {
    NameClientOptions o = plain_client();
    o.text_session = true;
    o.session_name = "/tracer";
    EXPECT_EQ(NameClient(ep, o).query("/r")->port, 10005);
  }));
  expect_exact(replay_as_opener(pick(all, {10}), [](const Endpoint& ep) {
    Connection c = Connection::open(ep, "/fake/out:o", Carrier::Tcp, kWait);
    for (const Bottle& b : {Bottle{Value::int32(1), Value::int32(2), Value::int32(3)},
                            Bottle{Value::string("from"), Value::string("stand-in")}, Bottle{Value::float64(0.5)}}) {
      c.write_message(encode_bottle_message(encode_binary(b)), kWait);
    }
    c.quit(kWait);
  }));
  // Part C: the same between two ports, and `yarp disconnect`.
  expect_exact(replay_as_opener(pick(all, {11, 12}), names([](NameClient& nc) {
    nc.query("/pub:o");
    nc.query("/r2");
  })));
  expect_exact(replay_as_opener(pick(all, {13}), [](const Endpoint& ep) {
    EXPECT_TRUE(admin_request(ep, parse_text("[list] [out] \"/r2\""), kWait).empty());
  }));
  expect_exact(replay_as_opener(pick(all, {14}), [](const Endpoint& ep) {
    EXPECT_EQ(admin_request(ep, parse_text("[add] \"tcp://r2\""), kWait).at(0).integer, 0);
  }));
  auto publish = [](Bottle a, Bottle b, Bottle c3) {
    return [=](const Endpoint& ep) {
      Connection c = Connection::open(ep, "/pub:o", Carrier::Tcp, kWait);
      for (const Bottle& x : {a, b, c3}) c.write_message(encode_bottle_message(encode_binary(x)), kWait);
      c.close();
    };
  };
  expect_exact(replay_as_opener(pick(all, {15}), publish(bottle_three(), bottle_one(21), bottle_two())));
  expect_exact(replay_as_opener(pick(all, {16, 17}), names([](NameClient& nc) {
    nc.query("/pub:o");
    nc.query("/r2");
  })));
  expect_exact(replay_as_opener(pick(all, {18}), [](const Endpoint& ep) {
    EXPECT_EQ(to_text(admin_request(ep, parse_text("[list] [out] \"/r2\""), kWait)),
              "(from \"/pub:o\") (to \"/r2\") (carrier tcp)");
  }));
  expect_exact(replay_as_opener(pick(all, {19}), [](const Endpoint& ep) {
    EXPECT_EQ(admin_request(ep, parse_text("[del] \"/r2\""), kWait).at(1).bytes, "Removed connection from /pub:o to /r2\r\n");
  }));
  // Part D: the legacy port command.
  expect_exact(replay_as_opener(pick(all, {20}), [](const Endpoint& ep) {
    EXPECT_EQ(legacy_connect(ep, "/r2", kWait, "/tracer"), "Added connection from /pub:o to /r2");
  }));
  expect_exact(replay_as_opener(pick(all, {21}), publish(bottle_two(), bottle_three(), bottle_one(30))));
  expect_exact(replay_as_opener(pick(all, {22}), [](const Endpoint& ep) {
    EXPECT_FALSE(admin_request(ep, parse_text("[list] [out] \"/r2\""), kWait).empty());
  }));
  expect_exact(replay_as_opener(pick(all, {23}), [](const Endpoint& ep) {
    EXPECT_EQ(admin_request(ep, parse_text("[del] \"/r2\""), kWait).at(0).integer, 0);
  }));
}

TEST(TraceReplay, IncomingConnectionAcceptorSide) {
  PERISKIN_REQUIRE_TRACE(path, "incoming-connection.trace");
  const auto all = read_trace(path);
  auto at = [&](int n) -> const TraceConnection& { return all.at(static_cast<std::size_t>(n - 1)); };
  // The name-server connections against the recorded registrations.
  NameRegistry reg(kRecordedServer);
  seed(reg, {{"/r", 10005}, {"/pub:o", 37313}, {"/r2", 42569}});
  for (int n : {1, 4, 5, 6, 9, 11, 12, 16, 17}) expect_exact(serve_names(at(n), reg), n);

  // Part A: Periskin's input port receives `yarp write` and a Vector publisher.
  Port fake_in(port_named("/fake/in:i", 39643));
  expect_exact(replay_as_acceptor(at(2), [&](Socket s) { fake_in.serve(std::move(s)); }));
  expect_exact(replay_as_acceptor(at(3), [&](Socket s) { fake_in.serve(std::move(s)); }));
  const auto got = fake_in.input().drain();
  ASSERT_EQ(got.size(), 6u);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(decode_binary(got[static_cast<std::size_t>(k)].content), parse_text(kTyped[k]));
  EXPECT_EQ(got[3].envelope, "3 1797090462.36413");
  EXPECT_EQ(to_text(decode_binary(got[5].content)), "5.0 5.25 5.5 5.75");
  EXPECT_TRUE(fake_in.errors().empty());

  // Part B and C: admin requests to Periskin output ports; [add] really connects, found through
  // a Periskin name server, to a Periskin reader port.
  NameServer ns;
  PortOptions ro = port_named("/r");
  ro.name_server = ns.endpoint();
  Port r(ro);
  PortOptions oo = port_named("/fake/out:o");
  oo.name_server = ns.endpoint();
  Port fake_out(oo);
  expect_exact(replay_as_acceptor(at(7), [&](Socket s) { fake_out.serve(std::move(s)); }));
  expect_exact(replay_as_acceptor(at(8), [&](Socket s) { fake_out.serve(std::move(s)); }));
  ASSERT_TRUE(fake_out.has_output("/r"));
  fake_out.write({Value::string("from"), Value::string("periskin")});
  const auto delivered = r.input().pop_for(kWait);
  ASSERT_TRUE(delivered);
  EXPECT_EQ(to_text(decode_binary(delivered->content)), "from periskin");
  EXPECT_EQ(delivered->sender, "/fake/out:o");

  // A reader port receives a writer the way `yarp read /r` did.
  Port r_read(port_named("/r", 10005));
  expect_exact(replay_as_acceptor(at(10), [&](Socket s) { r_read.serve(std::move(s)); }));
  EXPECT_EQ(r_read.input().drain().size(), 3u);

  PortOptions po = port_named("/pub:o");
  po.name_server = ns.endpoint();
  Port pub(po);
  PortOptions r2o = port_named("/r2");
  r2o.name_server = ns.endpoint();
  Port r2(r2o);
  expect_exact(replay_as_acceptor(at(13), [&](Socket s) { pub.serve(std::move(s)); }));
  expect_exact(replay_as_acceptor(at(14), [&](Socket s) { pub.serve(std::move(s)); }));
  expect_exact(replay_as_acceptor(at(18), [&](Socket s) { pub.serve(std::move(s)); }));
  expect_exact(replay_as_acceptor(at(19), [&](Socket s) { pub.serve(std::move(s)); }));
  EXPECT_FALSE(pub.has_output("/r2"));
  expect_exact(replay_as_acceptor(at(20), [&](Socket s) { pub.serve(std::move(s)); }));
  EXPECT_TRUE(pub.has_output("/r2"));
  expect_exact(replay_as_acceptor(at(22), [&](Socket s) { pub.serve(std::move(s)); }));
  expect_exact(replay_as_acceptor(at(23), [&](Socket s) { pub.serve(std::move(s)); }));
  EXPECT_FALSE(pub.has_output("/r2"));

  Port r2_read(port_named("/r2", 10007));
  expect_exact(replay_as_acceptor(at(15), [&](Socket s) { r2_read.serve(std::move(s)); }));
  expect_exact(replay_as_acceptor(at(21), [&](Socket s) { r2_read.serve(std::move(s)); }));
  const auto frames = r2_read.input().drain();
  ASSERT_EQ(frames.size(), 6u);
  EXPECT_EQ(decode_binary(frames[0].content), bottle_three());
  EXPECT_EQ(decode_binary(frames[5].content), bottle_one(30));
  EXPECT_TRUE(r2_read.errors().empty());
}

// ---- rpc-motor.trace --------------------------------------------------------------------------

const char* kMotorReplies[] = {
    "[is] [axes] 5 [tsta] 0 1797090422.88787293434 [ok]",
    "[is] [enc] 0.0 [tsta] 1 1797090422.88806533813 [ok]",
    "[ok]",
    "[is] [axes] 5 [tsta] 2 1797090423.18929457664 [ok]",
    "[is] [enc] 45.0 [tsta] 3 1797090423.18951582909 [ok]",
    "[ok]",
    "[is] [axes] 5 [tsta] 4 1797090423.57749605179 [ok]",
    "[is] [vmos] (30.0 -5.0 0.5 0.0 2.25) [tsta] 5 1797090425.04519295692 [ok]",
    "[is] [cmds] ([vel] [vel] [vel] [vel] [vel]) [tsta] 6 1797090425.04585576057 [ok]",
};

Bottle velocity_command(double first) {
  return {Value::list({Value::vocab("vmos")}),
          Value::list({Value::float64(first), Value::float64(-5), Value::float64(0.5), Value::float64(0),
                       Value::float64(2.25)})};
}

TEST(TraceReplay, RpcMotorClient) {
  PERISKIN_REQUIRE_TRACE(path, "rpc-motor.trace");
  const auto all = read_trace(path);
  ASSERT_EQ(all.size(), 7u);
  auto query = [](const char* name) {
    return [name](const Endpoint& ep) { EXPECT_TRUE(NameClient(ep, plain_client()).query(name)); };
  };
  expect_exact(replay_as_opener(pick(all, {1}), query("/motor/rpc:i")));
  auto binary_rpc = [](const char* sender, std::vector<std::string> requests, std::size_t first_reply) {
    return [=](const Endpoint& ep) {
      Connection c = Connection::open(ep, sender, Carrier::Tcp, kWait);
      for (std::size_t i = 0; i < requests.size(); ++i) {
        const WireEvent reply = c.request(parse_text(requests[i]), kWait);
        EXPECT_EQ(to_text(decode_binary(reply.content)), kMotorReplies[first_reply + i]);
      }
      c.quit(kWait);
    };
  };
  expect_exact(replay_as_opener(pick(all, {2}),
                                binary_rpc("/tracer/rpc", {"[get] [axes]", "[get] [enc] 0", "[set] [pos] 0 45.0"}, 0)));
  expect_exact(replay_as_opener(pick(all, {3}), [](const Endpoint& ep) {
    TextRpcClient c(ep, "/tracer/textrpc", kWait);
    EXPECT_EQ(c.request("[get] [axes]"), kMotorReplies[3]);
    EXPECT_EQ(c.request("[get] [enc] 0"), kMotorReplies[4]);
    EXPECT_EQ(c.request("[set] [icmd] [cmds] ([vel] [vel] [vel] [vel] [vel])"), "[ok]");
    c.quit();
  }));
  expect_exact(replay_as_opener(pick(all, {4}), binary_rpc("anon_rpc", {"[get] [axes]"}, 6)));
  expect_exact(replay_as_opener(pick(all, {5}), query("/motor/command:i")));
  expect_exact(replay_as_opener(pick(all, {6}), [](const Endpoint& ep) {
    Connection c = Connection::open(ep, "/tracer/cmd:o", Carrier::FastTcp, kWait);
    for (double v : {10.0, 20.0, 30.0}) c.write_message(encode_bottle_message(encode_binary(velocity_command(v))), kWait);
    c.quit(kWait);
  }));
  expect_exact(replay_as_opener(pick(all, {7}), [](const Endpoint& ep) {
    TextRpcClient c(ep, "/tracer/check", kWait);
    EXPECT_EQ(c.request("[get] [vmos]"), kMotorReplies[7]);
    EXPECT_EQ(c.request("[get] [icmd] [cmds]"), kMotorReplies[8]);
    c.quit();
  }));
}

TEST(TraceReplay, RpcMotorServerPorts) {
  PERISKIN_REQUIRE_TRACE(path, "rpc-motor.trace");
  const auto all = read_trace(path);
  NameRegistry reg(kRecordedServer);
  seed(reg, {{"/motor/rpc:i", 10002}, {"/motor/command:i", 10003}});
  expect_exact(serve_names(all[0], reg));
  expect_exact(serve_names(all[4], reg));
  Port rpc(port_named("/motor/rpc:i", 10002));
  std::size_t next = 0;
  rpc.set_reply_handler([&](const Bottle&) -> std::optional<Bottle> { return parse_text(kMotorReplies[next++]); });
  for (int n : {2, 3, 4}) {
    expect_exact(replay_as_acceptor(all[static_cast<std::size_t>(n - 1)], [&](Socket s) { rpc.serve(std::move(s)); }), n);
  }
  Port command(port_named("/motor/command:i", 10003));
  expect_exact(replay_as_acceptor(all[5], [&](Socket s) { command.serve(std::move(s)); }));
  const auto commands = command.input().drain();
  ASSERT_EQ(commands.size(), 3u);
  EXPECT_EQ(decode_binary(commands[2].content), velocity_command(30));
  expect_exact(replay_as_acceptor(all[6], [&](Socket s) { rpc.serve(std::move(s)); }));
  EXPECT_EQ(next, std::size(kMotorReplies));
}

}  // namespace
}  // namespace periskin::testing
