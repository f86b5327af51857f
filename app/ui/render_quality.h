// The quality level the user chooses (View panel, --quality) and what `auto`
// makes of it: fast on a software rasteriser, high otherwise, one step down
// whenever the frames of the last second take longer than 33 ms (median), so
// the window stays fluid on any machine.
//
//   steps of auto:  high -> fast -> fast at 3/4 resolution -> fast at 1/2 resolution
//
// Pure logic (no GL): the window feeds it frame times, headless renders ask it
// once for their options.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "render/render_options.h"

namespace periskin::app {

enum class QualityChoice { High, Fast, Auto };

// "high", "fast", "auto" (also the --quality values).
const char* to_string(QualityChoice c);
const std::vector<std::string>& quality_choice_names();
std::optional<QualityChoice> parse_quality_choice(std::string_view name);

// GL_RENDERER strings of software rasterisers: Mesa's llvmpipe, softpipe and
// swrast, and SwiftShader.
bool is_software_gl(std::string_view gl_renderer);

class AutoQuality {
 public:
  // Frames over this (median of the last kWindow) make auto step down.
  static constexpr double kSlowFrame = 1.0 / 30.0;
  static constexpr int kWindow = 30;

  AutoQuality() = default;
  AutoQuality(QualityChoice choice, bool software_gl) { reset(choice, software_gl); }

  // A new choice (or a new GL): auto starts again from its first step.
  void reset(QualityChoice choice, bool software_gl);
  QualityChoice choice() const { return choice_; }

  // The level and resolution of the next frame (taxel size and line width stay
  // the caller's).
  RenderOptions options() const;
  // A frame took `seconds` of wall time, all of it (UI, scene, swap). Returns
  // true when auto stepped down on it.
  bool frame(double seconds);
  // 0 = the first step of the ladder above; auto never goes below the last.
  int step() const { return step_; }
  // For the View panel and the status bar: "fast", "auto: fast at 75%", ...
  std::string describe() const;

 private:
  QualityChoice choice_ = QualityChoice::High;
  int step_ = 0;
  std::vector<double> recent_;  // the frame times since the last step
};

}  // namespace periskin::app
