#include "app/ui/render_quality.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace periskin::app {

namespace {
struct Step {
  RenderQuality quality;
  float resolution_scale;
};
// The ladder of auto; fixed choices use its first two rungs.
constexpr std::array<Step, 4> kSteps = {{{RenderQuality::High, 1.0f},
                                         {RenderQuality::Fast, 1.0f},
                                         {RenderQuality::Fast, 0.75f},
                                         {RenderQuality::Fast, 0.5f}}};
}  // namespace

const char* to_string(QualityChoice c) {
  switch (c) {
    case QualityChoice::High:
      return "high";
    case QualityChoice::Fast:
      return "fast";
    case QualityChoice::Auto:
      return "auto";
  }
  return "high";
}

const std::vector<std::string>& quality_choice_names() {
  static const std::vector<std::string> names = {"high", "fast", "auto"};
  return names;
}

std::optional<QualityChoice> parse_quality_choice(std::string_view name) {
  if (name == "high") return QualityChoice::High;
  if (name == "fast") return QualityChoice::Fast;
  if (name == "auto") return QualityChoice::Auto;
  return std::nullopt;
}

bool is_software_gl(std::string_view gl_renderer) {
  for (std::string_view s : {"llvmpipe", "softpipe", "swrast", "SwiftShader"})
    if (gl_renderer.find(s) != std::string_view::npos) return true;
  return false;
}

void AutoQuality::reset(QualityChoice choice, bool software_gl) {
  choice_ = choice;
  switch (choice) {
    case QualityChoice::High:
      step_ = 0;
      break;
    case QualityChoice::Fast:
      step_ = 1;
      break;
    case QualityChoice::Auto:
      step_ = software_gl ? 1 : 0;
      break;
  }
  recent_.clear();
}

RenderOptions AutoQuality::options() const {
  RenderOptions o;
  o.quality = kSteps[static_cast<std::size_t>(step_)].quality;
  o.resolution_scale = kSteps[static_cast<std::size_t>(step_)].resolution_scale;
  return o;
}

bool AutoQuality::frame(double seconds) {
  if (choice_ != QualityChoice::Auto || step_ + 1 >= static_cast<int>(kSteps.size())) return false;
  if (!std::isfinite(seconds) || seconds < 0) return false;
  recent_.push_back(seconds);
  if (static_cast<int>(recent_.size()) < kWindow) return false;
  // The median, not the mean: one long frame (a file dialog, a window drag) is no trend.
  std::vector<double> sorted = recent_;
  std::nth_element(sorted.begin(), sorted.begin() + kWindow / 2, sorted.end());
  const double median = sorted[kWindow / 2];
  recent_.clear();
  if (median <= kSlowFrame) return false;
  ++step_;
  return true;
}

std::string AutoQuality::describe() const {
  const Step& s = kSteps[static_cast<std::size_t>(step_)];
  std::string text = to_string(s.quality);
  if (s.resolution_scale < 1.0f)
    text += " at " + std::to_string(static_cast<int>(std::lround(s.resolution_scale * 100))) + "%";
  return choice_ == QualityChoice::Auto ? "auto: " + text : text;
}

}  // namespace periskin::app
