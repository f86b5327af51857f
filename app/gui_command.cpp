// periskin [SCENE.toml] [--size WxH] [--quality Q] [--restore] [--no-autosave]
//          [--frames N [--screenshot PNG] [--report FILE]]
//
// The interactive app: a GLFW window with the 3D view and the Dear ImGui panels,
// driven by app/ui/window_loop.h (queued keys, the World against the wall clock,
// rest while nothing changes, the quality level: auto unless --quality). The
// learned representation is autosaved (app/ui/autosave.h) every 10 s when it
// changed, on quit and on SIGINT/SIGTERM; --restore starts from the scene's
// autosave. --frames/--screenshot run a fixed number of frames and save the
// window's last frame, and --report writes what the run saw, for scripted tests of
// the real window under Xvfb; such runs never touch autosaves.
#include <imgui.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>

#include "app/cli/args.h"
#include "app/cli/scene_messages.h"
#include "app/command.h"
#include "app/window_run.h"
#include "app/ui/app_state.h"
#include "app/ui/autosave.h"
#include "app/ui/frame.h"
#include "app/ui/imgui_setup.h"
#include "app/ui/window_loop.h"
#include "core/error.h"
#include "core/file_io.h"
#include "core/image.h"
#include "core/resources.h"
#include "render/window.h"

namespace periskin::app {
namespace {

volatile std::sig_atomic_t g_stop_requested = 0;
extern "C" void request_stop(int) {
  g_stop_requested = 1;
}

// The scene's autosave, unless the run is scripted or asked for none.
std::shared_ptr<Autosave> make_autosave(const AppState& state, bool restore, double now) {
  const auto dir = autosave_directory(std::getenv("XDG_DATA_HOME"), std::getenv("HOME"));
  if (dir.empty()) {
    std::fprintf(stderr, "periskin: no HOME or XDG_DATA_HOME: autosave is off\n");
    return nullptr;
  }
  auto autosave = std::make_shared<Autosave>(autosave_file(dir, state.scene), *state.world, now);
  if (restore) {
    if (!autosave->available())
      throw Error("no autosave to restore for this scene", {autosave->file().string()});
    std::printf("%s\n", autosave->restore(*state.world).c_str());
  }
  return autosave;
}

// key=value lines: what a scripted run of the window ended with (tests read it).
void write_report(const std::filesystem::path& file, const AppState& state, int frames,
                  const std::map<int, int>& key_presses) {
  std::ostringstream out;
  out << "frames=" << frames << "\n"
      << "fps=" << state.ui.fps << "\n"
      << "frame_cpu_ms=" << state.ui.frame_cpu_ms << "\n"
      << "quality=" << state.ui.quality.describe() << "\n"
      << "renderer=" << state.ui.renderer << "\n"
      << "help=" << state.ui.help << "\n"
      << "panels=" << state.ui.panels_visible << "\n"
      << "paused=" << state.stepper.paused() << "\n"
      << "time=" << state.world->time() << "\n"
      << "speed=" << state.stepper.speed() << "\n"
      << "achieved_speed=" << state.stepper.achieved_speed() << "\n";
  for (const auto& [key, count] : key_presses) out << "key_" << key << "=" << count << "\n";
  write_file_atomic(file, out.str());
}

int gui_main(const std::vector<std::string>& argv) {
  Args args(argv,
            {{"size", true, "window size (default 1280x720)", "WxH"},
             {"restore", false, "start from this scene's autosaved representation"},
             {"no-autosave", false, "never write the autosave (nor read it)"},
             {"frames", true, "run this many frames, then quit (smoke tests; no autosave)", "N"},
             {"screenshot", true, "with --frames: save the last frame to this PNG", "PNG"},
             {"report", true,
              "with --frames: write frames, fps, quality, key presses and toggles here", "FILE"},
             {"quality", true, "auto (default: fast on software GL), high or fast", "Q"}},
            /*allow_positional=*/true);
  if (args.help()) {
    std::printf(
        "usage: periskin [SCENE.toml] [--size WxH] [--quality auto|high|fast] [--restore] "
        "[--no-autosave] [--frames N [--screenshot PNG] [--report FILE]]\n\n%s",
        args.usage().c_str());
    return kExitOk;
  }
  if (args.positional().size() > 1) throw UsageError("one scene file at most");
  const std::string scene_file = args.positional().empty()
                                     ? resource_file("scenes", "default.toml").string()
                                     : args.positional().front();
  const auto frames = args.integer("frames", 1, 1000000);
  const auto screenshot = args.value("screenshot");
  if (screenshot && !frames) throw UsageError("--screenshot needs --frames");
  const auto report = args.value("report");
  if (report && !frames) throw UsageError("--report needs --frames");
  const QualityChoice quality =
      parse_quality_choice(args.choice("quality", quality_choice_names()).value_or("auto"))
          .value_or(QualityChoice::Auto);
  const bool autosave_on = !frames && !args.flag("no-autosave");
  if (args.flag("restore") && !autosave_on)
    throw UsageError("--restore needs the autosave (no --frames, no --no-autosave)");
  auto [width, height] = args.size("size").value_or(std::make_pair(1280, 720));

  AppState state = AppState::load(scene_file);
  print_scene_messages("gui", state.scene);
  if (autosave_on) open_autosave(state, args.flag("restore"));
  return run_window(state, WindowRun{width, height, frames, screenshot, report, quality});
}

}  // namespace

void open_autosave(AppState& state, bool restore) {
  state.autosave = make_autosave(state, restore, 0.0);
  if (state.autosave && !restore && state.autosave->available())
    state.message(
        "an autosave of this scene exists: Parameters > Restore the autosave (or --restore)", 0.0,
        10.0);
}

int run_window(AppState& state, const WindowRun& run) {
  const int width = run.width, height = run.height;
  const auto& frames = run.frames;
  const auto& screenshot = run.screenshot;
  const auto& report = run.report;
  const QualityChoice quality = run.quality;
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  // No samples of its own: high draws into a multisampled framebuffer (window_loop.h).
  Window window(width, height, "Periskin - " + state.scene.name, 0);
  window.make_current();

  ImGuiContext* imgui = create_imgui_context();
  int exit_code = kExitOk;
  std::map<int, int> key_presses;
  int frames_drawn = 0;
  {
    WindowLoopOptions options;
    options.quality = quality;
    options.scripted = frames.has_value();
    WindowLoop loop(state, window, options);
    bool last_frame = false;
    loop.before_swap = [&] {
      if (!state.screenshot_request && !(last_frame && screenshot)) return;
      const std::filesystem::path path =
          last_frame && screenshot ? std::filesystem::path(*screenshot) : *state.screenshot_request;
      try {
        write_png(path, loop.read_pixels());
        state.message("screenshot saved to " + path.string(), loop.now());
        std::printf("%s\n", path.c_str());
      } catch (const Error& e) {
        state.message(e.what(), loop.now(), 10.0);
        if (last_frame) exit_code = kExitFailure;
      }
      state.screenshot_request.reset();
    };
    while (!window.should_close() && !g_stop_requested) {
      last_frame = frames && loop.frames_drawn() + 1 >= *frames;
      loop.iterate();
      if (loop.result().quit || (frames && loop.frames_drawn() >= *frames)) break;
    }
    key_presses = loop.key_presses();
    frames_drawn = loop.frames_drawn();
  }
  if (report) write_report(*report, state, frames_drawn, key_presses);
  if (state.autosave) {
    const double now =
        std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
    if (state.autosave->flush(*state.world, now))
      std::printf("autosaved to %s\n", state.autosave->file().c_str());
    if (!state.autosave->last_error().empty())
      std::fprintf(stderr, "periskin: autosave failed: %s\n", state.autosave->last_error().c_str());
  }
  ImGui::DestroyContext(imgui);
  return exit_code;
}

namespace {
const CommandRegistration kGui({"gui", "the interactive app (the default: periskin [SCENE.toml])",
                                gui_main});

}  // namespace
}  // namespace periskin::app
