// Keeps the orbit camera out of the body: the eye never inside a shape nor so
// close to one that the near plane cuts it (a white plane across the view, half
// an arm missing). Pure geometry on the SceneView's shapes, no GL.
//
//   camera = keep_clear(camera, body_shapes, aspect);   // after every gesture
#pragma once

#include <span>

#include "render/camera.h"
#include "sim/scene_view.h"

namespace periskin {

// Signed distance (m) from `p` to the nearest surface of the shapes: negative
// inside one. Tapered cylinders count with their larger radius and ellipsoids
// with their smallest semi-axis off the surface (both err on the side of the
// shape). +infinity without any shape; shapes with non-finite data are skipped.
double clearance(const Vec3& p, std::span<const ViewShape> shapes);

// How far the corners of the near plane are from the eye, per metre of near_clip.
double near_corner_factor(const Camera& camera, double aspect);

inline constexpr double kEyeClearance = 0.02;  // m between the eye and the body

// The camera with the eye at least kEyeClearance from every shape: when it is not,
// the eye moves along its line of sight to the nearest clear point, towards the
// target (a zoom out that went into the body) or away from it (a zoom in that did),
// within the zoom's limits (5 cm to 20 m). The near plane then stays inside the clear
// space: near_clip is lowered (never below 1 mm) when the clearance is smaller
// than the near plane's corners need. Target and angles never change.
Camera keep_clear(const Camera& camera, std::span<const ViewShape> shapes, double aspect);

}  // namespace periskin
