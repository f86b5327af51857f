# The architecture's dependency directions, checked on the source tree (no build of
# the layers needed: the test reads the files).
periskin_add_test(layering_test
  SOURCES include_rules_test.cpp
  LIBS periskin_core)
