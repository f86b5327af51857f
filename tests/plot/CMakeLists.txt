periskin_add_test(plot_test
  SOURCES axis_ticks_test.cpp font_test.cpp canvas_test.cpp figure_test.cpp
  LIBS periskin_plot)
