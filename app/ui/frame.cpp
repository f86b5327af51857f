#include "app/ui/frame.h"

#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <cfloat>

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
    ImGui::NewFrame();
    if (settings.interactive)
      result = handle_interaction(state, settings.width, settings.height, settings.now);
    draw_panels(state, settings.now);
    ImGui::Render();
  }
  sync_receptive_field(state);
  SceneView view = build_scene_view(*state.world, state.view);
  highlight_inspected_cone(state, view);
  renderer.render(view, state.camera, settings.width, settings.height);
  if (settings.ui) ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  return result;
}

}  // namespace periskin::app
