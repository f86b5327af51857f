// periskin [SCENE.toml] [--size WxH] [--quality Q] [--projector] [--restore] [--no-autosave]
//          [--record DIR] [--frames N [--screenshot PNG] [--report FILE]]
// periskin lesson NAME | --list   (the same window, on a lesson of scenes/lessons/)
//
// The interactive app: a GLFW window with the 3D view and the Dear ImGui panels,
// driven by app/ui/window_loop.h (queued keys, the World against the wall clock,
// rest while nothing changes, the quality level: auto unless --quality). The
// learned representation is autosaved (app/ui/autosave.h) every 10 s when it
// changed, on quit and on SIGINT/SIGTERM; --restore starts from the scene's
// autosave. --frames/--screenshot run a fixed number of frames and save the
// window's last frame, and --report writes what the run saw, for scripted tests of
// the real window under Xvfb; such runs never touch autosaves. F12 records a video
// (app/ui/video_recorder.h); --record DIR records the session (app/ui/session_record.h).
#include <imgui.h>

#include <cctype>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>
#include <tuple>

#include "app/cli/args.h"
#include "app/cli/scene_messages.h"
#include "app/command.h"
#include "app/window_run.h"
#include "app/ui/app_state.h"
#include "app/ui/autosave.h"
#include "app/ui/frame.h"
#include "app/ui/imgui_setup.h"
#include "app/ui/interaction.h"
#include "app/ui/lesson_runner.h"
#include "app/ui/open_file.h"
#include "app/ui/window_layout.h"
#include "app/ui/session_record.h"
#include "app/ui/video_recorder.h"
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


// The window's flags, shared by "periskin [SCENE]" and "periskin lesson NAME".
std::vector<Args::Spec> window_flags() {
  return {{"size", true, "window size (default 1280x720)", "WxH"},
          {"projector", false, "projector mode: larger UI and taxels, a colour-blind safe palette"},
          {"restore", false, "start from this scene's autosaved representation"},
          {"no-autosave", false, "never write the autosave (nor read it)"},
          {"frames", true, "run this many frames, then quit (smoke tests; no autosave)", "N"},
          {"screenshot", true, "with --frames: save the last frame to this PNG", "PNG"},
          {"report", true,
           "with --frames: write frames, fps, quality, key presses and toggles here", "FILE"},
          {"quality", true, "auto (default: fast on software GL), high or fast", "Q"},
          {"record", true,
           "record the session into DIR (session.txt; replay: periskin run --replay)", "DIR"}};
}

// The window's settings from window_flags(); throws UsageError. The autosave is opened after
// the state is loaded (window_autosave).
WindowRun window_run(const Args& args) {
  WindowRun run;
  run.frames = args.integer("frames", 1, 1000000);
  run.screenshot = args.value("screenshot");
  if (run.screenshot && !run.frames) throw UsageError("--screenshot needs --frames");
  run.report = args.value("report");
  if (run.report && !run.frames) throw UsageError("--report needs --frames");
  run.quality = parse_quality_choice(args.choice("quality", quality_choice_names()).value_or("auto"))
                    .value_or(QualityChoice::Auto);
  if (args.flag("restore") && (run.frames || args.flag("no-autosave")))
    throw UsageError("--restore needs the autosave (no --frames, no --no-autosave)");
  std::tie(run.width, run.height) = args.size("size").value_or(std::make_pair(1280, 720));
  run.projector = args.flag("projector");
  run.record = args.value("record");
  return run;
}

// The scene's autosave, unless the run is scripted or asked for none.
void window_autosave(const Args& args, const WindowRun& run, AppState& state) {
  if (!run.frames && !args.flag("no-autosave")) open_autosave(state, args.flag("restore"));
}

int lesson_main(const std::vector<std::string>& argv);

int gui_main(const std::vector<std::string>& argv) {
  Args args(argv, window_flags(), /*allow_positional=*/true);
  if (args.help()) {
    std::printf(
        "usage: periskin [SCENE.toml] [--size WxH] [--quality auto|high|fast] [--projector] "
        "[--restore] [--no-autosave] [--record DIR] [--frames N [--screenshot PNG] [--report "
        "FILE]]\n\n%s",
        args.usage().c_str());
    return kExitOk;
  }
  if (args.positional().size() > 1) throw UsageError("one scene file at most");
  const std::string scene_file = args.positional().empty()
                                     ? resource_file("scenes", "default.toml").string()
                                     : args.positional().front();
  // A lesson file opens as its lesson (its progress kept), as `periskin lesson FILE` and a
  // drop on the window do.
  if (is_lesson_file(scene_file)) return lesson_main(argv);
  const WindowRun run = window_run(args);
  AppState state = AppState::load(scene_file);
  print_scene_messages("gui", state.scene);
  window_autosave(args, run, state);
  return run_window(state, run);
}

// periskin lesson NAME | --list
int lesson_main(const std::vector<std::string>& argv) {
  std::vector<Args::Spec> flags = window_flags();
  flags.push_back({"list", false, "list the lessons of the path (with your progress) and quit"});
  flags.push_back({"check", true,
                   "load a lesson file headless (its scene, steps, checks and actions), say what "
                   "it holds and quit: exit 2 with file:line:col when it is malformed",
                   "FILE"});
  Args args(argv, flags, /*allow_positional=*/true);
  if (args.help()) {
    std::printf("usage: periskin lesson NAME [--projector] [--size WxH] | --list | --check FILE\n\n"
                "NAME: a lesson's number (3), name (learning-from-contact) or file.\n\n%s",
                args.usage().c_str());
    return kExitOk;
  }
  const auto dir = lessons_directory();
  LessonProgress progress(
      LessonProgress::default_file(std::getenv("XDG_DATA_HOME"), std::getenv("HOME")));
  progress.load();
  if (const auto file = args.value("check")) {
    AppState state = AppState::from_scene(SceneDescription{});
    open_lesson(state, *file, 0.0);
    std::printf("%s: lesson \"%s\", %zu steps\n", file->c_str(),
                state.lesson->lesson().title.c_str(), state.lesson->steps());
    return kExitOk;
  }
  if (args.flag("list")) {
    int i = 0;
    for (const LessonEntry& e : lesson_catalog(dir)) {
      const std::string stem = e.file.stem().string();
      const auto dash = stem.find('-');
      std::printf("%d  %-26s %-28s %zu steps", ++i,
                  dash == std::string::npos ? stem.c_str() : stem.substr(dash + 1).c_str(),
                  e.title.c_str(), e.steps);
      if (progress.done(e.id) > 0) std::printf(", %zu done", progress.done(e.id));
      if (!e.error.empty()) std::printf("  (does not load: %s)", e.error.c_str());
      std::printf("\n");
    }
    return kExitOk;
  }
  if (args.positional().size() != 1) throw UsageError("name one lesson (periskin lesson --list)");
  const std::string& name = args.positional().front();
  auto numbered = name;
  if (name.size() == 1 && std::isdigit(static_cast<unsigned char>(name[0]))) numbered = "0" + name;
  const auto file = find_lesson(dir, numbered);
  if (!file) throw UsageError("no lesson '" + name + "' (periskin lesson --list)");
  WindowRun run = window_run(args);
  AppState state = AppState::from_scene(SceneDescription{});
  state.lesson_progress = std::make_shared<LessonProgress>(progress);
  open_lesson(state, *file, 0.0);
  run.title = "Periskin - " + state.lesson->lesson().title;
  window_autosave(args, run, state);
  return run_window(state, run);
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
  const auto& record_dir = run.record;
  const QualityChoice quality = run.quality;
  const std::filesystem::path layout_file =
      frames ? std::filesystem::path()
             : window_layout_file(std::getenv("XDG_CONFIG_HOME"), std::getenv("HOME"));
  {
    std::string warning;
    if (const auto layout = read_window_layout(layout_file, warning))
      restore_window_layout(state, *layout);
    if (!warning.empty()) {
      std::fprintf(stderr, "periskin: %s\n", warning.c_str());
      state.message(warning, 0.0, 10.0);
    }
  }
  if (run.projector) state.ui.projector = true;
  if (!frames && !state.lesson_progress)
    if (const auto f = LessonProgress::default_file(std::getenv("XDG_DATA_HOME"),
                                                    std::getenv("HOME"));
        !f.empty()) {
      state.lesson_progress = std::make_shared<LessonProgress>(f);
      if (const std::string e = state.lesson_progress->load(); !e.empty())
        std::fprintf(stderr, "periskin: %s\n", e.c_str());
    }
  if (frames) state.lesson_progress.reset();  // scripted runs keep no progress
  if (!frames)
    if (const auto f = RecentFiles::default_file(std::getenv("XDG_CONFIG_HOME"),
                                                 std::getenv("HOME"));
        !f.empty()) {
      state.recent = std::make_shared<RecentFiles>(f);
      state.recent->load();
      if (!state.scene.file.empty()) state.recent->add(state.scene.file);
      state.recent_files = state.recent->files();
    }
  if (record_dir)
    state.recorder = std::make_shared<SessionRecorder>(state.scene.file.string(),
                                                       state.lesson != nullptr, state.scene.seed);
  const std::string title = run.title.empty() ? "Periskin - " + state.scene.name : run.title;
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  const auto session_start = std::chrono::steady_clock::now();
  // No samples of its own: high draws into a multisampled framebuffer (window_loop.h).
  Window window(width, height, title, 0);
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
    std::unique_ptr<VideoRecorder> video;
    double video_start = 0;
    // F12 or the View panel: a video starts (of the window's framebuffer size) or ends.
    auto start_or_stop_video = [&] {
      state.ui.record_request = false;
      const double now = loop.now();
      if (video) {
        const int n = video->finish();
        state.message("video saved to " + video->file().string() + " (" + std::to_string(n) +
                          " frames)",
                      now, 6.0);
        std::printf("%s\n", video->file().c_str());
        std::fflush(stdout);  // the video's path as it closes, for whoever reads the output
        video.reset();
      } else {
        int fb_w = 0, fb_h = 0;
        window.framebuffer_size(fb_w, fb_h);
        try {
          video = std::make_unique<VideoRecorder>(timestamped_name("avi"), fb_w, fb_h);
          video_start = now;
          state.ui.recording_file = video->file().string();
          state.message("recording " + state.ui.recording_file, now);
        } catch (const Error& e) {
          state.message(e.what(), now, 10.0);
        }
      }
      state.ui.recording = video != nullptr;
    };
    loop.after_scene = [&] {
      if (video && state.ui.record_view_only)
        video->add(loop.read_pixels(), loop.now() - video_start);
    };
    bool last_frame = false;
    loop.before_swap = [&] {
      if (video) {
        state.ui.recording_seconds = loop.now() - video_start;
        if (!state.ui.record_view_only) video->add(loop.read_pixels(), loop.now() - video_start);
      }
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
      if (state.ui.record_request) start_or_stop_video();
      last_frame = frames && loop.frames_drawn() + 1 >= *frames;
      loop.iterate();
      if (loop.result().quit || (frames && loop.frames_drawn() >= *frames)) break;
    }
    if (video) std::printf("%s\n", video->file().c_str());  // finished as it goes
    key_presses = loop.key_presses();
    frames_drawn = loop.frames_drawn();
  }
  if (report) write_report(*report, state, frames_drawn, key_presses);
  if (!layout_file.empty())
    if (const std::string e = save_window_layout(layout_file, current_window_layout(state));
        !e.empty())
      std::fprintf(stderr, "periskin: the window layout was not saved: %s\n", e.c_str());
  if (record_dir) {
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                                      session_start).count();
    write_recorded_session(state, *record_dir, wall);
    std::printf("session recorded in %s (replay: periskin run --replay %s)\n", record_dir->c_str(),
                (std::filesystem::path(*record_dir) / "session.txt").c_str());
  }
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
const CommandRegistration kLesson({"lesson", "a guided lesson in the app (--list: the path)",
                                   lesson_main});

}  // namespace
}  // namespace periskin::app
