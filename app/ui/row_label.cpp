#include "app/ui/row_label.h"

#include <imgui.h>

namespace periskin::app {

void row_label(const char* text, const RowLabelStyle& style) {
  ImGui::AlignTextToFramePadding();
  if (style.dimmed)
    ImGui::TextDisabled("%s", text);
  else
    ImGui::TextUnformatted(text);
  ImGui::SameLine(style.column);
  if (style.fill) ImGui::SetNextItemWidth(-1);
}

}  // namespace periskin::app
