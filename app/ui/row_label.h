// The panels' rows: a label in the left column, the widget after it on the same line.
// Each panel picks its column width and whether the widget fills the rest of the row.
#pragma once

namespace periskin::app {

struct RowLabelStyle {
  float column = 100.0f;  // x of the widget, from the window's left edge (pixels)
  bool dimmed = true;     // the label in the disabled-text colour
  bool fill = true;       // the next widget takes the rest of the row
};

// Draws `text` aligned with a framed widget and moves to `style.column` on the same line.
void row_label(const char* text, const RowLabelStyle& style);

}  // namespace periskin::app
