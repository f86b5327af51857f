#include "app/ui/headless.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>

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
  std::unique_ptr<Framebuffer> kept;  // draw()'s framebuffer
  int kept_samples = -1;

  FrameSettings settings(AppState& state, int width, int height) const {
    state.ui.headless = true;
    if (state.ui.renderer.empty()) {
      state.ui.renderer = context->description();
      state.ui.software_gl = is_software_gl(state.ui.renderer);
    }
    FrameSettings fs;
    fs.width = width;
    fs.height = height;
    fs.ui = ui;
    fs.interactive = false;
    if (ui) {
      ImGui::SetCurrentContext(imgui);
      ImGuiIO& io = ImGui::GetIO();
      io.DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
      io.DisplayFramebufferScale = ImVec2(1, 1);
      io.DeltaTime = 1.0f / 60.0f;
    }
    return fs;
  }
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
  impl_->kept.reset();
  impl_->renderer.reset();
}

std::string HeadlessRenderer::description() const {
  return impl_->context->description();
}

Image HeadlessRenderer::render(AppState& state, int width, int height) {
  impl_->context->make_current();
  Framebuffer fb(width, height, msaa_samples_for(state.render_options().quality));
  fb.bind();
  const FrameSettings fs = impl_->settings(state, width, height);
  // Auto-sized windows (help, tables) need a couple of frames to settle.
  const int frames = impl_->ui ? 3 : 1;
  for (int i = 0; i < frames; ++i) draw_frame(state, *impl_->renderer, fs);
  return fb.read();
}

void HeadlessRenderer::draw(AppState& state, int width, int height, FrameTimes* profile) {
  impl_->context->make_current();
  const int samples = msaa_samples_for(state.render_options().quality);
  if (!impl_->kept || impl_->kept->width() != width || impl_->kept->height() != height ||
      impl_->kept_samples != samples) {
    impl_->kept = std::make_unique<Framebuffer>(width, height, samples);
    impl_->kept_samples = samples;
  }
  impl_->kept->bind();
  FrameSettings fs = impl_->settings(state, width, height);
  fs.profile = profile;
  draw_frame(state, *impl_->renderer, fs);
  glFinish();
}

}  // namespace periskin::app
