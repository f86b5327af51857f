#include "app/ui/headless.h"

#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include "app/ui/frame.h"
#include "app/ui/imgui_setup.h"
#include "render/framebuffer.h"
#include "render/gl_context.h"
#include "render/renderer.h"

namespace periskin::app {

struct HeadlessRenderer::Impl {
  std::unique_ptr<GlContext> context;
  std::unique_ptr<Renderer> renderer;
  ImGuiContext* imgui = nullptr;
  bool ui = false;
};

HeadlessRenderer::HeadlessRenderer(bool ui) : impl_(std::make_unique<Impl>()) {
  impl_->ui = ui;
  impl_->context = create_headless_context();
  impl_->context->make_current();
  impl_->renderer = std::make_unique<Renderer>();
  if (ui) {
    impl_->imgui = create_imgui_context();
    ImGui_ImplOpenGL3_Init("#version 330 core");
  }
}

HeadlessRenderer::~HeadlessRenderer() {
  impl_->context->make_current();
  if (impl_->imgui) {
    ImGui::SetCurrentContext(impl_->imgui);
    ImGui_ImplOpenGL3_Shutdown();
    ImGui::DestroyContext(impl_->imgui);
  }
  impl_->renderer.reset();
}

std::string HeadlessRenderer::description() const { return impl_->context->description(); }

Image HeadlessRenderer::render(AppState& state, int width, int height) {
  impl_->context->make_current();
  Framebuffer fb(width, height);
  fb.bind();
  state.ui.headless = true;
  if (state.ui.renderer.empty()) state.ui.renderer = description();
  FrameSettings fs;
  fs.width = width;
  fs.height = height;
  fs.ui = impl_->ui;
  fs.interactive = false;
  if (impl_->ui) {
    ImGui::SetCurrentContext(impl_->imgui);
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
    io.DisplayFramebufferScale = ImVec2(1, 1);
    io.DeltaTime = 1.0f / 60.0f;
    // Auto-sized windows (help, tables) need a couple of frames to settle.
    for (int i = 0; i < 3; ++i) draw_frame(state, *impl_->renderer, fs);
  } else {
    draw_frame(state, *impl_->renderer, fs);
  }
  return fb.read();
}

}  // namespace periskin::app
