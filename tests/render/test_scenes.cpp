#include "test_scenes.h"

#include <cmath>
#include <functional>

namespace periskin::testing {

namespace {

constexpr double kTriangleSide = 0.03;   // m, an iCub skin module
constexpr double kModuleInset = 0.82;    // taxels drawn towards the module centre
constexpr float kTaxelRadius = 0.0022f;  // m

// Calls emit(u, v) for the 10 taxel sites of every triangle that fits in
// [0, u_size] x [0, v_size], alternating up and down triangles along u.
void tile_triangles(double u_size, double v_size, bool wrap_u,
                    const std::function<void(double, double)>& emit) {
  const double s = kTriangleSide, h = s * std::sqrt(3.0) / 2;
  const int rows = int(std::floor(v_size / h));
  int per_row = int(std::floor(2 * u_size / s)) - 1;
  if (wrap_u) per_row = std::max(0, int(std::floor(2 * u_size / s)) & ~1);
  const double v0 = 0.5 * (v_size - rows * h);
  for (int r = 0; r < rows; ++r) {
    for (int k = 0; k < per_row; ++k) {
      const bool up = (k + r) % 2 == 0;
      const double u_left = k * s / 2;
      const Eigen::Vector2d a(u_left, v0 + r * h + (up ? 0 : h));
      const Eigen::Vector2d b(u_left + s, a.y());
      const Eigen::Vector2d c(u_left + s / 2, v0 + r * h + (up ? h : 0));
      const Eigen::Vector2d centroid = (a + b + c) / 3;
      for (int i = 0; i <= 3; ++i)
        for (int j = 0; j <= 3 - i; ++j) {
          const int l = 3 - i - j;
          const Eigen::Vector2d p = (a * i + b * j + c * l) / 3.0;
          const Eigen::Vector2d q = centroid + (p - centroid) * kModuleInset;
          emit(q.x(), q.y());
        }
    }
  }
}

ViewShape shape(ViewShape::Kind kind, const Vec3& size, const Vec3& at, const Vec4f& color,
                const Mat3& rotation = Mat3::Identity()) {
  ViewShape s;
  s.kind = kind;
  s.size = size;
  s.pose = Iso3::Identity();
  s.pose.linear() = rotation;
  s.pose.translation() = at;
  s.color = color;
  return s;
}

// A shape of length-axis z spanning from a to b (its centre in the middle).
ViewShape along(ViewShape::Kind kind, const Vec3& a, const Vec3& b, const Vec3& size_xy,
                const Vec4f& color) {
  const double length = (b - a).norm();
  Vec3 size = size_xy;
  size.z() = length;
  return shape(kind, size, 0.5 * (a + b), color, frame_from_z(b - a));
}

void add_taxel(SceneView& scene, const Vec3& p, const Vec3& n) {
  ViewTaxel t;
  t.position = p.cast<float>();
  t.normal = n.normalized().cast<float>();
  t.color = kIdleTaxel;
  t.radius = kTaxelRadius;
  scene.taxels.push_back(t);
}

const Vec4f kWhiteCover(0.90f, 0.90f, 0.87f, 1.0f);
const Vec4f kDarkCover(0.20f, 0.21f, 0.23f, 1.0f);
const Vec4f kJoint(0.35f, 0.36f, 0.38f, 1.0f);
const Vec4f kMetal(0.62f, 0.63f, 0.66f, 1.0f);

}  // namespace

Vec4f activation_color(float a) {
  a = std::clamp(a, 0.0f, 1.0f);
  const Vec4f green(0.15f, 0.85f, 0.25f, 1.0f);
  return kIdleTaxel + (green - kIdleTaxel) * a;
}

void add_skin_on_cylinder(SceneView& scene, const Vec3& from, const Vec3& to, double r_from,
                          double r_to, double coverage, double start) {
  const Vec3 axis = (to - from).normalized();
  const double length = (to - from).norm();
  const Mat3 frame = frame_from_z(axis);
  const double r_mid = 0.5 * (r_from + r_to);
  const double arc = 2 * kPi * r_mid * std::clamp(coverage, 0.0, 1.0);
  const double slope = (r_from - r_to) / length;
  tile_triangles(arc, length, coverage >= 1.0, [&](double u, double v) {
    const double angle = start + u / r_mid;
    const double r = r_from + (r_to - r_from) * (v / length);
    const Vec3 radial = frame.col(0) * std::cos(angle) + frame.col(1) * std::sin(angle);
    add_taxel(scene, from + axis * v + radial * r, radial + axis * slope);
  });
}

void add_skin_on_plane(SceneView& scene, const Vec3& centre, const Vec3& normal, const Vec3& u_dir,
                       double u_size, double v_size) {
  const Vec3 n = normal.normalized();
  const Vec3 u = (u_dir - u_dir.dot(n) * n).normalized();
  const Vec3 v = n.cross(u);
  tile_triangles(u_size, v_size, false, [&](double a, double b) {
    add_taxel(scene, centre + u * (a - u_size / 2) + v * (b - v_size / 2), n);
  });
}

SceneView primitives_scene() {
  SceneView s;
  using K = ViewShape::Kind;
  const double z = 0.05;
  s.shapes.push_back(shape(K::Box, Vec3(0.12, 0.12, 0.16), Vec3(0, -0.36, z),
                           Vec4f(0.85f, 0.25f, 0.2f, 1),
                           Eigen::AngleAxisd(0.5, Vec3::UnitZ()).toRotationMatrix()));
  s.shapes.push_back(
      shape(K::Cylinder, Vec3(0.075, 0.04, 0.2), Vec3(0, -0.18, z), Vec4f(0.2f, 0.45f, 0.9f, 1)));
  s.shapes.push_back(
      shape(K::Sphere, Vec3(0.075, 0, 0), Vec3(0, 0, z), Vec4f(0.25f, 0.75f, 0.3f, 1)));
  s.shapes.push_back(shape(K::Capsule, Vec3(0.05, 0, 0.12), Vec3(0, 0.18, z),
                           Vec4f(0.95f, 0.75f, 0.2f, 1),
                           Eigen::AngleAxisd(0.4, Vec3::UnitX()).toRotationMatrix()));
  s.shapes.push_back(
      shape(K::Ellipsoid, Vec3(0.05, 0.07, 0.1), Vec3(0, 0.36, z), Vec4f(0.65f, 0.35f, 0.8f, 1)));
  s.floor_z = -0.2;
  return s;
}

SceneView skin_patch_scene() {
  SceneView s;
  using K = ViewShape::Kind;
  // A left forearm at home, elbow to wrist, with its skin on the lower half.
  const Vec3 elbow(-0.104, -0.171, 0.056), wrist(-0.239, -0.209, 0.040);
  // A cylinder's size is (r at -z = the elbow side, r at +z = the wrist side, length).
  s.shapes.push_back(along(K::Cylinder, elbow, wrist, Vec3(0.038, 0.03, 0), kDarkCover));
  s.shapes.push_back(shape(K::Sphere, Vec3(0.03, 0, 0), elbow, kJoint));
  s.shapes.push_back(along(K::Box, wrist, wrist + (wrist - elbow).normalized() * 0.07,
                           Vec3(0.065, 0.024, 0), kWhiteCover));
  add_skin_on_cylinder(s, elbow, wrist, 0.038, 0.030, 1.0, 0.0);
  // Activation rises towards the wrist on the side facing the ball; two touched taxels.
  const Vec3 ball(-0.15, -0.17, 0.16);
  for (std::size_t i = 0; i < s.taxels.size(); ++i) {
    ViewTaxel& t = s.taxels[i];
    const Vec3 p = t.position.cast<double>();
    const double facing = t.normal.cast<double>().dot((ball - p).normalized());
    const double a = std::clamp((facing - 0.3) * 1.6, 0.0, 1.0) *
                     std::clamp((0.2 - (ball - p).norm()) * 9, 0.0, 1.0);
    t.color = activation_color(float(a));
    if (i % 97 == 5) t.highlighted = true;
  }
  // A touch near the elbow, on the side the screenshot camera sees.
  const Vec3 axis = (wrist - elbow).normalized();
  Vec3 outward(-0.5, -0.7, 0.5);
  outward = (outward - outward.dot(axis) * axis).normalized();
  const Vec3 contact = elbow + (wrist - elbow) * 0.3 + outward * 0.036;
  for (ViewTaxel& t : s.taxels)
    if ((t.position.cast<double>() - contact).norm() < 0.012) t.color = kTouchTaxel;
  // Receptive fields of two activated taxels.
  int cones = 0;
  for (const ViewTaxel& t : s.taxels) {
    if (cones >= 2 || t.color.y() < 0.8f) continue;
    ViewCone c;
    c.apex = t.position;
    c.axis = t.normal;
    c.start = 0.0f;
    c.length = 0.16f;
    c.half_angle = 0.45f;
    c.color = Vec4f(0.2f, 0.85f, 0.35f, 0.16f);
    s.cones.push_back(c);
    cones += 1;
  }
  s.shapes.push_back(shape(K::Sphere, Vec3(0.025, 0, 0), ball, Vec4f(0.95f, 0.45f, 0.1f, 1)));
  for (int i = 0; i < 12; ++i) {
    ViewLine l;
    const double t0 = i / 12.0, t1 = (i + 1) / 12.0;
    // From far out in front of the arm to the ball.
    auto at = [&](double t) -> Vec3f {
      return Vec3f((ball + Vec3(-0.2, -0.25, 0.12) * (1 - t)).cast<float>());
    };
    l.from = at(t0);
    l.to = at(t1);
    l.color = Vec4f(1.0f, 0.7f, 0.3f, 0.9f);
    s.lines.push_back(l);
  }
  ViewArrow a;
  a.from = Vec3f(-0.2f, -0.2f, 0.06f);
  a.to = Vec3f(-0.17f, -0.14f, 0.0f);
  a.radius = 0.0025f;
  a.color = Vec4f(1.0f, 0.8f, 0.1f, 1.0f);
  s.arrows.push_back(a);
  s.floor_z = -0.6;
  return s;
}

SceneView mannequin_scene() {
  SceneView s;
  using K = ViewShape::Kind;
  // Legs and pelvis.
  s.shapes.push_back(shape(K::Box, Vec3(0.09, 0.16, 0.07), Vec3(0.0, 0, -0.09), kWhiteCover));
  for (double side : {-1.0, 1.0}) {
    const Vec3 hip(0.0, side * 0.068, -0.12), knee(-0.01, side * 0.07, -0.355),
        ankle(0.0, side * 0.07, -0.555);
    s.shapes.push_back(along(K::Cylinder, hip, knee, Vec3(0.038, 0.032, 0), kWhiteCover));
    s.shapes.push_back(shape(K::Sphere, Vec3(0.033, 0, 0), knee, kJoint));
    s.shapes.push_back(along(K::Cylinder, knee, ankle, Vec3(0.03, 0.026, 0), kWhiteCover));
    s.shapes.push_back(
        shape(K::Box, Vec3(0.12, 0.055, 0.04), Vec3(-0.03, side * 0.07, -0.58), kJoint));
  }
  // Torso.
  s.shapes.push_back(shape(K::Cylinder, Vec3(0.05, 0.055, 0.07), Vec3(0, 0, 0.0), kJoint));
  s.shapes.push_back(shape(K::Box, Vec3(0.10, 0.12, 0.06), Vec3(0.0, 0, 0.065), kWhiteCover));
  s.shapes.push_back(shape(K::Box, Vec3(0.109, 0.134, 0.118), Vec3(0.0, 0, 0.15), kWhiteCover));
  // Neck, head, eyes.
  s.shapes.push_back(shape(K::Cylinder, Vec3(0.015, 0.015, 0.077), Vec3(-0.005, 0, 0.245), kMetal));
  s.shapes.push_back(
      shape(K::Ellipsoid, Vec3(0.058, 0.052, 0.06), Vec3(-0.01, 0, 0.33), kWhiteCover));
  for (double side : {-1.0, 1.0}) {
    s.shapes.push_back(shape(K::Sphere, Vec3(0.014, 0, 0), Vec3(-0.058, side * 0.034, 0.345),
                             Vec4f(0.95f, 0.95f, 0.95f, 1)));
    s.shapes.push_back(shape(K::Sphere, Vec3(0.0065, 0, 0), Vec3(-0.0705, side * 0.034, 0.345),
                             Vec4f(0.05f, 0.05f, 0.06f, 1)));
  }
  // Arms at home (reference sanity figures), left = -y.
  for (double side : {-1.0, 1.0}) {
    const Vec3 shoulder(-0.011, side * 0.110, 0.175), elbow(-0.104, side * 0.171, 0.056);
    const Vec3 wrist(-0.239, side * 0.209, 0.040), hand(-0.304, side * 0.202, 0.026);
    s.shapes.push_back(shape(K::Sphere, Vec3(0.034, 0, 0), shoulder, kJoint));
    s.shapes.push_back(along(K::Cylinder, shoulder - Vec3(0, side * 0.04, 0), shoulder,
                             Vec3(0.031, 0.031, 0), kMetal));
    s.shapes.push_back(along(K::Cylinder, shoulder, elbow, Vec3(0.030, 0.030, 0), kWhiteCover));
    s.shapes.push_back(shape(K::Sphere, Vec3(0.031, 0, 0), elbow, kJoint));
    s.shapes.push_back(along(K::Cylinder, elbow, wrist, Vec3(0.036, 0.029, 0), kDarkCover));
    const Vec3 along_hand = (hand - wrist).normalized();
    const Vec3 palm_centre = wrist + along_hand * 0.045;
    Mat3 palm_frame = frame_from_z(along_hand);
    s.shapes.push_back(
        shape(K::Box, Vec3(0.065, 0.022, 0.069), palm_centre, kDarkCover, palm_frame));
    const double lengths[] = {0.080, 0.084, 0.080, 0.073};
    for (int f = 0; f < 4; ++f) {
      const Vec3 base = palm_centre + along_hand * 0.034 + palm_frame.col(0) * (-0.024 + 0.016 * f);
      s.shapes.push_back(along(K::Capsule, base, base + along_hand * (lengths[f] - 0.013),
                               Vec3(0.0065, 0, 0), kJoint));
    }
    const Vec3 thumb = palm_centre + palm_frame.col(0) * 0.034 * side - along_hand * 0.01;
    s.shapes.push_back(along(K::Capsule, thumb,
                             thumb + (along_hand + palm_frame.col(1) * -0.8).normalized() * 0.05,
                             Vec3(0.0065, 0, 0), kJoint));
    // Skin: the forearm all round, the upper arm, the palm.
    add_skin_on_cylinder(s, elbow, wrist, 0.036, 0.029, 1.0, 0.0);
    add_skin_on_cylinder(s, shoulder + (elbow - shoulder).normalized() * 0.035, elbow, 0.030, 0.030,
                         1.0, 0.3);
    add_skin_on_plane(s, palm_centre + palm_frame.col(1) * -0.0112, palm_frame.col(1) * -1,
                      along_hand, 0.066, 0.06);
  }
  // The chest skin on the front face.
  add_skin_on_plane(s, Vec3(-0.0548, 0, 0.15), -Vec3::UnitX(), Vec3::UnitY(), 0.132, 0.116);

  // An object approaching the left hand: activation, a touch, cones, arrow.
  const Vec3 ball(-0.2, -0.23, 0.16);
  int cones = 0;
  for (std::size_t i = 0; i < s.taxels.size(); ++i) {
    ViewTaxel& t = s.taxels[i];
    const Vec3 p = t.position.cast<double>();
    const double d = (ball - p).norm();
    const double facing = t.normal.cast<double>().dot((ball - p) / d);
    const double a =
        std::clamp((facing - 0.2) * 1.5, 0.0, 1.0) * std::clamp((0.24 - d) * 7, 0.0, 1.0);
    t.color = activation_color(float(a));
    if (a > 0.7 && cones < 4 && i % 5 == 0) {
      ViewCone c;
      c.apex = t.position;
      c.axis = t.normal;
      c.length = 0.15f;
      c.half_angle = 0.4f;
      c.color = Vec4f(0.2f, 0.85f, 0.35f, 0.14f);
      s.cones.push_back(c);
      t.highlighted = true;
      ++cones;
    }
  }
  // Touch on the right forearm.
  for (std::size_t i = 0; i < s.taxels.size(); ++i) {
    const Vec3 p = s.taxels[i].position.cast<double>();
    if ((p - Vec3(-0.19, 0.23, 0.02)).norm() < 0.016) s.taxels[i].color = kTouchTaxel;
  }
  s.shapes.push_back(shape(K::Sphere, Vec3(0.03, 0, 0), ball, Vec4f(0.95f, 0.45f, 0.1f, 1)));
  for (int i = 0; i < 16; ++i) {
    ViewLine l;
    auto at = [&](double t) -> Vec3f {
      return Vec3f((ball + Vec3(-0.3, -0.15, 0.2) * t).cast<float>());
    };
    l.from = at((i + 1) / 16.0);
    l.to = at(i / 16.0);
    l.color = Vec4f(1.0f, 0.7f, 0.3f, 0.9f);
    s.lines.push_back(l);
  }
  ViewArrow a;
  a.from = Vec3f(-0.27f, -0.2f, 0.05f);
  a.to = Vec3f(-0.22f, -0.14f, 0.0f);
  a.radius = 0.003f;
  s.arrows.push_back(a);
  return s;
}

}  // namespace periskin::testing
