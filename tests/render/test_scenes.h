// Hand-built SceneViews for the renderer's tests, screenshots and benchmark
// (library periskin_render_test_scenes). They use only SceneView, so the
// renderer is tested without the simulation.
#pragma once

#include "sim/scene_view.h"

namespace periskin::testing {

// iCub colour code of the skin display.
inline const Vec4f kIdleTaxel(0.55f, 0.55f, 0.55f, 1.0f);
Vec4f activation_color(float a);  // grey -> green as a goes 0 -> 1
inline const Vec4f kTouchTaxel(0.95f, 0.12f, 0.10f, 1.0f);

// The five primitive kinds in a row along y (Box, tapered Cylinder, Sphere,
// Capsule, Ellipsoid), standing above the floor, each in its own colour.
SceneView primitives_scene();

// A forearm-like tapered cylinder covered with triangular skin modules
// (idle, activated, touched and highlighted taxels), two receptive-field
// cones, an approaching ball with its trajectory and an avoidance arrow.
SceneView skin_patch_scene();

// A 40-shape iCub-like upper body in the home posture (legs down to the
// floor) with about 3,000 taxels on arms, palms and chest, a few
// receptive-field cones, an object, an arrow and a trajectory.
SceneView mannequin_scene();

// Taxels in triangular modules (10 per 3 cm triangle) on the wall of a
// tapered cylinder from `from` (radius r_from) to `to` (radius r_to); the
// wall is covered over `coverage` (0..1) of its circumference, starting at
// angle `start` about the axis (measured from a deterministic reference).
void add_skin_on_cylinder(SceneView& scene, const Vec3& from, const Vec3& to, double r_from,
                          double r_to, double coverage, double start);
// Taxels in triangular modules on a flat rectangle centred at `centre`, with
// outward normal `normal`, spanning `u_size` along `u_dir` and `v_size` along
// normal x u_dir.
void add_skin_on_plane(SceneView& scene, const Vec3& centre, const Vec3& normal, const Vec3& u_dir,
                       double u_size, double v_size);

}  // namespace periskin::testing
