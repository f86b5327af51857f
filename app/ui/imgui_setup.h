// One Dear ImGui set-up for the window and for headless renders, so that a
// headless --ui screenshot shows the panels exactly as the window does:
// same fonts, same style, same layout, no imgui.ini.
#pragma once

struct ImGuiContext;

namespace periskin::app {

// Creates and configures the ImGui context (fonts, style); returns it current.
ImGuiContext* create_imgui_context();
// Projector mode's UI scale (1.75 to 2 times, the range): the font, the
// padding and spacing, the panel columns and the lines.
inline constexpr float kProjectorScale = 1.875f;
// Taxels are drawn this much larger in projector mode.
inline constexpr float kProjectorTaxelScale = 1.6f;
// The font's size in pixels in the normal and the projector mode.
inline constexpr float kUiFontSize = 15.0f;
inline constexpr float kProjectorFontSize = kUiFontSize * kProjectorScale;  // 28 px
// Before ImGui::NewFrame: the font and the style of the mode (cheap when unchanged).
void apply_ui_mode(bool projector);
// True when the DejaVu font was found (otherwise ImGui's built-in font is used).
bool using_dejavu_font();
// Panels with opaque backgrounds (the fast quality level draws no 3D under them) or
// the style's slightly translucent ones; for the current context, every frame.
void set_opaque_panels(bool opaque);

}  // namespace periskin::app
