#include "app/ui/eye_cameras.h"

namespace periskin::app {

RenderedEyes::RenderedEyes(Renderer& renderer) : eyes_(renderer) {}

void RenderedEyes::render_eyes(const EyeView& view, Image& left, Image& right) {
  left = eyes_.render(view.scene, view.eyes.left, view.cameras.left);
  right = eyes_.render(view.scene, view.eyes.right, view.cameras.right);
  left_ = left;
  right_ = right;
  stamp_ = view.stamp;
  ++pairs_;
}

}  // namespace periskin::app
