// The action in view: every shipped scene's camera shows the skin part the scene is
// about clear of the panels that scene opens (at 1280x720, the panels where a frame
// of the real layout puts them), and the orbit camera never enters the body, from
// any scene, preset or gesture.
#include <gtest/gtest.h>
#include <imgui_internal.h>  // the windows a frame drew, and where

#include <algorithm>
#include <filesystem>
#include <random>
#include <sstream>

#include "app/ui/panels.h"
#include "app_test_support.h"
#include "core/resources.h"
#include "render/camera_clamp.h"
#include "sim/view_builder.h"

namespace periskin::app {
namespace {

constexpr int kWidth = 1280, kHeight = 720;

std::vector<std::filesystem::path> shipped_scenes() {
  std::vector<std::filesystem::path> out;
  for (const auto& e : std::filesystem::directory_iterator(resource_dir("scenes")))
    if (e.path().extension() == ".toml") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<ViewShape> body_shapes(const SceneView& view) {
  std::vector<ViewShape> body;
  for (const ViewShape& s : view.shapes)
    if (s.pick_id >= 0 && s.pick_id < kObjectPickBase) body.push_back(s);
  return body;
}

// The part a scene is about: its first shower's, else its first selected taxel's; the
// whole skin when it names none (the default scene).
std::vector<SkinPartId> target_parts(const AppState& s) {
  if (!s.scene.showers.empty()) return {s.scene.showers.front().request.approach.part};
  if (!s.scene.skin.selected.empty()) return {s.scene.skin.selected.front().part};
  std::vector<SkinPartId> all;
  for (const SkinPart& p : s.world->skin().parts()) all.push_back(p.id);
  return all;
}

struct ScreenRect {
  double x0, y0, x1, y1;
  bool overlaps(const ScreenRect& o) const {
    return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1;
  }
};

std::string text(const ScreenRect& r) {
  std::ostringstream o;
  o << "[" << r.x0 << ", " << r.y0 << "] - [" << r.x1 << ", " << r.y1 << "]";
  return o.str();
}

// The screen rectangle of the target parts' bounding box (its eight corners projected).
ScreenRect projected_box(const AppState& s, const std::vector<SkinPartId>& parts) {
  Vec3 lo = Vec3::Constant(1e9), hi = Vec3::Constant(-1e9);
  for (const SkinPart& p : s.world->skin().parts()) {
    if (std::find(parts.begin(), parts.end(), p.id) == parts.end()) continue;
    for (const Taxel& t : p.taxels) {
      const Vec3 x = s.world->taxel_position(p, t);
      lo = lo.cwiseMin(x);
      hi = hi.cwiseMax(x);
    }
  }
  const Mat4 m = s.camera.projection(double(kWidth) / kHeight) * s.camera.view();
  ScreenRect r{1e9, 1e9, -1e9, -1e9};
  for (int k = 0; k < 8; ++k) {
    const Vec3 c((k & 1) ? hi.x() : lo.x(), (k & 2) ? hi.y() : lo.y(), (k & 4) ? hi.z() : lo.z());
    const Vec4 clip = m * c.homogeneous();
    EXPECT_GT(clip.w(), 0.0) << "a corner of the box is behind the camera";
    const double x = (clip.x() / clip.w() + 1) * 0.5 * kWidth;
    const double y = (1 - clip.y() / clip.w()) * 0.5 * kHeight;
    r = {std::min(r.x0, x), std::min(r.y0, y), std::max(r.x1, x), std::max(r.y1, y)};
  }
  return r;
}

TEST(SceneCameras, EveryShippedSceneShowsItsTargetPartClearOfItsPanels) {
  const auto scenes = shipped_scenes();
  ASSERT_GE(scenes.size(), 10u);
  for (const auto& file : scenes) {
    SCOPED_TRACE(file.filename().string());
    AppState s = AppState::load(file);
    testing::ImGuiFrames frames(ImVec2(kWidth, kHeight));
    for (int i = 0; i < 3; ++i) frames.frame([&] { draw_panels(s, 0.0); });
    s.keep_camera_clear(build_scene_view(*s.world, s.view), double(kWidth) / kHeight);
    const ScreenRect part = projected_box(s, target_parts(s));
    const float bar = status_bar_height();
    EXPECT_GE(part.x0, 0);
    EXPECT_GE(part.y0, 0);
    EXPECT_LE(part.x1, kWidth);
    EXPECT_LE(part.y1, kHeight - bar) << text(part);
    int panels = 0;
    for (const ImGuiWindow* w : ImGui::GetCurrentContext()->Windows) {
      if (!w->WasActive || (w->Flags & (ImGuiWindowFlags_ChildWindow | ImGuiWindowFlags_Tooltip)))
        continue;
      if (std::string(w->Name) == "##status") continue;  // its height is the bar's, checked above
      const ScreenRect panel{w->Pos.x, w->Pos.y, w->Pos.x + w->Size.x, w->Pos.y + w->Size.y};
      EXPECT_FALSE(part.overlaps(panel)) << "the target part " << text(part)
                                         << " is under the panel " << w->Name << " " << text(panel);
      // The menu bar is always there; the count is of the scene's panels.
      if (std::string(w->Name) != "##MainMenuBar") ++panels;
    }
    EXPECT_EQ(panels > 0, s.ui.panels_visible && !s.scene.view.panels.empty());
  }
}

// The eye is clear of the body and the near plane's corners are in the clear space.
void expect_clear(const Camera& c, const std::vector<ViewShape>& body, const std::string& what) {
  const double room = clearance(c.eye(), body);
  EXPECT_GE(room, kEyeClearance - 1e-9) << what << ": eye " << c.eye().transpose();
  EXPECT_LE(c.near_clip * near_corner_factor(c, double(kWidth) / kHeight), room) << what;
}

TEST(SceneCameras, TheOrbitCameraNeverEntersTheBody) {
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> drag(-400, 400), scroll(-15, 15);
  for (const auto& file : shipped_scenes()) {
    AppState s = AppState::load(file);
    const std::vector<ViewShape> body = body_shapes(build_scene_view(*s.world, s.view));
    const std::string scene = file.filename().string();
    s.camera = keep_clear(s.camera, body, double(kWidth) / kHeight);
    expect_clear(s.camera, body, scene);
    for (const std::string& preset : camera_preset_names()) {
      s.set_camera_preset(preset);
      Camera c = keep_clear(s.camera, body, double(kWidth) / kHeight);
      expect_clear(c, body, scene + ", " + preset);
      // Gestures from there: rotate, zoom in and out, each followed by the clamp (as
      // every frame does).
      for (int i = 0; i < 40; ++i) {
        c.rotate(drag(rng), drag(rng));
        c.zoom(scroll(rng));
        c = keep_clear(c, body, double(kWidth) / kHeight);
        expect_clear(c, body, scene + ", " + preset + " after gestures");
      }
    }
  }
}

TEST(SceneCameras, ClearanceAndTheClampOnSimpleShapes) {
  ViewShape ball;
  ball.kind = ViewShape::Kind::Sphere;
  ball.size = Vec3(0.1, 0, 0);
  ViewShape box;
  box.kind = ViewShape::Kind::Box;
  box.size = Vec3(0.2, 0.4, 0.6);
  box.pose.translation() = Vec3(1, 0, 0);
  ViewShape capsule;
  capsule.kind = ViewShape::Kind::Capsule;
  capsule.size = Vec3(0.05, 0, 0.3);
  capsule.pose.translation() = Vec3(0, 2, 0);
  const std::vector<ViewShape> shapes = {ball, box, capsule};
  EXPECT_NEAR(clearance(Vec3(0, 0, 0.3), shapes), 0.2, 1e-9);
  EXPECT_NEAR(clearance(Vec3(0, 0, 0), shapes), -0.1, 1e-9);  // inside: negative
  EXPECT_NEAR(clearance(Vec3(1, 0, 0.5), shapes), 0.2, 1e-9);
  EXPECT_NEAR(clearance(Vec3(0, 2, 0.35), shapes), 0.15, 1e-9);  // beyond the capsule's end
  EXPECT_TRUE(std::isinf(clearance(Vec3::Zero(), {})));
  // An eye inside the ball, looking at a target outside it: moved towards the target,
  // just clear of the ball; angles and target kept.
  Camera c;
  c.target = Vec3(0, 0, 0.4);
  c.azimuth = 0;
  c.elevation = -kPi / 2 + 0.01;  // from below, through the ball
  c.distance = 0.45;
  ASSERT_LT(clearance(c.eye(), shapes), 0);
  const Camera k = keep_clear(c, shapes, 16.0 / 9.0);
  EXPECT_GE(clearance(k.eye(), shapes), kEyeClearance);
  EXPECT_LT(clearance(k.eye(), shapes), kEyeClearance + 0.01);
  EXPECT_EQ(k.target, c.target);
  EXPECT_EQ(k.azimuth, c.azimuth);
  // A clear camera is left as it is.
  Camera far = c;
  far.elevation = 0.3;
  far.distance = 1.0;
  const Camera same = keep_clear(far, shapes, 16.0 / 9.0);
  EXPECT_EQ(same.distance, far.distance);
  EXPECT_EQ(same.near_clip, far.near_clip);
}

}  // namespace
}  // namespace periskin::app
