// The robot's eyes as the hosts that own GL render them: the EyeImageSource a World
// asks for each pair of eye images its perception needs (sim/eye_view.h), drawn by
// EyeRenderer through the renderer of the window or of the headless run. The last
// pair is kept for the Eyes panel and the figures of `periskin run`.
#pragma once

#include <cstdint>

#include "core/image.h"
#include "render/eye_camera.h"
#include "sim/eye_view.h"

namespace periskin::app {

class RenderedEyes final : public EyeImageSource {
 public:
  // Renders with `renderer`, whose GL context must be current whenever the World steps.
  explicit RenderedEyes(Renderer& renderer);

  void render_eyes(const EyeView& view, Image& left, Image& right) override;

  // The last pair rendered, and when (simulated time; negative before the first).
  const Image& left() const { return left_; }
  const Image& right() const { return right_; }
  double stamp() const { return stamp_; }
  std::uint64_t pairs() const { return pairs_; }

 private:
  EyeRenderer eyes_;
  Image left_, right_;
  double stamp_ = -1;
  std::uint64_t pairs_ = 0;
};

}  // namespace periskin::app
