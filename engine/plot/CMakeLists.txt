# engine/plot: one plot description (panel.h) and a small deterministic CPU plotter
# that draws it into paper-style PNG figures (anti-aliased lines, stb_truetype text).
# No GL; the GUI draws the same description with ImGui (app/ui/plot_widget.h).
periskin_add_layer(plot
  SOURCES axis_ticks.cpp font.cpp canvas.cpp panel.cpp figure.cpp
  DEPS core
  PRIVATE_LIBS PkgConfig::STB)
