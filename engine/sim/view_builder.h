// Fills a SceneView from a World: body shapes and taxels where they are (the true
// body), in skinGui colours; the receptive fields of the selected taxels where the
// robot believes they are (the BelievedBody the peripersonal space uses). Also
// picks taxels under a ray, so the window and headless runs share the same logic
// (MuJoCo's mjv_* layer).
#pragma once

#include <optional>
#include <set>
#include <vector>

#include "sim/scene.h"
#include "sim/scene_shapes.h"
#include "sim/scene_view.h"
#include "sim/view_ghosts.h"
#include "sim/world.h"

namespace periskin {

// The receptive field drawn for the selected taxels: ReceptiveField(params), the
// field the peripersonal space uses (the app keeps it in step with the World's).
struct ReceptiveFieldShape {
  PpsParams params;
};

// The cones that draw `field` for a taxel at `position` with outward `normal` (world
// frame), as solids of revolution along the normal: Custom as its cone; Later as its
// 50-degree cone from the apex 5.9 cm below (the square section drawn round, through
// its sides); Original as its near-skin cylinder (drawn from its top down to the skin)
// under its 50-degree cone from the taxel. The cones run to the field's height; the
// rounding of the top by the D range is not drawn.
std::vector<ViewCone> receptive_field_cones(const ReceptiveField& field, const Vec3& position,
                                            const Vec3& normal);

struct ViewOptions {
  std::set<SkinPartId> visible_parts;  // parts whose taxels are drawn
  bool show_body = true;
  bool show_taxels = true;
  bool show_floor = true;
  bool show_receptive_fields = false;  // cones of the selected taxels
  std::vector<TaxelRef> selected;
  ReceptiveFieldShape receptive_field;
  float taxel_radius = 0.0022f;  // m, as drawn
  // Projector mode's palette (taxel_colour_high_contrast): readable on a projector and by
  // red-green colour-blind students; touched taxels are also outlined in white.
  bool high_contrast = false;
  // The avoidance / reaching controller while it is on (World::controller()): its point P
  // and commanded direction as an arrow on the outer side of the skin (reaching: from P
  // along +N; avoiding: along -N, ending at P, so the limb does not hide it), and the
  // taxels that voted this tick outlined (voter_ring_colour(); a selected taxel keeps the
  // selection's).
  bool show_control = true;
  // m: the arrow has a fixed, readable length; |N| depends on the weighting, not on a speed.
  float control_arrow_length = 0.08f;
  // What the robot believes beside the truth (view_ghosts.h): the perceived objects and
  // the believed body; auto shows them whenever they differ from the true ones.
  GhostMode ghosts = GhostMode::Auto;

  // All parts visible, everything else from the scene.
  static ViewOptions from_scene(const SceneDescription& scene);
};

// skinGui colours: idle grey, green with activation, red with touch (pressure wins).
Vec4f taxel_colour(double activation, double pressure);

// The same meaning with a second cue besides hue: idle taxels dark, activation from
// dark to a bright, light green (brightness grows with it), touch a deep red that stays
// darker than any activation. build_scene_view outlines touched taxels in white
// (touch_ring_colour), so touch reads apart from activation without telling red from green.
Vec4f taxel_colour_high_contrast(double activation, double pressure);
Vec4f touch_ring_colour();

// Outline colours (ViewTaxel::ring_color) and the controller's arrow, distinct from the
// skin's green and red: the selection yellow, the voters cyan; the arrow magenta when
// avoiding, blue when reaching.
Vec4f selection_ring_colour();
Vec4f voter_ring_colour();
Vec4f control_arrow_colour(ControlMode mode);

SceneView build_scene_view(const World& world, const ViewOptions& options);

// The visible taxel closest to the ray origin among those within `tolerance`
// of the ray (m) and facing it; nullopt when none.
std::optional<TaxelRef> pick_taxel(const World& world, const ViewOptions& options,
                                   const Vec3& origin, const Vec3& direction,
                                   double tolerance = 0.005);

}  // namespace periskin
