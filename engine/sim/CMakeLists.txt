periskin_add_layer(sim
  SOURCES control_trace.cpp lesson.cpp lesson_check.cpp object_movers.cpp probes.cpp realtime.cpp scene.cpp skin_pps.cpp toml_reader.cpp view_builder.cpp
          world.cpp
  DEPS control physics perception pps skin robot core
  PRIVATE_LIBS tomlplusplus::tomlplusplus)
