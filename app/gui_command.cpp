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
#include <cstdio>
#include <cstdlib>

#include "app/cli/args.h"
#include "app/cli/scene_messages.h"
#include "app/command.h"
#include "app/ui/app_state.h"
#include "app/ui/autosave.h"
#include "app/ui/frame.h"
#include "app/ui/imgui_setup.h"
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

int gui_main(const std::vector<std::string>& argv) {
  Args args(argv,
            {{"size", true, "window size (default 1280x720)", "WxH"},
             {"restore", false, "start from this scene's autosaved representation"},
             {"no-autosave", false, "never write the autosave (nor read it)"},
             {"frames", true, "run this many frames, then quit (smoke tests; no autosave)", "N"},
             {"screenshot", true, "with --frames: save the last frame to this PNG", "PNG"}},
            /*allow_positional=*/true);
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
  const auto frames = args.integer("frames", 1, 1000000);
  const auto screenshot = args.value("screenshot");
  if (screenshot && !frames) throw UsageError("--screenshot needs --frames");
  const bool autosave_on = !frames && !args.flag("no-autosave");
  if (args.flag("restore") && !autosave_on)
    throw UsageError("--restore needs the autosave (no --frames, no --no-autosave)");
  auto [width, height] = args.size("size").value_or(std::make_pair(1280, 720));

  AppState state = AppState::load(scene_file);
  print_scene_messages("gui", state.scene);
  if (autosave_on) {
    state.autosave = make_autosave(state, args.flag("restore"), 0.0);
    if (state.autosave && !args.flag("restore") && state.autosave->available())
      state.message(
          "an autosave of this scene exists: Parameters > Restore the autosave (or --restore)", 0.0,
          10.0);
  }
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  Window window(width, height, "Periskin - " + state.scene.name);
  window.make_current();
  state.ui.renderer = window.description();

  ImGuiContext* imgui = create_imgui_context();
  ImGui_ImplGlfw_InitForOpenGL(window.handle(), true);
  ImGui_ImplOpenGL3_Init("#version 330 core");
  int exit_code = kExitOk;
  {
    Renderer renderer;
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
      const InteractionResult r = draw_frame(state, renderer, fs);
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

}  // namespace
}  // namespace periskin::app
