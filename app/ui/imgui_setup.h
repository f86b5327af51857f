// One Dear ImGui set-up for the window and for headless renders, so that a
// headless --ui screenshot shows the panels exactly as the window does:
// same fonts, same style, same layout, no imgui.ini.
#pragma once

struct ImGuiContext;

namespace periskin::app {

// Creates and configures the ImGui context (fonts, style); returns it current.
ImGuiContext* create_imgui_context();
// True when the DejaVu font was found (otherwise ImGui's built-in font is used).
bool using_dejavu_font();
// Panels with opaque backgrounds (the fast quality level draws no 3D under them) or
// the style's slightly translucent ones; for the current context, every frame.
void set_opaque_panels(bool opaque);

}  // namespace periskin::app
