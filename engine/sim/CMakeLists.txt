periskin_add_layer(sim
  SOURCES control_trace.cpp object_movers.cpp probes.cpp realtime.cpp scene.cpp scene_check.cpp skin_pps.cpp toml_reader.cpp view_builder.cpp
          world.cpp
  DEPS control physics perception pps skin robot core
  PRIVATE_LIBS tomlplusplus::tomlplusplus)
