#include "app/ui/frame.h"

#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <cfloat>

#include "app/ui/panels.h"
#include "sim/view_builder.h"

namespace periskin::app {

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
    if (settings.interactive) result = handle_interaction(state, settings.width, settings.height, settings.now);
    draw_panels(state, settings.now);
    ImGui::Render();
  }
  const SceneView view = build_scene_view(*state.world, state.view);
  renderer.render(view, state.camera, settings.width, settings.height);
  if (settings.ui) ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  return result;
}

}  // namespace periskin::app
