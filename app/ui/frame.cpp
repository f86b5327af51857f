#include "app/ui/frame.h"

#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <cfloat>

#include "app/ui/imgui_setup.h"
#include "app/ui/panels.h"
#include "sim/view_builder.h"

namespace periskin::app {

namespace {
// The cones drawn are the receptive fields the peripersonal space uses.
void sync_receptive_field(AppState& state) {
  const ReceptiveFieldParams& rf = state.world->pps().params().rf;
  state.view.receptive_field.half_angle = rf.half_angle;
  state.view.receptive_field.extent = rf.extent;
  state.view.receptive_field.apex_offset = rf.apex_offset;
}

// The inspected taxel's cone stands out from the other selected taxels' cones.
void highlight_inspected_cone(const AppState& state, SceneView& view) {
  const auto ref = state.inspected();
  if (!ref || view.cones.empty()) return;
  const SkinPart* part = state.world->skin().find(ref->part);
  const Taxel* taxel = state.world->find_taxel(*ref);
  if (!part || !taxel) return;
  const Vec3 pos = state.world->taxel_position(*part, *taxel);
  const Vec3 nrm = state.world->taxel_normal(*part, *taxel);
  const Vec3f apex = (pos - nrm * state.view.receptive_field.apex_offset).cast<float>();
  for (ViewCone& c : view.cones) {
    if ((c.apex - apex).norm() < 1e-4f) {
      c.color = Vec4f(0.45f, 0.95f, 0.35f, 0.30f);
    } else if (view.cones.size() > 1) {
      c.color.w() *= 0.6f;
    }
  }
}
}  // namespace

InteractionResult draw_frame(AppState& state, Renderer& renderer, const FrameSettings& settings) {
  InteractionResult result;
  if (settings.ui) {
    ImGui_ImplOpenGL3_NewFrame();
    if (settings.ignore_mouse) {
      ImGuiIO& io = ImGui::GetIO();
      io.MousePos = ImVec2(-FLT_MAX, -FLT_MAX);
      for (bool& down : io.MouseDown) down = false;
      io.MouseWheel = io.MouseWheelH = 0;
    }
    apply_ui_mode(state.ui.projector);
    ImGui::NewFrame();
    if (settings.interactive)
      result = handle_interaction(state, settings.width, settings.height, settings.now);
    draw_panels(state, settings.now);
    if (state.quit_request) result.quit = true;
    ImGui::Render();
  }
  sync_receptive_field(state);
  ViewOptions options = state.view;
  if (state.ui.projector) {  // larger taxels and the colour-blind safe palette
    options.taxel_radius *= kProjectorTaxelScale;
    options.high_contrast = true;
  }
  SceneView view = build_scene_view(*state.world, options);
  highlight_inspected_cone(state, view);
  renderer.render(view, state.camera, settings.width, settings.height);
  if (settings.after_scene) settings.after_scene();
  if (settings.ui) ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  return result;
}

}  // namespace periskin::app
