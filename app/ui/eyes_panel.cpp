// The Eyes panel: what the robot's eyes see, live, with what the stereo pipeline made
// of it (the paper's Fig. 4, as `periskin run` writes it: app/cli/eye_figure.h), and
// the switch between the oracle and the eyes.
//
// [SECTION] Overlay     the figures' overlay shapes on ImDrawList
// [SECTION] Panel       mode switch, both images, legend, what the eyes make of them
//
// While the oracle perceives, nothing asks for eye images, yet a user who opens the
// panel expects to see through the robot's eyes: the panel has them rendered on
// demand at the oracle's rate (only while it is open) and marks the oracle's estimate
// in them, saying that the pipeline does not run.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include "app/cli/eye_figure.h"
#include "app/ui/eye_cameras.h"
#include "app/ui/panels.h"
#include "app/ui/user_actions.h"
#include "perception/oracle_perception.h"
#include "perception/stereo_perception.h"
#include "sim/tick.h"
#include "sim/view_ghosts.h"

namespace periskin::app {

// ---- [SECTION] Overlay -------------------------------------------------------------------------
namespace {
ImU32 im_colour(const plot::Color& c) {
  return IM_COL32(c.r, c.g, c.b, c.a);
}

// The shapes where the image's pixel (u, v) has its centre at origin + (u + 0.5, v + 0.5) * scale.
void draw_overlay(ImDrawList& dl, const std::vector<EyeOverlayShape>& shapes, ImVec2 origin,
                  float scale) {
  auto at = [&](const Vec2& p) {
    return ImVec2(origin.x + static_cast<float>(p.x() + 0.5) * scale,
                  origin.y + static_cast<float>(p.y() + 0.5) * scale);
  };
  for (const EyeOverlayShape& s : shapes) {
    const ImVec2 c = at(s.a);
    const ImU32 col = im_colour(s.colour);
    const auto width = static_cast<float>(s.width);
    switch (s.kind) {
      case EyeOverlayShape::Kind::Line:
        dl.AddLine(c, at(s.b), col, width);
        break;
      case EyeOverlayShape::Kind::Dot: {
        const float d = std::max(1.0f, 0.5f * scale) * static_cast<float>(std::max(s.radius, 0.5));
        dl.AddRectFilled(ImVec2(c.x - d, c.y - d), ImVec2(c.x + d, c.y + d), col);
        break;
      }
      case EyeOverlayShape::Kind::Circle:
        dl.AddCircle(c, static_cast<float>(s.radius) * scale, col, 40, width);
        break;
      case EyeOverlayShape::Kind::Cross: {
        const float r = std::max(static_cast<float>(s.radius) * scale, 5.0f);
        dl.AddLine(ImVec2(c.x - r, c.y - r), ImVec2(c.x + r, c.y + r), col, width);
        dl.AddLine(ImVec2(c.x - r, c.y + r), ImVec2(c.x + r, c.y - r), col, width);
        break;
      }
    }
  }
}

// The oracle's estimates through the believed cameras: where the robot would look for
// what it believes it sees.
std::vector<EyeOverlayShape> oracle_marks(const World& world, Eye eye) {
  const EyeImages cams = eye_images(world.model(), world.state(), world.time(), {}, {});
  const Iso3& pose = eye == Eye::Left ? cams.believed_left : cams.believed_right;
  const CameraIntrinsics& k = eye == Eye::Left ? cams.left_intrinsics : cams.right_intrinsics;
  std::vector<EyeOverlayShape> out;
  for (const TrackedObject& o : world.perceived_objects()) {
    EyeOverlay mark;
    mark.reprojected = k.project(pose.inverse() * o.position);
    for (const EyeOverlayShape& s : eye_overlay_shapes(mark)) out.push_back(s);
  }
  return out;
}

// ---- [SECTION] Panel ---------------------------------------------------------------------------
void legend_swatch(ImU32 colour, const char* text, bool ring = false) {
  ImDrawList& dl = *ImGui::GetWindowDrawList();
  const ImVec2 p = ImGui::GetCursorScreenPos();
  const float h = ImGui::GetTextLineHeight();
  if (ring)
    dl.AddCircle(ImVec2(p.x + h * 0.5f, p.y + h * 0.5f), h * 0.38f, colour, 20, 2.0f);
  else
    dl.AddRectFilled(ImVec2(p.x + 1, p.y + 2), ImVec2(p.x + h - 1, p.y + h - 2), colour);
  ImGui::Dummy(ImVec2(h, h));
  ImGui::SameLine(0, 4);
  ImGui::TextUnformatted(text);
}

// Puts the next legend entry on this line when it fits, else on the next.
void legend_next(const char* text) {
  const float w = ImGui::GetTextLineHeight() + 4 + ImGui::CalcTextSize(text).x;
  ImGui::SameLine(0, 14);
  if (ImGui::GetContentRegionAvail().x < w) ImGui::NewLine();
}

void mode_switch(AppState& state, double now) {
  World& world = *state.world;
  const auto mode = world.perception_mode();
  ImGui::AlignTextToFramePadding();
  ImGui::TextDisabled("perceived by");
  ImGui::SameLine();
  if (!mode) {
    ImGui::TextUnformatted(("the " + world.perception().name() + "'s own eyes").c_str());
    return;
  }
  if (ImGui::RadioButton("oracle", *mode == PerceptionMode::Oracle))
    set_perception_mode(state, PerceptionMode::Oracle, now);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("ground truth through its error model ([perception]); V switches");
  ImGui::SameLine();
  if (ImGui::RadioButton("stereo", *mode == PerceptionMode::Stereo))
    set_perception_mode(state, PerceptionMode::Stereo, now);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "the robot's own eyes: optical flow, colour tracker, triangulation with the\n"
        "believed eye poses, Kalman filter; V switches (the learned counts stay)");
}

// The estimate's distance to the true object it stands for, when there is one.
void estimate_error(const World& world) {
  const std::vector<ObjectState> truth = world.objects();
  for (const TrackedObject& o : world.perceived_objects())
    if (const auto t = true_object_for(world, truth, o)) {
      ImGui::SameLine();
      ImGui::TextDisabled("|");
      ImGui::SameLine();
      ImGui::Text("estimate %.1f cm from the true object",
                  100 * (o.position - t->pose.translation()).norm());
      return;
    }
}
}  // namespace

void draw_eyes_panel(AppState& state, double now) {
  if (!begin_panel(PanelId::Eyes, "Eyes", &state.ui.eyes_panel)) return;
  World& world = *state.world;
  mode_switch(state, now);
  auto* eyes = dynamic_cast<RenderedEyes*>(world.eye_image_source());
  const auto* stereo = dynamic_cast<const StereoPerception*>(&world.perception());
  const auto* oracle = dynamic_cast<const OraclePerception*>(&world.perception());
  if (!eyes) {
    ImGui::TextDisabled("no eye images: nothing renders them here");
    ImGui::End();
    return;
  }
  // The oracle asks for no pairs: render them for the panel, at its rate.
  if (oracle || eyes->serial() == 0) eyes->render_now(world, oracle ? oracle->params().rate : 30.0);
  EyeTextures& tex = eyes->textures();
  ImGui::SameLine();
  ImGui::TextDisabled("|");
  ImGui::SameLine();
  ImGui::Text("pair at %.3f s", eyes->stamp());

  // Both images side by side, as large as the panel allows (legend and notes below: three
  // lines of text), each named in its top-left corner.
  const float spacing = ImGui::GetStyle().ItemSpacing.x;
  const float below = 3 * ImGui::GetTextLineHeightWithSpacing() + ImGui::GetStyle().ItemSpacing.y;
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const float w = std::max(tex.width(), 1), h = std::max(tex.height(), 1);
  const float scale =
      std::clamp(std::min((avail.x - spacing) / (2 * w), (avail.y - below) / h), 0.25f, 3.0f);
  const ImVec2 size(w * scale, h * scale);
  ImDrawList& dl = *ImGui::GetWindowDrawList();
  const Eye sides[2] = {Eye::Left, Eye::Right};
  const char* names[2] = {"left eye", "right eye"};
  for (int i = 0; i < 2; ++i) {
    if (i) ImGui::SameLine();
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    const unsigned name = i == 0 ? tex.left() : tex.right();
    ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(name)), size);
    dl.PushClipRect(origin, ImVec2(origin.x + size.x, origin.y + size.y), true);
    if (stereo && !eyes->on_demand())
      draw_overlay(dl, eye_overlay_shapes(stereo->pipeline().overlay(sides[i])), origin, scale);
    else if (oracle)
      draw_overlay(dl, oracle_marks(world, sides[i]), origin, scale);
    // The name on a dark band, readable over any image.
    const ImVec2 text = ImGui::CalcTextSize(names[i]);
    dl.AddRectFilled(origin, ImVec2(origin.x + text.x + 10, origin.y + text.y + 4),
                     IM_COL32(20, 22, 28, 170));
    dl.AddText(ImVec2(origin.x + 5, origin.y + 2), IM_COL32(235, 235, 235, 255), names[i]);
    dl.PopClipRect();
  }

  if (stereo) {
    legend_swatch(im_colour(eye_flow_colour(false)), "flow of the eyes' own motion");
    legend_next("independent motion");
    legend_swatch(im_colour(eye_flow_colour(true)), "independent motion");
    legend_next("particles");
    legend_swatch(im_colour(eye_particle_colour()), "particles");
    legend_next("tracked blob");
    legend_swatch(im_colour(eye_blob_colour()), "tracked blob", true);
    legend_next("estimate reprojected");
    legend_swatch(im_colour(eye_reprojection_colour()), "estimate reprojected");
    const StereoCounters& k = stereo->pipeline().counters();
    ImGui::TextUnformatted(stereo->objects().empty() ? "no track" : "tracking");
    estimate_error(world);
    ImGui::SameLine();
    ImGui::TextDisabled("| %llu measured, %llu rejected, %llu track%s",
                        static_cast<unsigned long long>(k.measurements),
                        static_cast<unsigned long long>(k.rejected()),
                        static_cast<unsigned long long>(k.tracks_started),
                        k.tracks_started == 1 ? "" : "s");
  } else if (oracle) {
    legend_swatch(im_colour(eye_reprojection_colour()), "the oracle's estimate, reprojected");
    estimate_error(world);
    ImGui::PushTextWrapPos(0);
    ImGui::TextDisabled(
        "The oracle perceives: these images are rendered for this panel only, the stereo "
        "pipeline does not run. Switch to stereo (V) to perceive through them.");
    ImGui::PopTextWrapPos();
  }
  ImGui::End();
}

}  // namespace periskin::app
