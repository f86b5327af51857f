periskin_add_test(perception_test
  SOURCES oracle_perception_test.cpp
  LIBS periskin_perception)
