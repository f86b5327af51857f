// SceneView: a plain snapshot of what there is to draw, filled by the
// simulation and consumed by the renderer (MuJoCo's mjvScene). The renderer
// knows nothing else of the simulation, so everything it shows is here.
//
// All poses are in the world frame (= iCub root frame: x backward, y right, z up).
#pragma once

#include <string>
#include <vector>

#include "core/math.h"

namespace periskin {

// A solid primitive: body parts, objects, markers. Axis conventions follow
// BodyShape: local z is the shape axis, the shape is centred on the pose origin.
struct ViewShape {
  enum class Kind { Box, Cylinder, Sphere, Capsule, Ellipsoid };
  Kind kind = Kind::Box;
  Iso3 pose = Iso3::Identity();
  // Box: full extents. Cylinder: radius at -z, radius at +z, length. Sphere: radius in x.
  // Capsule: radius in x, straight length in z. Ellipsoid: semi-axes.
  Vec3 size = Vec3::Zero();
  Vec4f color = Vec4f(0.8f, 0.8f, 0.8f, 1.0f);  // alpha < 1 is drawn translucent
  int pick_id = -1;                             // returned by picking; -1 = not pickable
};

// One taxel, drawn instanced as a small disc lying on the skin.
struct ViewTaxel {
  Vec3f position = Vec3f::Zero();
  Vec3f normal = Vec3f::UnitZ();
  Vec4f color = Vec4f(0.55f, 0.55f, 0.55f, 1.0f);
  float radius = 0.0022f;    // m
  bool highlighted = false;  // selected / voting: drawn with an outline ring
  // Colour of that ring (sRGB; alpha unused), so that different highlights read apart:
  // the selection's yellow by default, the controller's voting taxels their own
  // (view_builder.h: voter_ring_colour).
  Vec4f ring_color = Vec4f(1.0f, 0.80f, 0.18f, 1.0f);
};

// A receptive field: a (truncated) cone from `apex` along `axis`.
struct ViewCone {
  Vec3f apex = Vec3f::Zero();   // world position of the cone's virtual apex
  Vec3f axis = Vec3f::UnitZ();  // unit
  float start = 0.0f;           // distance from the apex where the drawn volume starts
  float length = 0.2f;          // distance from the apex where it ends
  float half_angle = 0.7f;      // rad
  Vec4f color = Vec4f(0.2f, 0.8f, 0.3f, 0.18f);
};

struct ViewArrow {
  Vec3f from = Vec3f::Zero();
  Vec3f to = Vec3f::UnitZ();
  float radius = 0.003f;
  Vec4f color = Vec4f(1.0f, 0.8f, 0.1f, 1.0f);
};

struct ViewLine {
  Vec3f from = Vec3f::Zero();
  Vec3f to = Vec3f::Zero();
  Vec4f color = Vec4f(1, 1, 1, 1);
};

struct SceneView {
  std::vector<ViewShape> shapes;  // body and objects
  std::vector<ViewTaxel> taxels;  // all visible taxels
  std::vector<ViewCone> cones;    // receptive fields to show
  std::vector<ViewArrow> arrows;  // e.g. the controller's P and N
  std::vector<ViewLine> lines;    // trajectories, frames, debugging

  bool show_floor = true;
  double floor_z = -0.6;  // floor height in the world frame (root is ~0.6 m above it)
  Vec4f background = Vec4f(0.16f, 0.17f, 0.20f, 1.0f);
};

}  // namespace periskin
