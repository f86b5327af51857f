#include "render/draw_order.h"

#include <algorithm>

namespace periskin {

Vec3 cone_centre(const ViewCone& cone) {
  const Vec3f c = cone.apex + cone.axis.normalized() * (0.5f * (cone.start + cone.length));
  return c.cast<double>();
}

std::vector<TranslucentItem> translucent_draw_order(const SceneView& scene, const Vec3& eye,
                                                    const Vec3& forward) {
  std::vector<TranslucentItem> items;
  const Vec3 f = forward.normalized();
  auto add = [&](TranslucentItem::Kind kind, int index, const Vec3& centre) {
    if (!all_finite(centre)) return;
    items.push_back({kind, index, (centre - eye).dot(f)});
  };
  for (std::size_t i = 0; i < scene.shapes.size(); ++i)
    if (is_translucent(scene.shapes[i].color))
      add(TranslucentItem::Kind::Shape, int(i), scene.shapes[i].pose.translation());
  for (std::size_t i = 0; i < scene.arrows.size(); ++i)
    if (is_translucent(scene.arrows[i].color))
      add(TranslucentItem::Kind::Arrow, int(i),
          (0.5f * (scene.arrows[i].from + scene.arrows[i].to)).cast<double>());
  for (std::size_t i = 0; i < scene.cones.size(); ++i)
    add(TranslucentItem::Kind::Cone, int(i), cone_centre(scene.cones[i]));
  std::stable_sort(
      items.begin(), items.end(),
      [](const TranslucentItem& a, const TranslucentItem& b) { return a.depth > b.depth; });
  return items;
}

}  // namespace periskin
