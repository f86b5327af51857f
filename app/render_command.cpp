// periskin render --scene FILE --out PNG [--size WxH] [--camera NAME] [--ui] [--quality Q]
//
// Renders a scene headless (EGL: surfaceless Mesa, then the device platform)
// and writes a PNG. With --ui the ImGui panels are drawn exactly as the window
// shows them. --quality high (the default, the goldens'), fast or auto (fast on a
// software rasteriser, high otherwise). A malformed scene prints file:line:col
// and exits with code 2.
#include <cstdio>

#include "app/cli/args.h"
#include "app/cli/scene_messages.h"
#include "app/command.h"
#include "app/ui/app_state.h"
#include "app/ui/headless.h"
#include "core/resources.h"

namespace periskin::app {
namespace {

int render_main(const std::vector<std::string>& argv) {
  Args args(argv,
            {{"scene", true, "scene file (default: scenes/default.toml)", "FILE"},
             {"out", true, "PNG file to write (required)", "PNG"},
             {"size", true, "image size (default: the scene's [view] size, 1280x720)", "WxH"},
             {"camera", true, "camera preset, overriding the scene's", "NAME"},
             {"ui", false, "draw the GUI panels on top, as in the window"},
             {"quality", true, "high (default), fast (software GL) or auto", "Q"}},
            /*allow_positional=*/true);
  if (args.help()) {
    std::printf(
        "usage: periskin render --scene FILE --out PNG [--size WxH] [--camera NAME] [--ui] "
        "[--quality high|fast|auto]\n\n%s",
        args.usage().c_str());
    return kExitOk;
  }
  std::string scene_file;
  if (auto s = args.value("scene")) scene_file = *s;
  if (!args.positional().empty()) {
    if (!scene_file.empty() || args.positional().size() > 1)
      throw UsageError("unexpected argument '" + args.positional().back() + "'");
    scene_file = args.positional().front();
  }
  if (scene_file.empty()) scene_file = resource_file("scenes", "default.toml").string();
  const auto out = args.value("out");
  if (!out) throw UsageError("--out PNG is required");

  AppState state = AppState::load(scene_file);
  print_scene_messages("render", state.scene);
  if (auto cam = args.value("camera")) {
    if (!camera_preset(*cam)) {
      std::string names;
      for (const auto& n : camera_preset_names()) names += (names.empty() ? "" : ", ") + n;
      throw UsageError("--camera: unknown preset '" + *cam + "' (known: " + names + ")");
    }
    state.set_camera_preset(*cam);
  }
  int width = state.scene.view.width, height = state.scene.view.height;
  if (auto sz = args.size("size")) std::tie(width, height) = *sz;
  const QualityChoice quality =
      parse_quality_choice(args.choice("quality", quality_choice_names()).value_or("high"))
          .value_or(QualityChoice::High);

  HeadlessRenderer renderer(args.flag("ui"));
  state.ui.software_gl = is_software_gl(renderer.description());
  state.ui.quality.reset(quality, state.ui.software_gl);
  const Image image = renderer.render(state, width, height);
  write_png(*out, image);
  std::fprintf(stderr, "periskin render: %s, %dx%d, %s, quality %s\n", scene_file.c_str(), width,
               height, renderer.description().c_str(), state.ui.quality.describe().c_str());
  std::printf("%s\n", out->c_str());
  return kExitOk;
}

const CommandRegistration kRender({"render", "render a scene headless to a PNG (EGL, no display needed)",
                                   render_main});

}  // namespace
}  // namespace periskin::app
