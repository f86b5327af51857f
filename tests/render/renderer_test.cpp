#include "render/renderer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <ostream>
#include <set>

#include "core/error.h"
#include "core/file_io.h"
#include "core/resources.h"
#include "gl_fixture.h"
#include "render/framebuffer.h"
#include "render/gl.h"
#include "support/test_support.h"
#include "test_scenes.h"

namespace periskin {
namespace {

using testing::project_to_pixel;
using testing::render_offscreen;
using testing::rgb_at;

constexpr int kW = 240, kH = 180;

Camera looking_at(const Vec3& target, double distance = 1.0) {
  Camera c;
  c.target = target;
  c.distance = distance;
  c.azimuth = 0.3;
  c.elevation = 0.35;
  return c;
}

SceneView empty_scene() {
  SceneView s;
  s.show_floor = false;
  return s;
}

bool reddish(const std::array<int, 3>& c) {
  return c[0] > 90 && c[0] > 2 * c[1] && c[0] > 2 * c[2];
}
bool greenish(const std::array<int, 3>& c) {
  return c[1] > 90 && c[1] > 1.5 * c[0] && c[1] > 1.5 * c[2];
}
bool bluish(const std::array<int, 3>& c) {
  return c[2] > 90 && c[2] > 1.5 * c[0] && c[2] > 1.3 * c[1];
}
int brightness(const std::array<int, 3>& c) {
  return c[0] + c[1] + c[2];
}

}  // namespace
// gtest names the level in failures, not its bytes.
void PrintTo(RenderQuality q, std::ostream* os) {
  *os << to_string(q);
}
namespace {

// What a picture must show holds at both quality levels (render_options.h); the
// tests below it are about one level.
class RendererLevelsGLTest : public ::testing::TestWithParam<RenderQuality> {
 protected:
  RenderOptions options() const {
    RenderOptions o;
    o.quality = GetParam();
    return o;
  }
};

TEST_P(RendererLevelsGLTest, EmptySceneIsTheBackgroundGradient) {
  SceneView s = empty_scene();
  s.background = Vec4f(0.3f, 0.3f, 0.4f, 1);
  const Image img = render_offscreen(s, Camera{}, kW, kH, options());
  const auto top = rgb_at(img, kW / 2, 2), bottom = rgb_at(img, kW / 2, kH - 3);
  EXPECT_GT(brightness(top), brightness(bottom) + 60);  // lighter at the top
  EXPECT_GT(top[2], top[0]);                            // keeps the blue tint
  // Uniform across a row.
  EXPECT_EQ(rgb_at(img, 3, kH / 2), rgb_at(img, kW - 4, kH / 2));
  for (std::size_t i = 3; i < img.rgba.size(); i += 4) ASSERT_EQ(img.rgba[i], 255);
}

TEST_P(RendererLevelsGLTest, EachPrimitiveKindLandsWhereTheCameraProjectsIt) {
  using K = ViewShape::Kind;
  const struct {
    K kind;
    Vec3 size;
  } kinds[] = {{K::Box, Vec3(0.06, 0.06, 0.06)},
               {K::Cylinder, Vec3(0.04, 0.02, 0.08)},
               {K::Sphere, Vec3(0.04, 0, 0)},
               {K::Capsule, Vec3(0.025, 0, 0.05)},
               {K::Ellipsoid, Vec3(0.03, 0.05, 0.04)}};
  const Vec3 at(0.1, -0.25, 0.2);  // off-centre on purpose
  const Camera cam = looking_at(Vec3(0, 0, 0.1), 1.2);
  for (const auto& k : kinds) {
    SceneView s = empty_scene();
    ViewShape shape;
    shape.kind = k.kind;
    shape.size = k.size;
    shape.pose.translation() = at;
    shape.color = Vec4f(0.9f, 0.05f, 0.05f, 1);
    s.shapes.push_back(shape);
    const Image img = render_offscreen(s, cam, kW, kH, options());
    const auto px = project_to_pixel(cam, at, kW, kH);
    const auto c = rgb_at(img, int(px.x()), int(px.y()));
    EXPECT_TRUE(reddish(c)) << "kind " << int(k.kind) << " at " << px.transpose() << ": " << c[0]
                            << "," << c[1] << "," << c[2];
    // Well away from it: background.
    const auto far = project_to_pixel(cam, at + Vec3(0, 0.3, 0), kW, kH);
    EXPECT_FALSE(reddish(rgb_at(img, int(far.x()), int(far.y())))) << int(k.kind);
  }
}

TEST(RendererGLTest, LightingShadesTheBodyAndTheShadowFallsOnTheFloor) {
  SceneView without = empty_scene();
  without.show_floor = true;
  without.floor_z = -0.3;
  SceneView with = without;
  ViewShape ball;
  ball.kind = ViewShape::Kind::Sphere;
  ball.size = Vec3(0.08, 0, 0);
  ball.pose.translation() = Vec3(0, 0, 0.0);
  ball.color = Vec4f(0.9f, 0.1f, 0.1f, 1);
  with.shapes.push_back(ball);
  Camera cam = looking_at(Vec3(0, 0, -0.15), 1.4);
  cam.elevation = 0.7;
  const Image a = render_offscreen(without, cam, kW, kH);
  const Image b = render_offscreen(with, cam, kW, kH);
  // Floor pixels (not the ball itself) darkened by the ball: its shadow.
  int shadowed = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const auto ca = rgb_at(a, x, y), cb = rgb_at(b, x, y);
      if (!reddish(cb) && brightness(cb) + 45 < brightness(ca)) ++shadowed;
    }
  EXPECT_GT(shadowed, 150);
  // The ball is shaded: its brightest and darkest red differ a lot.
  int lo = 999, hi = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x)
      if (reddish(rgb_at(b, x, y))) {
        lo = std::min(lo, rgb_at(b, x, y)[0]);
        hi = std::max(hi, rgb_at(b, x, y)[0]);
      }
  EXPECT_GT(hi - lo, 60);
}

TEST_P(RendererLevelsGLTest, ThousandsOfTaxelsAreDrawnInstancedWithTheirOwnColours) {
  // A 60 x 50 grid of taxels on a plane facing the camera, in three colours.
  SceneView s = empty_scene();
  const Camera cam = [] {
    Camera c;
    c.target = Vec3::Zero();
    c.distance = 0.5;
    c.azimuth = 0;
    c.elevation = 0;
    return c;
  }();
  const int nx = 60, ny = 50;
  const float pitch = 0.006f;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      ViewTaxel t;
      t.position = Vec3f(0, (i - nx / 2 + 0.5f) * pitch, (j - ny / 2 + 0.5f) * pitch);
      t.normal = -Vec3f::UnitX();  // towards the camera
      t.radius = 0.0022f;
      const int k = (i + j) % 3;
      t.color = k == 0   ? testing::kIdleTaxel
                : k == 1 ? testing::activation_color(1)
                         : testing::kTouchTaxel;
      s.taxels.push_back(t);
    }
  ASSERT_EQ(s.taxels.size(), 3000u);
  const int w = 640, h = 480;
  const Image img = render_offscreen(s, cam, w, h, options());
  int right = 0, checked = 0, gaps = 0;
  for (std::size_t n = 0; n < s.taxels.size(); n += 7) {
    const ViewTaxel& t = s.taxels[n];
    const auto px = project_to_pixel(cam, t.position.cast<double>(), w, h);
    const auto c = rgb_at(img, int(px.x()), int(px.y()));
    const bool ok = t.color.x() > 0.9f   ? reddish(c)
                    : t.color.y() > 0.8f ? greenish(c)
                                         : std::abs(c[0] - c[1]) < 20 && c[0] > 60;
    right += ok;
    ++checked;
    // Between two neighbours (half a pitch away on the diagonal) there is no disc.
    const auto gap =
        project_to_pixel(cam, (t.position + Vec3f(0, pitch / 2, pitch / 2)).cast<double>(), w, h);
    const auto g = rgb_at(img, int(gap.x()), int(gap.y()));
    gaps += !reddish(g) && !greenish(g);
  }
  EXPECT_EQ(right, checked);
  EXPECT_EQ(gaps, checked);
}

TEST_P(RendererLevelsGLTest, TaxelsOnACoverWinOverItAndHighlightedOnesGetARing) {
  SceneView s = empty_scene();
  ViewShape cover;
  cover.kind = ViewShape::Kind::Box;
  cover.size = Vec3(0.02, 0.2, 0.2);
  cover.pose.translation() = Vec3(0.01, 0, 0);  // front face at x = 0
  cover.color = Vec4f(0.2f, 0.2f, 0.8f, 1);
  s.shapes.push_back(cover);
  ViewTaxel plain, ringed;
  plain.position = Vec3f(0, -0.02f, 0);
  plain.normal = -Vec3f::UnitX();
  plain.color = testing::activation_color(1);
  plain.radius = 0.004f;
  ringed = plain;
  ringed.position = Vec3f(0, 0.02f, 0);
  ringed.highlighted = true;
  s.taxels = {plain, ringed};
  for (double azimuth : {0.0, 1.2}) {  // face-on and at a grazing angle
    Camera cam;
    cam.target = Vec3::Zero();
    cam.distance = 0.3;
    cam.azimuth = azimuth;
    cam.elevation = 0.1;
    const Image img = render_offscreen(s, cam, kW, kH, options());
    for (const ViewTaxel& t : s.taxels) {
      const auto px = project_to_pixel(cam, t.position.cast<double>(), kW, kH);
      EXPECT_TRUE(greenish(rgb_at(img, int(px.x()), int(px.y())))) << "azimuth " << azimuth;
    }
    if (azimuth != 0.0) continue;
    // 1.4 radii out along y: the ring (yellow: red and green high, blue low) or the cover.
    auto ring_sample = [&](const ViewTaxel& t) {
      const Vec3 p = t.position.cast<double>() + Vec3(0, 0, 1.42 * t.radius);
      const auto px = project_to_pixel(cam, p, kW, kH);
      return rgb_at(img, int(px.x()), int(px.y()));
    };
    const auto r1 = ring_sample(ringed), r0 = ring_sample(plain);
    EXPECT_TRUE(r1[0] > 150 && r1[1] > 110 && r1[2] < 110) << r1[0] << "," << r1[1] << "," << r1[2];
    EXPECT_TRUE(bluish(r0)) << r0[0] << "," << r0[1] << "," << r0[2];
  }
}

// Each ring takes its taxel's ring_color (the selection yellow, the controller's voters
// cyan, ...), and a ring_color that is not finite falls back to the selection's yellow.
TEST_P(RendererLevelsGLTest, EachRingHasItsTaxelsRingColour) {
  SceneView s = empty_scene();
  ViewShape cover;
  cover.kind = ViewShape::Kind::Box;
  cover.size = Vec3(0.02, 0.3, 0.2);
  cover.pose.translation() = Vec3(0.01, 0, 0);
  cover.color = Vec4f(0.35f, 0.35f, 0.35f, 1);
  s.shapes.push_back(cover);
  ViewTaxel t;
  t.normal = -Vec3f::UnitX();
  t.color = testing::activation_color(1);
  t.radius = 0.004f;
  t.highlighted = true;
  const Vec4f colours[] = {Vec4f(1.0f, 0.80f, 0.18f, 1), Vec4f(0.20f, 0.90f, 1.0f, 1),
                           Vec4f(1.0f, 0.1f, 0.9f, 1), Vec4f(std::nanf(""), 0.0f, 0.0f, 1)};
  for (int i = 0; i < 4; ++i) {
    t.position = Vec3f(0, -0.06f + 0.04f * i, 0);
    t.ring_color = colours[i];
    s.taxels.push_back(t);
  }
  Camera cam;
  cam.target = Vec3::Zero();
  cam.distance = 0.3;
  cam.azimuth = 0;
  cam.elevation = 0.1;
  const Image img = render_offscreen(s, cam, kW, kH, options());
  auto ring_sample = [&](const ViewTaxel& taxel) {
    const Vec3 p = taxel.position.cast<double>() + Vec3(0, 0, 1.42 * taxel.radius);
    const auto px = project_to_pixel(cam, p, kW, kH);
    return rgb_at(img, int(px.x()), int(px.y()));
  };
  const auto yellow = ring_sample(s.taxels[0]), cyan = ring_sample(s.taxels[1]),
             magenta = ring_sample(s.taxels[2]), fallback = ring_sample(s.taxels[3]);
  auto text = [](const std::array<int, 3>& c) {
    return std::to_string(c[0]) + "," + std::to_string(c[1]) + "," + std::to_string(c[2]);
  };
  EXPECT_TRUE(yellow[0] > 150 && yellow[1] > 110 && yellow[2] < 110) << text(yellow);
  EXPECT_TRUE(cyan[2] > 150 && cyan[1] > 150 && cyan[0] < 110) << text(cyan);
  EXPECT_TRUE(magenta[0] > 150 && magenta[2] > 150 && magenta[1] < 110) << text(magenta);
  EXPECT_TRUE(fallback[0] > 150 && fallback[1] > 110 && fallback[2] < 110) << text(fallback);
  // The discs inside the rings stay the taxels' own colour.
  for (const ViewTaxel& taxel : s.taxels) {
    const auto px = project_to_pixel(cam, taxel.position.cast<double>(), kW, kH);
    EXPECT_TRUE(greenish(rgb_at(img, int(px.x()), int(px.y()))));
  }
}

TEST_P(RendererLevelsGLTest, TranslucentShapesBlendOverWhatIsBehindAndHideBehindOpaque) {
  const Camera cam = [] {
    Camera c;
    c.target = Vec3::Zero();
    c.distance = 0.8;
    c.azimuth = 0;
    c.elevation = 0;
    return c;
  }();
  ViewShape back_box;
  back_box.kind = ViewShape::Kind::Box;
  back_box.size = Vec3(0.02, 0.3, 0.3);
  back_box.pose.translation() = Vec3(0.1, 0, 0);
  back_box.color = Vec4f(0.9f, 0.1f, 0.1f, 1);
  ViewShape glass;
  glass.kind = ViewShape::Kind::Sphere;
  glass.size = Vec3(0.06, 0, 0);
  glass.color = Vec4f(0.1f, 0.2f, 0.95f, 0.45f);
  SceneView s = empty_scene();
  s.shapes = {glass, back_box};  // translucent first in the list: order must not matter
  const Image mixed = render_offscreen(s, cam, kW, kH, options());
  const auto c = rgb_at(mixed, kW / 2, kH / 2);
  EXPECT_GT(c[0], 60) << "red behind shows through";
  EXPECT_GT(c[2], 60) << "blue glass in front";
  s.shapes[0].color.w() = 1.0f;
  const auto solid = rgb_at(render_offscreen(s, cam, kW, kH, options()), kW / 2, kH / 2);
  EXPECT_TRUE(bluish(solid));
  // Behind the opaque box, a translucent sphere is not seen at all.
  s.shapes[0].color.w() = 0.45f;
  s.shapes[0].pose.translation() = Vec3(0.3, 0, 0);
  const auto hidden = rgb_at(render_offscreen(s, cam, kW, kH, options()), kW / 2, kH / 2);
  EXPECT_TRUE(reddish(hidden));
}

TEST_P(RendererLevelsGLTest, ConesAreTranslucentDepthTestedAndReadAsCones) {
  const Camera cam = [] {
    Camera c;
    c.target = Vec3(0, 0, 0.1);
    c.distance = 0.7;
    c.azimuth = 0;
    c.elevation = 0;
    return c;
  }();
  SceneView s = empty_scene();
  ViewCone cone;
  cone.apex = Vec3f(0, 0, 0);
  cone.axis = Vec3f::UnitZ();
  cone.length = 0.2f;
  cone.half_angle = 0.5f;
  cone.color = Vec4f(0.2f, 0.85f, 0.3f, 0.25f);
  s.cones = {cone};
  const Image bg = render_offscreen(empty_scene(), cam, kW, kH, options());
  const Image img = render_offscreen(s, cam, kW, kH, options());
  auto at = [&](const Image& i, const Vec3& p) {
    const auto px = project_to_pixel(cam, p, kW, kH);
    return rgb_at(i, int(px.x()), int(px.y()));
  };
  // Inside the cone (near the far end, on the axis): tinted green.
  const auto inside = at(img, Vec3(0, 0, 0.17)), before = at(bg, Vec3(0, 0, 0.17));
  EXPECT_GT(inside[1] - before[1], 15);
  EXPECT_GT(inside[1] - inside[0], before[1] - before[0] + 10);
  // Outside the cone near its apex: untouched background.
  EXPECT_EQ(at(img, Vec3(0, 0.08, 0.01)), at(bg, Vec3(0, 0.08, 0.01)));
  // The silhouette is denser than the middle (the rim).
  const double r = 0.17 * std::tan(0.5);
  const auto edge = at(img, Vec3(0, r * 0.96, 0.17));
  EXPECT_GT(edge[1] - before[1], inside[1] - before[1]);
  // Behind an opaque wall it is hidden; a wall behind it shows through it.
  ViewShape wall;
  wall.kind = ViewShape::Kind::Box;
  wall.size = Vec3(0.01, 0.5, 0.5);
  wall.color = Vec4f(0.9f, 0.1f, 0.1f, 1);
  wall.pose.translation() = Vec3(-0.2, 0, 0.1);  // between camera and cone
  s.shapes = {wall};
  const Image hidden = render_offscreen(s, cam, kW, kH, options());
  s.shapes.clear();
  const Image wall_only = [&] {
    SceneView w = empty_scene();
    w.shapes = {wall};
    return render_offscreen(w, cam, kW, kH, options());
  }();
  EXPECT_EQ(at(hidden, Vec3(0, 0, 0.17)), at(wall_only, Vec3(0, 0, 0.17)));
  wall.pose.translation() = Vec3(0.3, 0, 0.1);  // behind the cone
  s.shapes = {wall};
  const auto through = at(render_offscreen(s, cam, kW, kH, options()), Vec3(0, 0, 0.17));
  SceneView wall_behind = empty_scene();
  wall_behind.shapes = {wall};
  const auto bare = at(render_offscreen(wall_behind, cam, kW, kH, options()), Vec3(0, 0, 0.17));
  EXPECT_GT(through[0], 90);            // the red wall shows through...
  EXPECT_GT(through[1], bare[1] + 15);  // ...tinted green by the cone
}

TEST_P(RendererLevelsGLTest, ArrowsAndLinesAreDrawnWhereTheyAre) {
  const Camera cam = looking_at(Vec3::Zero(), 0.8);
  SceneView s = empty_scene();
  ViewArrow a;
  a.from = Vec3f(0, -0.15f, 0);
  a.to = Vec3f(0, 0.05f, 0);
  a.radius = 0.008f;
  a.color = Vec4f(0.1f, 0.3f, 0.95f, 1);
  s.arrows = {a};
  ViewLine l;
  l.from = Vec3f(0, -0.15f, 0.12f);
  l.to = Vec3f(0, 0.15f, 0.12f);
  l.color = Vec4f(1, 0, 0, 1);
  s.lines = {l};
  const Image img = render_offscreen(s, cam, kW, kH, options());
  auto at = [&](const Vec3& p) {
    const auto px = project_to_pixel(cam, p, kW, kH);
    return rgb_at(img, int(std::lround(px.x())), int(std::lround(px.y())));
  };
  EXPECT_TRUE(bluish(at(Vec3(0, -0.08, 0)))) << "shaft";
  EXPECT_TRUE(bluish(at(Vec3(0, 0.03, 0)))) << "head";
  // The head is wider than the shaft: more blue pixels across it.
  auto blue_across = [&](double y) {
    std::set<std::pair<int, int>> blue;
    for (double z = -0.03; z <= 0.03; z += 0.0005) {
      const auto px = project_to_pixel(cam, Vec3(0, y, z), kW, kH);
      const int ix = int(std::lround(px.x())), iy = int(std::lround(px.y()));
      if (bluish(rgb_at(img, ix, iy))) blue.insert({ix, iy});
    }
    return blue.size();
  };
  EXPECT_GT(blue_across(0.02), blue_across(-0.08) + 2);
  // A one-pixel line: red along its projection (within a pixel, as it is anti-aliased).
  int red = 0;
  for (int i = 1; i <= 8; ++i) {
    const auto px = project_to_pixel(cam, Vec3(0, -0.15 + 0.3 * i / 9.0, 0.12), kW, kH);
    int best = -999;
    for (int dy = -1; dy <= 1; ++dy) {
      const auto c = rgb_at(img, int(px.x()), int(px.y()) + dy);
      best = std::max(best, c[0] - c[2]);
    }
    red += best > 60;
  }
  EXPECT_EQ(red, 8);
}

TEST_P(RendererLevelsGLTest, SameSceneAndCameraGiveTheSamePixels) {
  const SceneView s = testing::skin_patch_scene();
  const Camera cam = *camera_preset("left_arm");
  const Image a = render_offscreen(s, cam, 320, 240, options());
  const Image b = render_offscreen(s, cam, 320, 240, options());
  EXPECT_EQ(a.rgba, b.rgba);
  // A fresh renderer (new buffers, new programs) gives the same pixels too.
  Renderer fresh;
  Framebuffer fb(320, 240, msaa_samples_for(GetParam()));
  fb.bind();
  fresh.render(s, cam, 320, 240, options());
  EXPECT_EQ(fb.read().rgba, a.rgba);
}

TEST(RendererGLTest, AReusedShadowMapFollowsTheScene) {
  // The shadow map is kept while the casters do not move: moving one, then
  // moving it back, must give exactly the pictures of fresh renders.
  SceneView s = testing::primitives_scene();
  const Camera cam = *camera_preset("three_quarter");
  const Image first = render_offscreen(s, cam, 200, 150);
  EXPECT_EQ(render_offscreen(s, cam, 200, 150).rgba, first.rgba);
  SceneView moved = s;
  moved.shapes[2].pose.translation() += Vec3(0, 0, 0.1);
  const Image after_move = render_offscreen(moved, cam, 200, 150);
  EXPECT_NE(after_move.rgba, first.rgba);
  Renderer fresh;
  Framebuffer fb(200, 150);
  fb.bind();
  fresh.render(moved, cam, 200, 150);
  EXPECT_EQ(fb.read().rgba, after_move.rgba);
  EXPECT_EQ(render_offscreen(s, cam, 200, 150).rgba, first.rgba);
}

TEST_P(RendererLevelsGLTest, LeavesAStateImGuiCanDrawOn) {
  testing::headless_context();
  Framebuffer fb(64, 48, msaa_samples_for(GetParam()));
  fb.bind();
  GLint bound = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &bound);
  RenderOptions o = options();
  o.resolution_scale = 0.5f;  // fast: through its own target and back
  testing::shared_renderer().render(testing::skin_patch_scene(), Camera{}, 64, 48, o);
  GLint v = -1;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &v);
  EXPECT_EQ(v, bound);
  glGetIntegerv(GL_CURRENT_PROGRAM, &v);
  EXPECT_EQ(v, 0);
  glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &v);
  EXPECT_EQ(v, 0);
  glGetIntegerv(GL_ACTIVE_TEXTURE, &v);
  EXPECT_EQ(v, GL_TEXTURE0);
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &v);
  EXPECT_EQ(v, 0);
  GLint viewport[4];
  glGetIntegerv(GL_VIEWPORT, viewport);
  EXPECT_EQ(viewport[2], 64);
  EXPECT_EQ(viewport[3], 48);
  EXPECT_FALSE(glIsEnabled(GL_DEPTH_TEST));
  EXPECT_FALSE(glIsEnabled(GL_BLEND));
  EXPECT_FALSE(glIsEnabled(GL_CULL_FACE));
  EXPECT_FALSE(glIsEnabled(GL_SCISSOR_TEST));
  GLboolean depth_mask = GL_FALSE;
  glGetBooleanv(GL_DEPTH_WRITEMASK, &depth_mask);
  EXPECT_TRUE(depth_mask);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_P(RendererLevelsGLTest, NonFiniteAndAbsurdSceneDataIsSkippedNotACrash) {
  SceneView s = testing::primitives_scene();
  s.shapes[0].size = Vec3(NAN, 1, 1);
  s.shapes[1].pose.translation() = Vec3(INFINITY, 0, 0);
  s.shapes[2].size = Vec3::Zero();
  s.shapes[3].color = Vec4f(NAN, 0, 0, 1);
  ViewTaxel t;
  t.normal = Vec3f::Zero();
  s.taxels = {t};
  ViewCone c;
  c.half_angle = 3.0f;
  s.cones = {c};
  ViewArrow a;
  a.to = a.from;
  s.arrows = {a};
  ViewLine l;
  l.from = Vec3f(NAN, 0, 0);
  s.lines = {l};
  s.floor_z = NAN;
  s.background = Vec4f(NAN, 2, -1, 1);
  EXPECT_NO_THROW(render_offscreen(s, *camera_preset("front"), 64, 48, options()));
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST(RendererGLTest, BadSizesAndCamerasAreErrors) {
  testing::headless_context();
  Renderer& r = testing::shared_renderer();
  const SceneView s = empty_scene();
  EXPECT_THROW(r.render(s, Camera{}, 0, 10), Error);
  EXPECT_THROW(r.render(s, Camera{}, 10, -3), Error);
  Camera bad;
  bad.distance = NAN;
  EXPECT_THROW(r.render(s, bad, 10, 10), Error);
  bad = Camera{};
  bad.fovy = 4;
  EXPECT_THROW(r.render(s, bad, 10, 10), Error);
}

TEST(RendererGLTest, BrokenShaderIsAnErrorNamingItsFileAndLine) {
  testing::headless_context();
  testing::TempDir dir;
  const auto shaders = resource_dir("shaders");
  for (const auto& entry : std::filesystem::directory_iterator(shaders))
    std::filesystem::copy_file(entry.path(), dir.path() / entry.path().filename());
  std::string taxel = read_text_file(dir / "taxel.frag");
  const std::size_t at = taxel.find("void main() {");
  const int expected_line = int(std::count(taxel.begin(), taxel.begin() + long(at), '\n')) + 2;
  taxel.replace(at, 13, "void main() {\n  syntax error here;");
  write_file_atomic(dir / "taxel.frag", taxel);
  try {
    Renderer r(dir.path());
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_EQ(std::filesystem::path(e.where().file).filename(), "taxel.frag") << e.what();
    EXPECT_EQ(e.where().line, expected_line) << e.what();
  }
  EXPECT_THROW(Renderer(dir / "nowhere"), Error);
}

// ---- The fast level and the options ----

RenderOptions fast(float resolution_scale = 1.0f) {
  RenderOptions o;
  o.quality = RenderQuality::Fast;
  o.resolution_scale = resolution_scale;
  return o;
}

int count_pixels(const Image& img, bool (*pred)(const std::array<int, 3>&)) {
  int n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) n += pred(rgb_at(img, x, y));
  return n;
}

// The shadow map is what fast leaves out first; the shapes are still lit (per vertex).
TEST(RendererGLTest, FastDrawsNoShadowButShadesTheBody) {
  SceneView s = empty_scene();
  s.show_floor = true;
  s.floor_z = -0.3;
  SceneView floor_only = s;
  ViewShape ball;
  ball.kind = ViewShape::Kind::Sphere;
  ball.size = Vec3(0.08, 0, 0);
  ball.color = Vec4f(0.9f, 0.1f, 0.1f, 1);
  s.shapes.push_back(ball);
  Camera cam = looking_at(Vec3(0, 0, -0.15), 1.4);
  cam.elevation = 0.7;
  const Image a = render_offscreen(floor_only, cam, kW, kH, fast());
  const Image b = render_offscreen(s, cam, kW, kH, fast());
  int shadowed = 0, lo = 999, hi = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const auto ca = rgb_at(a, x, y), cb = rgb_at(b, x, y);
      if (!reddish(cb) && brightness(cb) + 45 < brightness(ca)) ++shadowed;
      if (reddish(cb)) lo = std::min(lo, cb[0]), hi = std::max(hi, cb[0]);
    }
  EXPECT_EQ(shadowed, 0);
  EXPECT_GT(hi - lo, 60);
}

// What the caller covers (the GUI's opaque panels) is not drawn: the clear colour
// stays there, everything else is as without the rectangle. High draws everything.
TEST(RendererGLTest, FastDrawsNothingUnderCoveredRectangles) {
  const SceneView s = testing::mannequin_scene();
  const Camera cam = *camera_preset("three_quarter");
  const int w = 200, h = 150;
  const PixelRect rect{40, 30, 120, 100};
  for (float scale : {1.0f, 0.5f}) {
    const Image open = render_offscreen(s, cam, w, h, fast(scale));
    RenderOptions o = fast(scale);
    o.covered = std::span<const PixelRect>(&rect, 1);
    const Image covered = render_offscreen(s, cam, w, h, o);
    const auto inside = rgb_at(covered, 60, 60);
    for (int y = rect.y0; y < rect.y1; ++y)
      for (int x = rect.x0; x < rect.x1; ++x) ASSERT_EQ(rgb_at(covered, x, y), inside);
    // The mannequin is in the middle: the covered part is not all background.
    EXPECT_NE(rgb_at(open, 80, 70), inside);
    int outside_differs = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const bool in = x >= rect.x0 - 2 && x < rect.x1 + 2 && y >= rect.y0 - 2 && y < rect.y1 + 2;
        if (!in && rgb_at(open, x, y) != rgb_at(covered, x, y)) ++outside_differs;
      }
    EXPECT_EQ(outside_differs, 0) << "scale " << scale;
  }
  RenderOptions high;
  high.covered = std::span<const PixelRect>(&rect, 1);
  EXPECT_EQ(render_offscreen(s, cam, w, h, high).rgba, render_offscreen(s, cam, w, h).rgba);
}

// A lower internal resolution is the same picture, softer.
TEST(RendererGLTest, FastAtHalfResolutionIsTheSamePictureUpscaled) {
  const SceneView s = testing::mannequin_scene();
  const Camera cam = *camera_preset("three_quarter");
  const Image full = render_offscreen(s, cam, 320, 240, fast());
  const Image half = render_offscreen(s, cam, 320, 240, fast(0.5f));
  ASSERT_EQ(half.width, 320);
  const ImageDiff d = compare_images(full, half, ImageTolerance{255, 1.0, 24});
  EXPECT_LT(d.differing_share, 0.12) << "off by more than 24 levels";
  EXPECT_GT(d.differing_share, 0.0) << "no different at all: not drawn at half resolution";
}

TEST(RendererGLTest, TaxelScaleAndLineWidthAreOptionsOfBothLevels) {
  SceneView s = empty_scene();
  for (int i = 0; i < 5; ++i) {
    ViewTaxel t;
    t.position = Vec3f(0, -0.08f + 0.04f * i, 0);
    t.normal = -Vec3f::UnitX();
    t.color = testing::activation_color(1);
    t.radius = 0.003f;
    s.taxels.push_back(t);
  }
  ViewLine l;
  l.from = Vec3f(0, -0.15f, 0.06f);
  l.to = Vec3f(0, 0.15f, 0.06f);
  l.color = Vec4f(1, 0, 0, 1);
  s.lines = {l};
  Camera cam;
  cam.target = Vec3::Zero();
  cam.distance = 0.6;
  cam.azimuth = 0;
  cam.elevation = 0;
  for (RenderQuality q : {RenderQuality::High, RenderQuality::Fast}) {
    RenderOptions normal;
    normal.quality = q;
    RenderOptions big = normal;
    big.taxel_scale = 2.0f;
    big.line_width = 4.0f;
    const Image a = render_offscreen(s, cam, kW, kH, normal);
    const Image b = render_offscreen(s, cam, kW, kH, big);
    const double discs = count_pixels(b, greenish) / double(std::max(count_pixels(a, greenish), 1));
    const double lines = count_pixels(b, reddish) / double(std::max(count_pixels(a, reddish), 1));
    EXPECT_GT(discs, 2.8) << to_string(q);  // twice the radius: about four times the area
    EXPECT_LT(discs, 5.5) << to_string(q);
    EXPECT_GT(lines, 2.5) << to_string(q);  // four pixels wide instead of one
    EXPECT_LT(lines, 6.0) << to_string(q);
  }
}

TEST(RendererGLTest, TheProfileTimesEveryPass) {
  testing::headless_context();
  const SceneView s = testing::skin_patch_scene();
  const Camera cam = *camera_preset("left_arm");
  for (bool cpu : {false, true}) {
    PassTimes t;
    t.process_cpu = cpu;
    RenderOptions o;
    o.profile = &t;
    render_offscreen(s, cam, 160, 120, o);
    EXPECT_GT(t.total(), 0.0);
    EXPECT_EQ(t.process_cpu, cpu);  // kept: it is the caller's choice
    for (double v : {t.shadow, t.background, t.opaque, t.floor, t.taxels, t.lines, t.cones})
      EXPECT_GE(v, 0.0);
    EXPECT_EQ(t.upscale, 0.0);
    o = fast(0.5f);
    o.profile = &t;
    render_offscreen(s, cam, 160, 120, o);
    EXPECT_GT(t.upscale, 0.0);
    EXPECT_EQ(t.process_cpu, cpu);
  }
}

TEST(RendererGLTest, BadOptionsAreErrors) {
  testing::headless_context();
  Renderer& r = testing::shared_renderer();
  const SceneView s = empty_scene();
  for (auto bad : {+[](RenderOptions& o) { o.taxel_scale = 0; },
                   +[](RenderOptions& o) { o.taxel_scale = NAN; },
                   +[](RenderOptions& o) { o.line_width = 0.5f; },
                   +[](RenderOptions& o) { o.line_width = 100; },
                   +[](RenderOptions& o) { o.resolution_scale = 0.1f; },
                   +[](RenderOptions& o) { o.resolution_scale = INFINITY; }}) {
    RenderOptions o;
    bad(o);
    EXPECT_THROW(r.render(s, Camera{}, 16, 16, o), Error);
  }
}

INSTANTIATE_TEST_SUITE_P(Levels, RendererLevelsGLTest,
                         ::testing::Values(RenderQuality::High, RenderQuality::Fast),
                         [](const auto& param_info) {
                           return std::string(to_string(param_info.param));
                         });

}  // namespace
}  // namespace periskin
