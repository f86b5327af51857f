// The order in which translucent things are blended: back to front along the
// view direction, so that nearer layers cover farther ones. Pure CPU (no GL).
#pragma once

#include <vector>

#include "core/math.h"
#include "sim/scene_view.h"

namespace periskin {

// A colour is drawn translucent (after opaque geometry, without depth writes)
// when its alpha is below this.
inline constexpr float kOpaqueAlpha = 0.999f;
inline bool is_translucent(const Vec4f& color) {
  return color.w() < kOpaqueAlpha;
}

struct TranslucentItem {
  enum class Kind { Shape, Cone, Arrow };
  Kind kind = Kind::Shape;
  int index = 0;     // into SceneView::shapes, cones or arrows
  double depth = 0;  // of its centre along the view direction (m from the eye)
};

// The translucent shapes, arrows and every cone of `scene`, farthest first
// (ties keep scene order, so the result is deterministic). Items with
// non-finite geometry are left out.
std::vector<TranslucentItem> translucent_draw_order(const SceneView& scene, const Vec3& eye,
                                                    const Vec3& forward);

// The centre used to sort a cone: the middle of its drawn volume.
Vec3 cone_centre(const ViewCone& cone);

}  // namespace periskin
