// Picking: which shape or taxel of a SceneView lies under a camera ray
// (Camera::ray). CPU ray casts against the same primitives the renderer
// draws, so the GUI can select a taxel by clicking it.
#pragma once

#include <optional>

#include "render/camera.h"
#include "sim/scene_view.h"

namespace periskin {

struct PickHit {
  enum class Kind { Shape, Taxel };
  Kind kind = Kind::Shape;
  int index = -1;       // into SceneView::shapes or SceneView::taxels
  int pick_id = -1;     // the shape's pick_id (-1 for taxels)
  double distance = 0;  // along the ray, m
  Vec3 point = Vec3::Zero();
};

struct PickOptions {
  // A taxel is hit within this multiple of its drawn radius, so that the
  // 2 mm discs can be clicked with a mouse.
  double taxel_radius_scale = 1.6;
};

// Distance along `ray` to the surface of `shape`, if it is hit in front of the origin.
std::optional<double> intersect(const Ray& ray, const ViewShape& shape);

// The nearest pickable thing along the ray: a taxel facing the ray, or a shape
// with pick_id >= 0. Opaque shapes that are not pickable still hide what is
// behind them (nothing is returned when one is nearest); translucent ones do not.
std::optional<PickHit> pick(const SceneView& scene, const Ray& ray,
                            const PickOptions& options = {});

}  // namespace periskin
