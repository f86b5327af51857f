// The robot's eyes as the hosts that own GL render them: the EyeImageSource a World
// asks for each pair of eye images its perception needs (sim/eye_view.h), drawn by
// EyeRenderer through the renderer of the window or of the headless run. The last
// pair is kept for the Eyes panel and the figures of `periskin run`.
//
// While the oracle perceives, nothing asks for eye images; the Eyes panel then has
// them rendered on demand (render_now), at the oracle's rate of simulated time, so
// that it shows what the eyes would see whoever perceives.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "app/ui/eye_textures.h"
#include "core/image.h"
#include "render/eye_camera.h"
#include "sim/eye_view.h"

namespace periskin {
class World;
}

namespace periskin::app {

class RenderedEyes final : public EyeImageSource {
 public:
  // Renders with `renderer`, whose GL context must be current whenever the World steps
  // (and when this is destroyed, once textures() was called).
  explicit RenderedEyes(Renderer& renderer);
  ~RenderedEyes() override;

  EyeImagePair render_eyes(const EyeView& view) override;

  // The last pair rendered, and when (simulated time; negative before the first).
  const Image& left() const { return left_; }
  const Image& right() const { return right_; }
  double stamp() const { return stamp_; }
  // Pairs the World asked for (the perception's).
  std::uint64_t pairs() const { return pairs_; }
  // The number of the last pair, whoever asked for it (0: none yet).
  std::uint64_t serial() const { return serial_; }
  // True when the last pair was rendered for the panel, not for the perception.
  bool on_demand() const { return on_demand_; }

  // Renders the true eye view of `world` now, unless the last pair shows it already: while
  // the World steps, a pair at each camera time of a `rate` Hz clock (of simulated time);
  // while it does not (paused), a pair whenever the eye poses or the objects moved. The GL
  // bindings stay. Returns whether it rendered.
  bool render_now(const World& world, double rate);

  // The panel's textures, holding the last pair (uploaded when it is new).
  EyeTextures& textures();

 private:
  EyeRenderer eyes_;
  Image left_, right_;
  double stamp_ = -1;
  double checked_at_ = -1;  // the World's time at the last render_now
  std::uint64_t pairs_ = 0, serial_ = 0;
  bool on_demand_ = false;
  std::vector<double> shown_;  // what the last on-demand pair shows (eye poses, objects)
  std::unique_ptr<EyeTextures> textures_;
};

}  // namespace periskin::app
