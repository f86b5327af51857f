// Ghosts: what the robot believes, drawn beside the truth in the 3D view, so that
// the gap the learning has to compensate shows (paper Figs. 7 and 9).
//
//   objects  every perceived object where it is perceived: its known surface (the
//            oracle's) or a ball of the perceived radius, translucent, ringed, with a
//            line from the true object it stands for
//   body     the links whose believed pose differs from the true one (joint and
//            eye-encoder offsets), translucent; the taxels of parts with a pose error
//            where the robot believes them; both eye cameras' frusta, true and
//            believed, when the camera extrinsics are off
//
// [SECTION] Which ghosts   auto: whenever belief and truth differ
// [SECTION] Drawing        into a SceneView (view_builder.cpp calls it)
#pragma once

#include <optional>
#include <set>
#include <span>

#include "sim/scene_view.h"
#include "sim/world.h"

namespace periskin {

// ---- [SECTION] Which ghosts --------------------------------------------------------------------
// Auto: the perceived objects whenever the perception is not the oracle (the eyes never
// see the truth) or the oracle's error model moves them (an offset, noise; not the lag
// between its camera times), the body where it differs. On: the perceived objects always,
// the body where it differs. Off: none.
enum class GhostMode { Auto, On, Off };
const char* to_string(GhostMode mode);

// Below these, belief and truth are the same to the eye.
inline constexpr double kGhostDistance = 0.001;  // m
inline constexpr double kGhostAngle = 0.002;     // rad (about 0.1 degree)

struct GhostsShown {
  bool objects = false;
  bool body = false;  // links, taxels or cameras
  bool any() const { return objects || body; }
};
// What `mode` shows on `world` now.
GhostsShown ghosts_shown(const World& world, GhostMode mode);

// The true object a perceived one stands for: the one with its id when the perception
// knows the simulation's ids (the oracle), else the nearest within 0.3 m (the eyes
// number their own tracks); none when there is none.
std::optional<ObjectState> true_object_for(const World& world, std::span<const ObjectState> truth,
                                           const TrackedObject& seen);

// ---- [SECTION] Drawing -------------------------------------------------------------------------
// The perceived objects' colour (the Eyes panel draws the estimate in it too) and the
// believed body's; translucent (the ring and line colours are these, opaque).
Vec4f ghost_object_colour();
Vec4f ghost_body_colour();
// The true cameras' frusta (the believed ones are ghost_body_colour()).
Vec4f true_camera_colour();

// What of the believed body the view has room for: the links when it draws the body,
// the taxels of the parts it draws (null: none) at its taxel size.
struct GhostView {
  bool body = true;
  const std::set<SkinPartId>* taxel_parts = nullptr;
  float taxel_radius = 0.0022f;  // m
};

// Appends the ghosts that `mode` shows.
void add_ghosts(const World& world, GhostMode mode, const GhostView& what, SceneView& view);

}  // namespace periskin
