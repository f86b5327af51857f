// periskin [SCENE.toml] [--size WxH] [--restore] [--no-autosave] [--frames N --screenshot PNG]
//
// The interactive app: a GLFW window with the 3D view and the Dear ImGui panels.
// Between frames the World is stepped against the wall clock (RealtimeStepper:
// pause, single steps, 0.1x-10x). The learned representation is autosaved
// (app/ui/autosave.h) every 10 s when it changed, on quit and on SIGINT/SIGTERM;
// --restore starts from the scene's autosave. --frames/--screenshot run a fixed
// number of frames and save the window's last frame, for smoke tests of the real
// window under Xvfb; such runs never touch autosaves.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <chrono>
#include <csignal>
#include <ctime>
#include <cstdio>
#include <cctype>
#include <cstdlib>

#include "app/cli/args.h"
#include "app/cli/scene_messages.h"
#include "app/command.h"
#include "app/ui/app_state.h"
#include "app/ui/autosave.h"
#include "app/ui/frame.h"
#include "app/ui/imgui_setup.h"
#include "app/ui/lesson_runner.h"
#include "app/ui/session_record.h"
#include "app/ui/video_recorder.h"
#include "core/error.h"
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

// periskin-YYYYmmdd-HHMMSS.avi in the current directory, as screenshots are.
std::string video_name() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  localtime_r(&t, &tm);
  char buf[64];
  std::strftime(buf, sizeof buf, "periskin-%Y%m%d-%H%M%S.avi", &tm);
  return buf;
}

Image read_window_pixels(int width, int height) {
  Image img(width, height);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_BACK);
  std::vector<std::uint8_t> rows(img.rgba.size());
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
  const std::size_t stride = static_cast<std::size_t>(width) * 4;
  for (int y = 0; y < height; ++y)  // GL's first row is the bottom one
    std::copy_n(&rows[static_cast<std::size_t>(height - 1 - y) * stride], stride,
                &img.rgba[static_cast<std::size_t>(y) * stride]);
  return img;
}

// The window's flags, shared by "periskin [SCENE]" and "periskin lesson NAME".
std::vector<Args::Spec> window_flags() {
  return {{"size", true, "window size (default 1280x720)", "WxH"},
          {"projector", false, "projector mode: larger UI and taxels, a colour-blind safe palette"},
          {"restore", false, "start from this scene's autosaved representation"},
          {"no-autosave", false, "never write the autosave (nor read it)"},
          {"frames", true, "run this many frames, then quit (smoke tests; no autosave)", "N"},
          {"screenshot", true, "with --frames: save the last frame to this PNG", "PNG"},
          {"record", true,
           "record the session into DIR (session.txt; replay: periskin run --replay)", "DIR"}};
}

int run_window(const Args& args, AppState state, const std::string& title);

int gui_main(const std::vector<std::string>& argv) {
  Args args(argv, window_flags(), /*allow_positional=*/true);
  if (args.help()) {
    std::printf(
        "usage: periskin [SCENE.toml] [--size WxH] [--restore] [--no-autosave] [--frames N "
        "[--screenshot PNG]]\n\n%s",
        args.usage().c_str());
    return kExitOk;
  }
  if (args.positional().size() > 1) throw UsageError("one scene file at most");
  const std::string scene_file = args.positional().empty()
                                     ? resource_file("scenes", "default.toml").string()
                                     : args.positional().front();
  AppState state = AppState::load(scene_file);
  print_scene_messages("gui", state.scene);
  const std::string title = "Periskin - " + state.scene.name;
  return run_window(args, std::move(state), title);
}

// periskin lesson NAME | --list
int lesson_main(const std::vector<std::string>& argv) {
  std::vector<Args::Spec> flags = window_flags();
  flags.push_back({"list", false, "list the lessons of the path (with your progress) and quit"});
  Args args(argv, flags, /*allow_positional=*/true);
  if (args.help()) {
    std::printf("usage: periskin lesson NAME [--projector] [--size WxH] | --list\n\n"
                "NAME: a lesson's number (3), name (learning-from-contact) or file.\n\n%s",
                args.usage().c_str());
    return kExitOk;
  }
  const auto dir = lessons_directory();
  LessonProgress progress(
      LessonProgress::default_file(std::getenv("XDG_DATA_HOME"), std::getenv("HOME")));
  progress.load();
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
  AppState state = AppState::from_scene(SceneDescription{});
  state.lesson_progress = std::make_shared<LessonProgress>(progress);
  open_lesson(state, *file, 0.0);
  const std::string title = "Periskin - " + state.lesson->lesson().title;
  return run_window(args, std::move(state), title);
}

int run_window(const Args& args, AppState state, const std::string& title) {
  const auto frames = args.integer("frames", 1, 1000000);
  const auto screenshot = args.value("screenshot");
  if (screenshot && !frames) throw UsageError("--screenshot needs --frames");
  const bool autosave_on = !frames && !args.flag("no-autosave");
  if (args.flag("restore") && !autosave_on)
    throw UsageError("--restore needs the autosave (no --frames, no --no-autosave)");
  auto [width, height] = args.size("size").value_or(std::make_pair(1280, 720));
  state.ui.projector = args.flag("projector");
  if (!frames && !state.lesson_progress)
    if (const auto f = LessonProgress::default_file(std::getenv("XDG_DATA_HOME"),
                                                    std::getenv("HOME"));
        !f.empty()) {
      state.lesson_progress = std::make_shared<LessonProgress>(f);
      if (const std::string e = state.lesson_progress->load(); !e.empty())
        std::fprintf(stderr, "periskin: %s\n", e.c_str());
    }
  if (frames) state.lesson_progress.reset();  // scripted runs keep no progress
  if (autosave_on) {
    state.autosave = make_autosave(state, args.flag("restore"), 0.0);
    if (state.autosave && !args.flag("restore") && state.autosave->available())
      state.message(
          "an autosave of this scene exists: Parameters > Restore the autosave (or --restore)", 0.0,
          10.0);
  }
  const auto record_dir = args.value("record");
  if (record_dir)
    state.recorder = std::make_shared<SessionRecorder>(state.scene.file.string(),
                                                       state.lesson != nullptr, state.scene.seed);
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  const auto session_start = std::chrono::steady_clock::now();
  Window window(width, height, title);
  window.make_current();
  state.ui.renderer = window.description();

  ImGuiContext* imgui = create_imgui_context();
  ImGui_ImplGlfw_InitForOpenGL(window.handle(), true);
  ImGui_ImplOpenGL3_Init("#version 330 core");
  int exit_code = kExitOk;
  {
    Renderer renderer;
    std::unique_ptr<VideoRecorder> recorder;
    double record_start = 0;
    using clock = std::chrono::steady_clock;
    const auto t0 = clock::now();
    auto last = t0;
    double fps_accum = 0;
    int fps_frames = 0;
    for (long long frame = 0; !window.should_close(); ++frame) {
      glfwPollEvents();
      ImGui_ImplGlfw_NewFrame();
      int fb_w = 0, fb_h = 0;
      window.framebuffer_size(fb_w, fb_h);
      if (fb_w <= 0 || fb_h <= 0) {  // minimised
        glfwWaitEvents();
        continue;
      }
      const auto now_tp = clock::now();
      const double now = std::chrono::duration<double>(now_tp - t0).count();
      // The World runs between frames, at the stepper's speed (a first frame steps nothing).
      state.stepper.advance(
          *state.world, frame == 0 ? 0.0 : std::chrono::duration<double>(now_tp - last).count());
      if (state.autosave && state.autosave->tick(*state.world, now))
        state.message("autosaved to " + state.autosave->file().string(), now, 2.0);
      glBindFramebuffer(GL_FRAMEBUFFER, 0);
      FrameSettings fs;
      fs.width = fb_w;
      fs.height = fb_h;
      fs.now = now;
      fs.ignore_mouse = frames.has_value();  // scripted smoke runs: no hover from a stray pointer
      if (state.ui.record_request) {
        state.ui.record_request = false;
        if (recorder) {
          const int n = recorder->finish();
          state.message("video saved to " + recorder->file().string() + " (" +
                            std::to_string(n) + " frames)", now, 6.0);
          std::printf("%s\n", recorder->file().c_str());
          recorder.reset();
        } else {
          try {
            recorder = std::make_unique<VideoRecorder>(video_name(), fb_w, fb_h);
            record_start = now;
            state.ui.recording_file = recorder->file().string();
            state.message("recording " + state.ui.recording_file, now);
          } catch (const Error& e) {
            state.message(e.what(), now, 10.0);
          }
        }
        state.ui.recording = recorder != nullptr;
      }
      if (recorder) {
        state.ui.recording_seconds = now - record_start;
        if (state.ui.record_view_only)
          fs.after_scene = [&] { recorder->add(read_window_pixels(fb_w, fb_h), now - record_start); };
      }
      const InteractionResult r = draw_frame(state, renderer, fs);
      if (recorder && !state.ui.record_view_only)
        recorder->add(read_window_pixels(fb_w, fb_h), now - record_start);
      const bool last_frame = frames && frame + 1 >= *frames;
      if (state.screenshot_request || (last_frame && screenshot)) {
        const std::filesystem::path path = last_frame && screenshot
                                               ? std::filesystem::path(*screenshot)
                                               : *state.screenshot_request;
        try {
          write_png(path, read_window_pixels(fb_w, fb_h));
          state.message("screenshot saved to " + path.string(), now);
          std::printf("%s\n", path.c_str());
        } catch (const Error& e) {
          state.message(e.what(), now, 10.0);
          if (last_frame) exit_code = kExitFailure;
        }
        state.screenshot_request.reset();
      }
      window.swap_buffers();
      fps_accum += std::chrono::duration<double>(now_tp - last).count();
      last = now_tp;
      if (++fps_frames == 20) {
        state.ui.fps = fps_frames / std::max(fps_accum, 1e-9);
        fps_accum = 0;
        fps_frames = 0;
      }
      if (r.quit || last_frame || g_stop_requested) break;
    }
  }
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
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext(imgui);
  return exit_code;
}

const CommandRegistration kGui({"gui", "the interactive app (the default: periskin [SCENE.toml])",
                                gui_main});
const CommandRegistration kLesson({"lesson", "a guided lesson in the app (--list: the path)",
                                   lesson_main});

}  // namespace
}  // namespace periskin::app
