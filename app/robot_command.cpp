// periskin connect [SCENE] [--name-server HOST:PORT] [--robot PREFIX] [--events PORT] [--point PORT]
//                  [--threshold V] [--record DIR] [--duration S --out DIR [--screenshot PNG]]
// periskin replay LOG_DIR [SCENE] [--speed X] [--duration S] [--out DIR [--screenshot PNG]]
//
// The app on a real iCub over YARP, or on a dataDumper log: the World's body and perception are
// the robot's (sim/robot_session.h), nothing is simulated, learning and activation run on what
// the robot sends, and Periskin's outputs are served on /periskin/... while connected. The
// window opens with the Connect panel. With --out (and, for connect, --duration) it runs
// headless instead and writes, in DIR:
//   summary.md    the ports (state, messages, rate, last message, errors), the frames taken,
//                 the robot lost and found again, what was learned ("Run completed" ends it)
//   events.csv    the World's events and the link's (lost, back), in World time
//   touches.csv   every taxel that was touched: part, slot, ticks touched, highest value
//   representation.pps   what was learned
// A live run is paced by the wall clock (the robot streams in real time); a replay runs as fast
// as the machine allows, deterministic for the log.
#include <chrono>
#include <cstdio>
#include <map>
#include <sstream>
#include <thread>

#include "app/cli/args.h"
#include "app/cli/scene_messages.h"
#include "app/command.h"
#include "app/ui/app_state.h"
#include "app/ui/headless.h"
#include "app/ui/user_actions.h"
#include "app/window_run.h"
#include "core/file_io.h"
#include "core/limits.h"
#include "core/resources.h"
#include "pps/pps_file.h"

namespace periskin::app {
namespace {

std::vector<Args::Spec> common_specs() {
  return {{"duration", true, "headless: World seconds to run", "S"},
          {"out", true, "headless: output directory", "DIR"},
          {"screenshot", true, "headless: the last frame, with the panels, to this PNG", "PNG"},
          {"size", true, "window / screenshot size (default 1280x720)", "WxH"},
          {"frames", true, "window: run this many frames, then quit (smoke tests)", "N"},
          {"window-shot", true, "window: with --frames, save the last frame to this PNG", "PNG"},
          {"quality", true, "window: auto (default: fast on software GL), high or fast", "Q"},
          {"threshold", true, "contact threshold, skin value 0..255 (default 5)", "V"}};
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string cell(std::string s) {
  for (char& c : s)
    if (c == '|' || c == '\n') c = ' ';
  return s.empty() ? "-" : s;
}

struct Headless {
  double duration = 0;
  std::filesystem::path out;
  std::optional<std::string> screenshot;
  bool realtime = false;  // live: paced by the wall clock
  int width = 1280, height = 720;
};

// Runs the World on the robot headless and writes the outputs listed at the top.
int run_headless(AppState& state, const Headless& h, const std::string& command) {
  World& world = *state.world;
  RobotSession& robot = *state.robot;
  std::filesystem::create_directories(h.out);
  std::filesystem::remove(h.out / "summary.md");  // until this run's, no complete run here
  AtomicFileStream events_file(h.out / "events.csv");
  std::ostream& events = events_file.stream();
  events << "time,event\n";
  std::vector<std::vector<std::uint64_t>> touched_ticks;
  std::vector<std::vector<double>> highest;
  for (const auto& s : world.skin_state()) {
    touched_ticks.emplace_back(s.pressure.size(), 0);
    highest.emplace_back(s.pressure.size(), 0.0);
  }
  std::uint64_t events_done = 0;
  bool was_connected = false, ever_connected = false;
  std::uint64_t losses = 0, returns = 0;
  auto flush_events = [&]() {
    const auto& ev = world.events();
    const std::uint64_t fresh = world.events_logged() - events_done;
    for (std::size_t i = ev.size() - std::min<std::uint64_t>(fresh, ev.size()); i < ev.size(); ++i)
      events << ev[i].time << "," << quoted(ev[i].text) << "\n";
    events_done = world.events_logged();
  };
  const auto wall0 = std::chrono::steady_clock::now();
  const auto total_ticks = static_cast<long long>(std::llround(h.duration / World::kTimeStep));
  for (long long tick = 0; tick < total_ticks; ++tick) {
    if (h.realtime) {
      // The robot streams in real time: a tick may not run ahead of the wall clock.
      while (std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count() <
             world.time())
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    world.step();
    robot.publish(world);
    const auto& skin = world.skin_state();
    for (std::size_t p = 0; p < skin.size(); ++p)
      for (std::size_t s = 0; s < skin[p].pressure.size(); ++s)
        if (skin[p].pressure[s] > 0) {
          ++touched_ticks[p][s];
          highest[p][s] = std::max(highest[p][s], skin[p].pressure[s]);
        }
    const bool connected = robot.feed().all_connected();
    if (connected != was_connected) {
      if (connected) {
        if (ever_connected) ++returns;
        ever_connected = true;
      } else if (ever_connected) {
        ++losses;
      }
      if (ever_connected)
        events << world.time() << "," << quoted(robot.feed().summary()) << "\n";
      was_connected = connected;
    }
    if (tick % 500 == 499) flush_events();
  }
  flush_events();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  events_file.commit();

  AtomicFileStream touches_file(h.out / "touches.csv");
  touches_file.stream() << "part,slot,ticks,highest\n";
  for (std::size_t p = 0; p < touched_ticks.size(); ++p)
    for (std::size_t s = 0; s < touched_ticks[p].size(); ++s)
      if (touched_ticks[p][s] > 0)
        touches_file.stream() << world.skin().parts()[p].name << "," << s << ","
                              << touched_ticks[p][s] << "," << highest[p][s] << "\n";
  touches_file.commit();
  save_representation(h.out / "representation.pps", world.pps().representation());
  if (h.screenshot) {
    HeadlessRenderer renderer(true);
    state.ui.headless = true;
    write_png(*h.screenshot, renderer.render(state, h.width, h.height));
  }

  const RobotFeed& feed = robot.feed();
  std::ostringstream md;
  md << "# periskin " << command << ": " << state.scene.name << "\n\n"
     << "- " << feed.summary() << "\n"
     << "- World: " << world.time() << " s (" << world.ticks() << " ticks) in " << wall
     << " s wall\n"
     << "- frames taken: " << feed.joint_frames() << " joints, " << feed.skin_frames()
     << " skin, " << feed.object_messages() << " objects; bad frames: " << feed.errors_seen()
     << "\n"
     << "- robot lost " << losses << " times, back " << returns << " times\n"
     << "- contact onsets: " << world.counters().contacts
     << "; learned events: " << world.counters().learned_events << "\n";
  if (const RobotOutputs* o = robot.outputs()) md << "- served: " << o->events_port_name() << " and skinGui\n";
  if (!robot.outputs_error().empty()) md << "- " << robot.outputs_error() << "\n";
  if (const RobotLink* link = feed.link()) {
    md << "\n| port | kind | state | messages | rate [Hz] | connects | last message | last error |\n"
       << "|---|---|---|---|---|---|---|---|\n";
    for (const auto& row : link->ports())
      md << "| " << row.port << " | " << row.kind << " | " << net::link_state_name(row.status.state)
         << " | " << row.status.messages << " | " << row.status.rate_hz << " | "
         << row.status.connects << " | " << cell(row.status.last_message.substr(0, 60)) << " | "
         << cell(row.status.last_error) << " |\n";
  } else if (const LogReplay* replay = feed.replay()) {
    md << "\n| port (replayed) |\n|---|\n";
    for (const std::string& p : replay->ports()) md << "| " << p << " |\n";
    md << "\nreplayed " << replay->position() << " of " << replay->duration() << " s at "
       << replay->speed() << "x" << (replay->unmapped_taxels() ? ", taxels not on this skin: " : "")
       << (replay->unmapped_taxels() ? std::to_string(replay->unmapped_taxels()) : "") << "\n";
  }
  if (!feed.recent_errors().empty()) {
    md << "\nLast bad frames:\n\n";
    for (const std::string& e : feed.recent_errors()) md << "- " << e << "\n";
  }
  md << "\nRun completed: every output this run writes is in place.\n";
  write_file_atomic(h.out / "summary.md", md.str());
  std::printf("%s\n", h.out.c_str());
  return kExitOk;
}

// The window's settings: size, quality, and the smoke tests' frames and last frame.
WindowRun window_run(const Args& args, int width, int height) {
  WindowRun run;
  run.width = width;
  run.height = height;
  run.frames = args.integer("frames", 1, 1000000);
  run.screenshot = args.value("window-shot");
  if (run.screenshot && !run.frames) throw UsageError("--window-shot needs --frames");
  run.quality = parse_quality_choice(args.choice("quality", quality_choice_names()).value_or("auto"))
                    .value_or(QualityChoice::Auto);
  return run;
}

// The scene (default: scenes/default.toml) with the Connect panel open.
AppState robot_app(const std::vector<std::string>& scenes, const std::string& command) {
  if (scenes.size() > 1) throw UsageError("one scene file at most");
  const std::string scene_file =
      scenes.empty() ? resource_file("scenes", "default.toml").string() : scenes.front();
  AppState state = AppState::load(scene_file);
  print_scene_messages(command, state.scene);
  state.ui.connect_panel = true;
  return state;
}

int connect_main(const std::vector<std::string>& argv) {
  std::vector<Args::Spec> specs = common_specs();
  specs.push_back({"name-server", true, "the YARP name server (default: yarp.conf)", "HOST:PORT"});
  specs.push_back({"robot", true, "robot prefix: icub (default), icubSim", "PREFIX"});
  specs.push_back({"events", true, "visuoTactileWrapper's visual events port to read", "PORT"});
  specs.push_back({"point", true, "a port of plain \"x y z\" points to read", "PORT"});
  specs.push_back({"record", true, "record every port read to dumper logs in DIR", "DIR"});
  specs.push_back({"no-autosave", false, "never write the autosave (window)"});
  Args args(argv, specs, /*allow_positional=*/true);
  if (args.help()) {
    std::printf(
        "usage: periskin connect [SCENE] [--name-server HOST:PORT] [--robot PREFIX] [--events PORT]\n"
        "                        [--point PORT] [--record DIR] [--duration S --out DIR]\n\n%s",
        args.usage().c_str());
    return kExitOk;
  }
  const auto duration = args.number("duration", 0, limits::kMaxRunDuration);
  const auto out = args.value("out");
  if (duration.has_value() != out.has_value())
    throw UsageError("headless runs need both --duration and --out");
  if (args.value("screenshot") && !out) throw UsageError("--screenshot needs --out");
  for (const char* port : {"events", "point"})
    if (auto p = args.value(port); p && (p->empty() || p->front() != '/'))
      throw UsageError(std::string("--") + port + ": a port name starts with '/': '" + *p + "'");

  AppState state = robot_app(args.positional(), "connect");
  ConnectControls& c = state.ui.connect;
  if (auto ns = args.value("name-server")) std::snprintf(c.name_server, sizeof c.name_server, "%s", ns->c_str());
  if (auto r = args.value("robot")) std::snprintf(c.robot, sizeof c.robot, "%s", r->c_str());
  RobotLinkOptions link = robot_link_options(state);  // a bad flag or no name server: exit 2
  if (auto e = args.value("events")) link.events_port = *e;
  if (auto p = args.value("point")) link.point_port = *p;
  RobotSessionOptions options;
  state.robot = RobotSession::connect(*state.world, link, options);
  if (auto t = args.number("threshold", 0, 255)) state.robot->feed().params().contact_threshold = *t;
  if (auto r = args.value("record")) {
    std::snprintf(c.record_directory, sizeof c.record_directory, "%s", r->c_str());
    state.robot->start_recording(*r);
  }
  std::fprintf(stderr, "periskin connect: /%s at %s (%s)\n", link.robot.c_str(),
               link.name_server.to_string().c_str(), c.name_server_found_in.c_str());
  auto [width, height] = args.size("size").value_or(std::make_pair(1280, 720));
  if (out) {
    Headless h{*duration, *out, args.value("screenshot"), true, width, height};
    return run_headless(state, h, "connect");
  }
  const WindowRun run = window_run(args, width, height);
  if (!args.flag("no-autosave") && !run.frames) open_autosave(state, false);
  return run_window(state, run);
}

int replay_main(const std::vector<std::string>& argv) {
  std::vector<Args::Spec> specs = common_specs();
  specs.push_back({"speed", true, "the log's speed on the World's clock (default 1)", "X"});
  specs.push_back({"name-server", true, "serve Periskin's outputs at this name server", "HOST:PORT"});
  Args args(argv, specs, /*allow_positional=*/true);
  if (args.help()) {
    std::printf(
        "usage: periskin replay LOG_DIR [SCENE] [--speed X] [--duration S] [--out DIR]\n\n%s",
        args.usage().c_str());
    return kExitOk;
  }
  if (args.positional().empty()) throw UsageError("LOG_DIR is required");
  const std::filesystem::path log = args.positional().front();
  const std::vector<std::string> scenes(args.positional().begin() + 1, args.positional().end());
  const double speed = args.number("speed", 0.1, 100).value_or(1.0);
  const auto duration = args.number("duration", 0, limits::kMaxRunDuration);
  const auto out = args.value("out");
  if (duration && !out) throw UsageError("--duration needs --out (headless)");
  if (args.value("screenshot") && !out) throw UsageError("--screenshot needs --out");

  AppState state = robot_app(scenes, "replay");
  RobotSessionOptions options;
  if (auto ns = args.value("name-server")) options.outputs.name_server = net::parse_host_port(*ns, "--name-server");
  state.robot = RobotSession::replay(*state.world, log, options);
  state.robot->feed().replay()->set_speed(speed);
  if (auto t = args.number("threshold", 0, 255)) state.robot->feed().params().contact_threshold = *t;
  const double whole = state.robot->feed().replay()->duration() / speed + 0.1;
  std::fprintf(stderr, "periskin replay: %s, %.1f s at %.2gx\n", log.c_str(),
               state.robot->feed().replay()->duration(), speed);
  auto [width, height] = args.size("size").value_or(std::make_pair(1280, 720));
  if (out) {
    Headless h{duration.value_or(whole), *out, args.value("screenshot"), false, width, height};
    return run_headless(state, h, "replay");
  }
  return run_window(state, window_run(args, width, height));
}

const CommandRegistration kConnect({"connect", "the app on a real iCub over YARP (its joints, skin and visual events)",
                                    connect_main});
const CommandRegistration kReplay({"replay", "the app on a YARP dataDumper log of a robot", replay_main});

}  // namespace
}  // namespace periskin::app
