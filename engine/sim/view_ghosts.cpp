#include "sim/view_ghosts.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "perception/oracle_perception.h"
#include "sim/scene_shapes.h"

namespace periskin {

// ---- [SECTION] Which ghosts --------------------------------------------------------------------
const char* to_string(GhostMode mode) {
  switch (mode) {
    case GhostMode::Auto:
      return "auto";
    case GhostMode::On:
      return "on";
    case GhostMode::Off:
      return "off";
  }
  return "auto";
}

namespace {
// A perceived object stands for the true one with its id (the oracle's), else for the
// true object nearest to it within this (the eyes number their own tracks).
constexpr double kPairGate = 0.3;  // m

bool poses_differ(const Iso3& a, const Iso3& b) {
  if ((a.translation() - b.translation()).norm() > kGhostDistance) return true;
  const Eigen::AngleAxisd turn(a.linear().transpose() * b.linear());
  return std::abs(turn.angle()) > kGhostAngle;
}

}  // namespace

std::optional<ObjectState> true_object_for(const World& world, std::span<const ObjectState> truth,
                                           const TrackedObject& seen) {
  if (world.perception().knows_object_ids()) {
    for (const ObjectState& o : truth)
      if (o.id == seen.id) return o;
    return std::nullopt;
  }
  std::optional<ObjectState> best;
  double best_d = kPairGate;
  for (const ObjectState& o : truth) {
    const double d = (o.pose.translation() - seen.position).norm();
    if (d <= best_d) {
      best_d = d;
      best = o;
    }
  }
  return best;
}

namespace {

// The oracle's estimates differ from the truth by its error model; between two camera
// times they also lag a moving object, which is no error of belief worth a ghost.
bool oracle_is_exact(const OraclePerception& oracle) {
  const OracleParams& p = oracle.params();
  return p.offset.isZero() && p.position_noise == 0;
}

// The believed camera frames (the robot's believed eye links times its camera errors).
EyePoses believed_cameras(const World& world) {
  EyePoses e = eye_poses(world.robot(), world.believed_link_poses());
  e.left = e.left * world.belief().left_camera_error;
  e.right = e.right * world.belief().right_camera_error;
  return e;
}

bool has_eyes(const World& world) {
  return world.robot().link_index("l_eye") && world.robot().link_index("r_eye");
}

bool cameras_differ(const World& world) {
  if (!has_eyes(world)) return false;
  const EyePoses t = world.true_eye_poses(), b = believed_cameras(world);
  return poses_differ(t.left, b.left) || poses_differ(t.right, b.right);
}

bool body_differs(const World& world) {
  const auto& truth = world.link_poses();
  const auto& belief = world.believed_link_poses();
  for (std::size_t i = 0; i < truth.size() && i < belief.size(); ++i)
    if (poses_differ(truth[i], belief[i])) return true;
  for (const SkinPart& part : world.skin().parts())
    if (const auto p = world.part_index(part.id);
        p && poses_differ(world.part_pose(part), world.believed().part_pose(*p)))
      return true;
  return cameras_differ(world);
}
}  // namespace

GhostsShown ghosts_shown(const World& world, GhostMode mode) {
  GhostsShown g;
  if (mode == GhostMode::Off) return g;
  const auto* oracle = dynamic_cast<const OraclePerception*>(&world.perception());
  g.objects = !world.perceived_objects().empty() &&
              (mode == GhostMode::On || !oracle || !oracle_is_exact(*oracle));
  g.body = body_differs(world);
  return g;
}

// ---- [SECTION] Drawing -------------------------------------------------------------------------
Vec4f ghost_object_colour() {
  return Vec4f(1.0f, 0.24f, 0.95f, 0.32f);
}
Vec4f ghost_body_colour() {
  return Vec4f(0.40f, 0.74f, 1.0f, 0.34f);
}
Vec4f true_camera_colour() {
  return Vec4f(0.92f, 0.92f, 0.92f, 1.0f);
}

namespace {
Vec4f opaque(Vec4f c) {
  c.w() = 1.0f;
  return c;
}

void add_line(SceneView& view, const Vec3& a, const Vec3& b, const Vec4f& colour) {
  view.lines.push_back({a.cast<float>(), b.cast<float>(), colour});
}

// Three great circles about `centre`: the ghost reads even where its fill is faint.
void add_rings(SceneView& view, const Vec3& centre, double radius, const Mat3& axes,
               const Vec4f& colour) {
  constexpr int kSegments = 32;
  for (int plane = 0; plane < 3; ++plane) {
    const Vec3 u = axes.col(plane), v = axes.col((plane + 1) % 3);
    for (int k = 0; k < kSegments; ++k) {
      const double a0 = 2 * kPi * k / kSegments, a1 = 2 * kPi * (k + 1) / kSegments;
      add_line(view, centre + radius * (std::cos(a0) * u + std::sin(a0) * v),
               centre + radius * (std::cos(a1) * u + std::sin(a1) * v), colour);
    }
  }
}

ViewShape ghost_shape(ViewShape::Kind kind, const Vec3& centre, const Mat3& rotation,
                      const Vec3& size) {
  ViewShape s;
  s.kind = kind;
  s.pose = Iso3::Identity();
  s.pose.linear() = rotation;
  s.pose.translation() = centre;
  s.size = size;
  s.color = ghost_object_colour();
  return s;
}

// What the robot believes of one object: its surface when it knows it, else a ball of
// the perceived radius (a small one when the radius is unknown too). Returns the radius
// of the rings.
double add_object_ghost(const TrackedObject& seen, SceneView& view) {
  const Vec3& c = seen.position;
  const ObjectSurface& s = seen.surface;
  double ring = seen.radius > 0 ? seen.radius : 0.01;
  switch (s.kind) {
    case ObjectSurface::Kind::Sphere:
      view.shapes.push_back(
          ghost_shape(ViewShape::Kind::Sphere, c, Mat3::Identity(), Vec3(s.size.x(), 0, 0)));
      return s.size.x();
    case ObjectSurface::Kind::Box:
      view.shapes.push_back(ghost_shape(ViewShape::Kind::Box, c, s.rotation, 2 * s.size));
      return s.bounding_radius();
    case ObjectSurface::Kind::Dumbbell: {
      const Vec3 x = s.rotation.col(0);
      for (double side : {-1.0, 1.0})
        view.shapes.push_back(ghost_shape(ViewShape::Kind::Sphere, c + side * s.size.y() * x,
                                          Mat3::Identity(), Vec3(s.size.x(), 0, 0)));
      // The bar along the object's x axis (a cylinder's axis is its local z).
      const Mat3 bar = s.rotation * Eigen::AngleAxisd(kPi / 2, Vec3::UnitY()).toRotationMatrix();
      view.shapes.push_back(ghost_shape(ViewShape::Kind::Cylinder, c, bar,
                                        Vec3(s.size.z(), s.size.z(), 2 * s.size.y())));
      return s.bounding_radius();
    }
    case ObjectSurface::Kind::Point:
      break;
  }
  view.shapes.push_back(
      ghost_shape(ViewShape::Kind::Sphere, c, Mat3::Identity(), Vec3(ring, 0, 0)));
  return ring;
}

void add_object_ghosts(const World& world, SceneView& view) {
  const std::vector<ObjectState> truth = world.objects();
  const Vec4f ring = opaque(ghost_object_colour());
  for (const TrackedObject& seen : world.perceived_objects()) {
    if (!seen.position.allFinite()) continue;
    const double r = add_object_ghost(seen, view);
    add_rings(view, seen.position, r, Mat3::Identity(), ring);
    if (const auto o = true_object_for(world, truth, seen);
        o && (o->pose.translation() - seen.position).norm() > kGhostDistance)
      add_line(view, o->pose.translation(), seen.position, ring);
  }
}

// A camera's frustum to `depth` m ahead through its intrinsics: its centre to the four
// corners of the image, and the image's outline.
void add_frustum(SceneView& view, const Iso3& pose, const CameraIntrinsics& k, double depth,
                 const Vec4f& colour) {
  const double us[4] = {-0.5, k.width - 0.5, k.width - 0.5, -0.5};
  const double vs[4] = {-0.5, -0.5, k.height - 0.5, k.height - 0.5};
  Vec3 corner[4];
  for (int i = 0; i < 4; ++i)
    corner[i] = pose * Vec3((us[i] - k.cx) / k.fx * depth, (vs[i] - k.cy) / k.fy * depth, depth);
  for (int i = 0; i < 4; ++i) {
    add_line(view, pose.translation(), corner[i], colour);
    add_line(view, corner[i], corner[(i + 1) % 4], colour);
  }
}

void add_body_ghost(const World& world, const GhostView& what, SceneView& view) {
  const auto& truth = world.link_poses();
  const auto& belief = world.believed_link_poses();
  if (what.body) {
    // The links that sit elsewhere in the robot's belief, at their believed poses.
    std::vector<int> same;
    for (std::size_t i = 0; i < truth.size(); ++i)
      if (i >= belief.size() || !poses_differ(truth[i], belief[i]))
        same.push_back(static_cast<int>(i));
    const std::size_t first = view.shapes.size();
    if (same.size() < truth.size()) add_body_shapes(world.robot(), belief, view, same);
    for (std::size_t i = first; i < view.shapes.size(); ++i) {
      view.shapes[i].color = ghost_body_colour();
      view.shapes[i].pick_id = -1;  // a ghost is not the body: clicks go through it
    }
  }
  if (what.taxel_parts) {
    const Vec4f colour = opaque(ghost_body_colour());
    for (const SkinPart& part : world.skin().parts()) {
      const auto p = world.part_index(part.id);
      if (!p || !what.taxel_parts->count(part.id)) continue;
      const Iso3& believed = world.believed().part_pose(*p);
      if (!poses_differ(world.part_pose(part), believed)) continue;
      for (const Taxel& t : part.taxels) {
        ViewTaxel v;
        v.position = (believed * t.position).cast<float>();
        v.normal = (believed.linear() * t.normal).normalized().cast<float>();
        v.color = colour;
        v.radius = 0.75f * what.taxel_radius;
        view.taxels.push_back(v);
      }
    }
  }
  if (cameras_differ(world)) {
    constexpr double kDepth = 0.08;  // m: ahead of the face, where it can be seen
    const EyePoses t = world.true_eye_poses(), b = believed_cameras(world);
    const StereoIntrinsics& k = world.model().cameras;
    add_frustum(view, t.left, k.left, kDepth, true_camera_colour());
    add_frustum(view, t.right, k.right, kDepth, true_camera_colour());
    add_frustum(view, b.left, k.left, kDepth, opaque(ghost_body_colour()));
    add_frustum(view, b.right, k.right, kDepth, opaque(ghost_body_colour()));
  }
}
}  // namespace

void add_ghosts(const World& world, GhostMode mode, const GhostView& what, SceneView& view) {
  const GhostsShown shown = ghosts_shown(world, mode);
  if (shown.objects) add_object_ghosts(world, view);
  if (shown.body) add_body_ghost(world, what, view);
}

}  // namespace periskin
