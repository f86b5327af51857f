# engine/plot: a small deterministic CPU plotter for paper-style PNG figures
# (anti-aliased lines, stb_truetype text). No GL; axis arithmetic is pure and
# reusable by the GUI's plot widget.
periskin_add_layer(plot
  SOURCES axis_ticks.cpp font.cpp canvas.cpp figure.cpp
  DEPS core
  PRIVATE_LIBS PkgConfig::STB)
