#include "app/ui/frame.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>
#include <imgui_internal.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <vector>

#include "app/ui/imgui_setup.h"
#include "app/ui/panels.h"
#include "sim/view_builder.h"

namespace periskin::app {

namespace {
// The cones drawn are the receptive fields the peripersonal space uses.
void sync_receptive_field(AppState& state) {
  state.view.receptive_field.params = state.world->pps().params();
}

// The inspected taxel's cones stand out from the other selected taxels' cones.
void highlight_inspected_cone(const AppState& state, SceneView& view) {
  const auto ref = state.inspected();
  if (!ref || view.cones.empty()) return;
  const SkinPart* part = state.world->skin().find(ref->part);
  const Taxel* taxel = state.world->find_taxel(*ref);
  if (!part || !taxel) return;
  const Vec3 pos = state.world->taxel_position(*part, *taxel);
  const Vec3 nrm = state.world->taxel_normal(*part, *taxel);
  const std::vector<ViewCone> mine =
      receptive_field_cones(ReceptiveField(state.view.receptive_field.params), pos, nrm);
  const bool others = view.cones.size() > mine.size();
  for (ViewCone& c : view.cones) {
    const bool inspected = std::any_of(mine.begin(), mine.end(), [&](const ViewCone& m) {
      return (c.apex - m.apex).norm() < 1e-4f && (c.axis - m.axis).norm() < 1e-4f;
    });
    if (inspected) {
      c.color = Vec4f(0.45f, 0.95f, 0.35f, 0.30f);
    } else if (others) {
      c.color.w() *= 0.6f;
    }
  }
}
// The panels of this frame, less their rounded corners: opaque at the fast level, so
// the 3D view is not drawn under them (render_options.h: covered).
std::vector<PixelRect> opaque_panel_rects() {
  std::vector<PixelRect> out;
  const ImGuiContext& g = *ImGui::GetCurrentContext();
  const float inset = std::ceil(g.Style.WindowRounding);
  constexpr ImGuiWindowFlags kNotPanels =
      ImGuiWindowFlags_ChildWindow | ImGuiWindowFlags_Tooltip | ImGuiWindowFlags_Popup;
  for (const ImGuiWindow* w : g.Windows) {
    if (!w->Active || w->Hidden || (w->Flags & kNotPanels)) continue;
    const ImRect r = w->Rect();
    out.push_back({static_cast<int>(std::ceil(r.Min.x + inset)),
                   static_cast<int>(std::ceil(r.Min.y + inset)),
                   static_cast<int>(std::floor(r.Max.x - inset)),
                   static_cast<int>(std::floor(r.Max.y - inset))});
  }
  return out;
}
}  // namespace

InteractionResult draw_frame(AppState& state, Renderer& renderer, const FrameSettings& settings) {
  InteractionResult result;
  const double ui_start = settings.profile ? settings.profile->scene.clock_now() : 0.0;
  RenderOptions options = state.render_options();
  const bool fast = options.quality == RenderQuality::Fast;
  std::vector<PixelRect> covered;
  if (settings.ui) {
    apply_ui_mode(state.ui.projector);  // first: it resets the style when the mode changes
    set_opaque_panels(fast);
    ImGui_ImplOpenGL3_NewFrame();
    if (settings.ignore_mouse) {
      ImGuiIO& io = ImGui::GetIO();
      io.MousePos = ImVec2(-FLT_MAX, -FLT_MAX);
      for (bool& down : io.MouseDown) down = false;
      io.MouseWheel = io.MouseWheelH = 0;
    }
    ImGui::NewFrame();
    if (settings.interactive)
      result = handle_interaction(state, settings.width, settings.height, settings.now);
    draw_panels(state, settings.now);
    if (state.quit_request) result.quit = true;
    ImGui::Render();
    if (fast) covered = opaque_panel_rects();
  }
  options.covered = covered;
  sync_receptive_field(state);
  ViewOptions view_options = state.view;
  if (state.ui.projector) {  // larger taxels and the colour-blind safe palette
    view_options.taxel_radius *= kProjectorTaxelScale;
    view_options.high_contrast = true;
  }
  SceneView view = build_scene_view(*state.world, view_options);
  highlight_inspected_cone(state, view);
  state.keep_camera_clear(view, double(settings.width) / std::max(settings.height, 1));
  if (settings.profile) {
    settings.profile->ui_logic = settings.profile->scene.clock_now() - ui_start;
    options.profile = &settings.profile->scene;
  }
  renderer.render(view, state.camera, settings.width, settings.height, options);
  if (settings.after_scene) settings.after_scene();
  if (settings.ui) {
    const double draw_start = settings.profile ? settings.profile->scene.clock_now() : 0.0;
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    if (settings.profile) {
      glFinish();
      settings.profile->ui_draw = settings.profile->scene.clock_now() - draw_start;
    }
  }
  return result;
}

}  // namespace periskin::app
