// periskin run --scene FILE [--duration S] [--out DIR] [--seed N] [--log PART:SLOT]...
// periskin run --replay SESSION [--out DIR] [--log PART:SLOT]...
//
// A replay runs the session's scene with its seed to the tick the recording ended,
// making the World requests the user's actions made at their ticks (session_record.h):
// the same representation.pps and summary.md (but its wall-clock figures) as the
// recording; it takes no screenshots and does not stop early.
//
// Runs a scene headless as fast as the machine allows (deterministic for the
// scene and seed) and writes, in DIR:
//   representation.pps   the learned representation (Periskin's own format)
//   representation.ini   the same in the original code's .ini format
//   taxels.csv           time, then D, activation and pressure of every logged taxel
//   events.csv           contacts, learning, refusals
//   shot-<t>.png         screenshots at the scene's [run] screenshots times
//   eyes-<t>.png         with [perception] mode = "stereo": both eye images at those times
//                        with what the stereo pipeline made of them (the paper's Fig. 4)
//   control.png          with a controller on: the paper's Fig. 10/11 (distance and
//                        activation of the voting taxels, commanded motion, touches)
//   summary.md           what ran, how fast, what was learned, how each approach ended;
//                        written last and removed first, so that a directory with a
//                        summary.md holds one complete run ("Run completed" ends it)
//
// Every output is written to a temporary file with a unique name and renamed into place
// when complete: two runs into the same directory never collide, and a killed run
// leaves the earlier files whole (but no summary.md: the set is not complete).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>

#include "app/cli/args.h"
#include "app/cli/control_figure.h"
#include "app/cli/eye_figure.h"
#include "app/cli/eyes_summary.h"
#include "app/cli/progress.h"
#include "app/cli/run_summary.h"
#include "app/cli/scene_messages.h"
#include "app/command.h"
#include "app/ui/app_state.h"
#include "app/ui/eye_cameras.h"
#include "app/ui/headless.h"
#include "app/ui/session_record.h"
#include "core/file_io.h"
#include "core/limits.h"
#include "core/resources.h"
#include "perception/stereo_perception.h"
#include "pps/ini_format.h"
#include "pps/pps_file.h"

namespace periskin::app {
namespace {

std::string csv_number(double v) {
  if (!std::isfinite(v)) return "";
  std::ostringstream s;
  s << std::setprecision(6) << v;
  return s.str();
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

// Both eyes with what the pipeline made of them, at the screenshot time `time`.
void write_eye_figure(const std::filesystem::path& out, double time, const RenderedEyes& eyes,
                      const StereoPipeline& pipeline, const std::string& scene_name) {
  std::ostringstream name, title;
  name << "eyes-" << std::fixed << std::setprecision(1) << time << ".png";
  title << scene_name << ": the robot's eyes at " << std::fixed << std::setprecision(2)
        << eyes.stamp() << " s";
  write_png(out / name.str(), stereo_figure(eyes.left(), eyes.right(), pipeline.overlay(Eye::Left),
                                            pipeline.overlay(Eye::Right), title.str()));
}

int run_main(const std::vector<std::string>& argv) {
  Args args(
      argv,
      {{"scene", true, "scene file (required)", "FILE"},
       {"duration", true, "simulated seconds (default: the scene's [run] duration)", "S"},
       {"out", true, "output directory (default: out/<scene name>)", "DIR"},
       {"seed", true, "random seed (default: the scene's)", "N"},
       {"log", true, "also log this taxel, e.g. l_forearm:3 (comma-separated list)", "PART:SLOT"},
       {"size", true, "screenshot size (default: the scene's [view] size)", "WxH"},
       {"replay", true, "replay a recorded session (periskin --record DIR: DIR/session.txt)",
        "SESSION"}},
      /*allow_positional=*/true);
  if (args.help()) {
    std::printf(
        "usage: periskin run --scene FILE [--duration S] [--out DIR] [--seed N] [--log "
        "PART:SLOT]\n       periskin run --replay SESSION [--out DIR] [--log PART:SLOT]\n\n%s",
        args.usage().c_str());
    return kExitOk;
  }
  std::string scene_file = args.value("scene").value_or("");
  if (!args.positional().empty()) {
    if (!scene_file.empty() || args.positional().size() > 1)
      throw UsageError("unexpected argument '" + args.positional().back() + "'");
    scene_file = args.positional().front();
  }
  std::optional<Session> session;
  if (const auto replay = args.value("replay")) {
    if (!scene_file.empty()) throw UsageError("--replay takes its scene from the session");
    if (args.value("duration") || args.value("seed"))
      throw UsageError("--replay takes its duration and seed from the session");
    session = load_session(*replay);
    for (const auto& [tick, what] : session->unrecorded)
      std::fprintf(stderr,
                   "periskin run: warning: the session changed %s at %.3f s, which it could not "
                   "record: the replay differs from there on\n",
                   what.c_str(), static_cast<double>(tick) * World::kTimeStep);
    scene_file = session->scene_file;
  }
  if (scene_file.empty()) throw UsageError("--scene FILE is required");

  SceneDescription scene =
      session ? session_scene(*session) : load_scene(scene_file, RobotModel::icub_v2());
  print_scene_messages("run", scene);
  if (auto d = args.number("duration", 0, limits::kMaxRunDuration)) scene.run.duration = *d;
  if (auto s = args.integer("seed", 0, (1LL << 62))) scene.seed = static_cast<std::uint64_t>(*s);
  if (session) {
    scene.run.duration = static_cast<double>(session->end_tick) * World::kTimeStep;
    scene.run.screenshots.clear();
    scene.run.stop_after_showers = false;
  }
  if (auto list = args.value("log")) {
    std::stringstream ss(*list);
    std::string item;
    while (std::getline(ss, item, ',')) {
      const auto ref = parse_taxel_ref(item);
      if (!ref)
        throw UsageError("--log: '" + item +
                         "' is not a taxel (write PART:SLOT, e.g. l_forearm:3)");
      scene.probes.push_back(*ref);
    }
    if (scene.probes.size() > static_cast<std::size_t>(limits::kMaxLoggedTaxels))
      throw UsageError("--log: more than " + std::to_string(limits::kMaxLoggedTaxels) +
                       " logged taxels");
  }
  int width = scene.view.width, height = scene.view.height;
  if (auto sz = args.size("size")) std::tie(width, height) = *sz;
  const std::filesystem::path out = args.value("out").value_or(
      (std::filesystem::path("out") / std::filesystem::path(scene_file).stem()).string());
  AppState state = AppState::from_scene(scene);
  World& world = *state.world;
  for (const TaxelRef& t : scene.probes)
    if (!world.find_taxel(t))
      throw UsageError("logged taxel " + to_string(t) + " does not exist on this skin");

  std::filesystem::create_directories(out);
  // The marker of a complete set goes first: until this run's summary.md, the directory
  // holds no complete run.
  std::filesystem::remove(out / "summary.md");

  std::vector<double> shots = scene.run.screenshots;
  std::sort(shots.begin(), shots.end());
  // The robot's eyes look through this run's GL context: for a stereo scene, a session
  // that switched to the eyes, and the screenshots of an open Eyes panel. The perception
  // is looked up when needed: a replayed session may switch it.
  const auto stereo_now = [&] {
    return dynamic_cast<const StereoPerception*>(&world.perception());
  };
  const bool stereo = stereo_now() != nullptr;
  const bool switches =
      session && std::any_of(session->events.begin(), session->events.end(),
                             [](const SessionEvent& e) { return e.verb == "perception"; });
  const bool eyes_shown = !shots.empty() && scene.run.screenshot_ui && state.ui.eyes_panel;
  std::unique_ptr<HeadlessRenderer> renderer;
  if (!shots.empty() || stereo || switches)
    renderer = std::make_unique<HeadlessRenderer>(scene.run.screenshot_ui);
  std::unique_ptr<RenderedEyes> eyes;
  if (stereo || switches || eyes_shown) {
    eyes = std::make_unique<RenderedEyes>(renderer->renderer());
    world.set_eye_image_source(eyes.get());
  }
  // What the eyes saw, pair by pair, for summary.md (app/cli/eyes_summary.h).
  EyesTally eyes_tally;

  const bool controlled = scene.control_mode != ControlMode::Off;
  ControlTrace trace(scene.run.log_period);

  AtomicFileStream taxels_file(out / "taxels.csv");
  AtomicFileStream events_file(out / "events.csv");
  std::ostream& taxels_csv = taxels_file.stream();
  std::ostream& events_csv = events_file.stream();
  taxels_csv << "time";
  for (const TaxelRef& t : world.probes().taxels()) {
    const std::string n = to_string(t);
    taxels_csv << "," << n << "_distance," << n << "_activation," << n << "_pressure";
  }
  taxels_csv << "\n";
  events_csv << "time,event\n";

  std::fprintf(stderr, "periskin run: %s, %.1f s simulated, seed %llu -> %s\n", scene_file.c_str(),
               scene.run.duration, static_cast<unsigned long long>(scene.seed), out.c_str());
  Progress progress("periskin run", scene.run.duration, "s simulated");
  const auto wall0 = std::chrono::steady_clock::now();
  const auto total_ticks =
      session ? static_cast<long long>(session->end_tick)
              : static_cast<long long>(std::llround(scene.run.duration / World::kTimeStep));
  std::optional<SessionPlayer> player;
  if (session) player.emplace(*session);
  double written_until = -1;  // time of the last CSV row
  std::uint64_t events_done = 0;
  std::size_t next_shot = 0;
  auto flush_logs = [&]() {
    // Probes: rows in time order (all probes share the schedule).
    // Probes share one schedule, so sample k of every probe has the same time. The
    // rings hold minutes of samples; flushing every half second loses none.
    const TaxelProbes& pr = world.probes();
    if (pr.size() > 0) {
      const auto& first = pr.samples(0);
      for (std::size_t k = 0; k < first.size(); ++k) {
        if (first[k].time <= written_until) continue;
        taxels_csv << csv_number(first[k].time);
        for (std::size_t i = 0; i < pr.size(); ++i) {
          const ProbeSample& s = pr.samples(i)[k];
          taxels_csv << "," << csv_number(s.distance) << "," << csv_number(s.activation) << ","
                     << csv_number(s.pressure);
        }
        taxels_csv << "\n";
        written_until = first[k].time;
      }
    }
    const auto& ev = world.events();
    const std::uint64_t fresh = world.events_logged() - events_done;
    for (std::size_t i = ev.size() - std::min<std::uint64_t>(fresh, ev.size()); i < ev.size(); ++i)
      events_csv << csv_number(ev[i].time) << "," << quoted(ev[i].text) << "\n";
    events_done = world.events_logged();
  };

  for (long long tick = 0; tick < total_ticks; ++tick) {
    while (next_shot < shots.size() && world.time() + 1e-9 >= shots[next_shot]) {
      std::ostringstream name;
      name << "shot-" << std::fixed << std::setprecision(1) << shots[next_shot] << ".png";
      write_png(out / name.str(), renderer->render(state, width, height));
      if (const auto* looking = stereo_now(); eyes && looking && eyes->pairs() > 0)
        write_eye_figure(out, shots[next_shot], *eyes, looking->pipeline(), scene.name);
      ++next_shot;
    }
    if (player) player->apply_due(state);
    world.step();
    if (controlled) trace.record(world);
    if (eyes) eyes_tally.after_tick(world);
    if (tick % 500 == 499) {
      flush_logs();
      progress.update(world.time());
      // A scene whose showers are over and whose objects are gone has nothing left to do.
      if (scene.run.stop_after_showers && !scene.showers.empty() && !world.showers_pending() &&
          world.objects().empty() && next_shot >= shots.size())
        break;
    }
  }
  while (next_shot < shots.size() && shots[next_shot] <= world.time() + 1e-9) {
    std::ostringstream name;
    name << "shot-" << std::fixed << std::setprecision(1) << shots[next_shot] << ".png";
    write_png(out / name.str(), renderer->render(state, width, height));
    if (const auto* looking = stereo_now(); eyes && looking && eyes->pairs() > 0)
      write_eye_figure(out, shots[next_shot], *eyes, looking->pipeline(), scene.name);
    ++next_shot;
  }
  if (player) player->apply_due(state);  // what the user did after the last tick
  flush_logs();
  progress.update(scene.run.duration);  // 100% also when the run ended early
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();

  taxels_file.commit();
  events_file.commit();
  save_representation(out / "representation.pps", world.pps().representation());
  if (controlled) {
    control_figure(world, trace, scene.name, scene.run.figure_window).save_png(out / "control.png");
    if (scene.run.figure_window)
      control_figure(world, trace, scene.name).save_png(out / "control-full.png");
  }
  export_ini_file(out / "representation.ini", world.pps().representation());

  // After the approaches: how the controller's modules reacted per approach, then the eyes.
  const std::string control_md = controlled ? approach_activation_section(world, trace) : "";
  const RunDescription description{scene.name, scene_file, scene.seed,
                                   wall,       controlled, control_md + eyes_tally.section(world)};
  write_file_atomic(out / "summary.md", run_summary(world, description));
  std::fprintf(stderr,
               "periskin run: %.1f s simulated in %.1f s (%.1fx real time), %llu learned events\n",
               world.time(), wall, wall > 0 ? world.time() / wall : 0.0,
               static_cast<unsigned long long>(world.counters().learned_events));
  std::printf("%s\n", out.c_str());
  return kExitOk;
}

const CommandRegistration kRun(
    {"run", "run a scene headless and write its learned representation, logs, pictures", run_main});

}  // namespace
}  // namespace periskin::app
