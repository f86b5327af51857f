#include "app/ui/eye_cameras.h"

#include <cmath>

#include "sim/scene_shapes.h"
#include "sim/tick.h"
#include "sim/world.h"

namespace periskin::app {

RenderedEyes::RenderedEyes(Renderer& renderer) : eyes_(renderer) {}
RenderedEyes::~RenderedEyes() = default;

EyeImagePair RenderedEyes::render_eyes(const EyeView& view) {
  eyes_.render_into(view.scene, view.eyes.left, view.cameras.left, left_);
  eyes_.render_into(view.scene, view.eyes.right, view.cameras.right, right_);
  stamp_ = view.stamp;
  ++pairs_;
  ++serial_;
  on_demand_ = false;
  return {left_, right_};
}

namespace {
// What a pair shows besides its time: the eye poses and where the objects are.
std::vector<double> view_key(const EyeView& v) {
  std::vector<double> key;
  for (const Iso3* pose : {&v.eyes.left, &v.eyes.right})
    key.insert(key.end(), pose->matrix().data(), pose->matrix().data() + 16);
  for (const ViewShape& s : v.scene.shapes)
    if (s.pick_id >= kObjectPickBase)
      key.insert(key.end(), s.pose.matrix().data(), s.pose.matrix().data() + 16);
  return key;
}
}  // namespace

bool RenderedEyes::render_now(const World& world, double rate) {
  const double t = world.time();
  const bool paused = t == checked_at_;  // the World has not stepped since the last call
  checked_at_ = t;
  EyeView view = true_eye_view(world.model(), world.state(), world.body(), t);
  std::vector<double> key = view_key(view);
  if (serial_ > 0 && t >= stamp_) {
    // While the World runs, at each camera time of the rate's clock; paused, whenever the
    // view changed (a posture, a dragged object).
    const auto camera_time = [&](double s) { return std::floor(s * rate + 1e-6); };
    if (paused ? key == shown_ : camera_time(t) <= camera_time(stamp_)) return false;
  }
  eyes_.render_into(view.scene, view.eyes.left, view.cameras.left, left_);
  eyes_.render_into(view.scene, view.eyes.right, view.cameras.right, right_);
  stamp_ = t;
  ++serial_;
  on_demand_ = true;
  shown_ = std::move(key);
  return true;
}

EyeTextures& RenderedEyes::textures() {
  if (!textures_) textures_ = std::make_unique<EyeTextures>();
  textures_->update(left_, right_, serial_);
  return *textures_;
}

}  // namespace periskin::app
