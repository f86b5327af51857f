#include "app/ui/imgui_setup.h"

#include <imgui.h>

#include <filesystem>

namespace periskin::app {

namespace {
bool g_dejavu = false;
// Debian's fonts-dejavu-core (installed by scripts/install-deps).
constexpr const char* kFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
constexpr float kWindowBgAlpha = 0.90f, kTitleBgAlpha = 0.95f, kTitleBgActiveAlpha = 0.98f;
float g_title_collapsed_alpha = 0.5f;  // ImGui's dark style's, read at set-up
ImGuiStyle g_base_style;

// Projector mode's colours: opaque panels and brighter text and frames, for a room
// with the lights on.
void high_contrast(ImGuiStyle& s) {
  ImVec4* c = s.Colors;
  c[ImGuiCol_WindowBg] = ImVec4(0.02f, 0.02f, 0.03f, 0.97f);
  c[ImGuiCol_Text] = ImVec4(1.0f, 1.0f, 1.0f, 1.0f);
  c[ImGuiCol_TextDisabled] = ImVec4(0.78f, 0.78f, 0.78f, 1.0f);
  c[ImGuiCol_FrameBg] = ImVec4(0.22f, 0.24f, 0.30f, 1.0f);
  c[ImGuiCol_Border] = ImVec4(0.85f, 0.85f, 0.85f, 0.60f);
  s.WindowBorderSize = 2.0f;
  s.FrameBorderSize = 1.0f;
}
}  // namespace

void apply_ui_mode(bool projector) {
  ImGuiIO& io = ImGui::GetIO();
  ImFont* want = io.Fonts->Fonts.Size > 1 && projector ? io.Fonts->Fonts[1] : io.Fonts->Fonts[0];
  if (io.FontDefault == want) return;
  io.FontDefault = want;
  ImGuiStyle& s = ImGui::GetStyle();
  s = g_base_style;
  if (projector) {
    s.ScaleAllSizes(kProjectorScale);
    high_contrast(s);
  }
}

bool using_dejavu_font() {
  return g_dejavu;
}

ImGuiContext* create_imgui_context() {
  IMGUI_CHECKVERSION();
  ImGuiContext* ctx = ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // the layout is the app's, identical in window and headless runs
  io.LogFilename = nullptr;

  std::error_code ec;
  g_dejavu = std::filesystem::exists(kFontPath, ec);
  if (g_dejavu) {
    ImFontConfig cfg;
    cfg.OversampleH = 2;
    cfg.OversampleV = 1;
    io.Fonts->AddFontFromFileTTF(kFontPath, kUiFontSize, &cfg);
    io.Fonts->AddFontFromFileTTF(kFontPath, kProjectorFontSize, &cfg);
  } else {
    io.Fonts->AddFontDefault();
    ImFontConfig big;
    big.SizePixels = kProjectorFontSize;
    io.Fonts->AddFontDefault(&big);
  }
  io.FontDefault = io.Fonts->Fonts[0];

  ImGui::StyleColorsDark();
  ImGuiStyle& s = ImGui::GetStyle();
  s.WindowRounding = 6.0f;
  s.FrameRounding = 4.0f;
  s.GrabRounding = 4.0f;
  s.ScrollbarRounding = 6.0f;
  s.WindowPadding = ImVec2(10, 8);
  s.FramePadding = ImVec2(6, 3);
  s.ItemSpacing = ImVec2(8, 5);
  s.WindowBorderSize = 0.0f;
  ImVec4* c = s.Colors;
  g_title_collapsed_alpha = c[ImGuiCol_TitleBgCollapsed].w;
  c[ImGuiCol_WindowBg] = ImVec4(0.10f, 0.11f, 0.13f, kWindowBgAlpha);
  c[ImGuiCol_TitleBg] = ImVec4(0.13f, 0.15f, 0.19f, kTitleBgAlpha);
  c[ImGuiCol_TitleBgActive] = ImVec4(0.16f, 0.24f, 0.34f, kTitleBgActiveAlpha);
  c[ImGuiCol_Header] = ImVec4(0.20f, 0.32f, 0.45f, 0.70f);
  c[ImGuiCol_HeaderHovered] = ImVec4(0.26f, 0.42f, 0.58f, 0.85f);
  c[ImGuiCol_FrameBg] = ImVec4(0.18f, 0.20f, 0.24f, 0.90f);
  c[ImGuiCol_SliderGrab] = ImVec4(0.40f, 0.65f, 0.90f, 1.00f);
  c[ImGuiCol_CheckMark] = ImVec4(0.45f, 0.85f, 0.50f, 1.00f);
  g_base_style = s;
  return ctx;
}

void set_opaque_panels(bool opaque) {
  ImVec4* c = ImGui::GetStyle().Colors;
  c[ImGuiCol_WindowBg].w = opaque ? 1.0f : kWindowBgAlpha;
  c[ImGuiCol_TitleBg].w = opaque ? 1.0f : kTitleBgAlpha;
  c[ImGuiCol_TitleBgActive].w = opaque ? 1.0f : kTitleBgActiveAlpha;
  c[ImGuiCol_TitleBgCollapsed].w = opaque ? 1.0f : g_title_collapsed_alpha;
}

}  // namespace periskin::app
