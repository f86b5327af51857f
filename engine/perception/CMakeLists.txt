# What the robot believes it sees. The oracle needs nothing but core; the OpenCV
# stereo pipeline (rendered eye images) will join this layer.
periskin_add_layer(perception
  SOURCES oracle_perception.cpp
  DEPS core)
