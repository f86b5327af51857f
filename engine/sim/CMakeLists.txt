periskin_add_layer(sim
  SOURCES object_movers.cpp probes.cpp realtime.cpp scene.cpp skin_pps.cpp toml_reader.cpp view_builder.cpp
          world.cpp
  DEPS physics perception pps skin robot core
  PRIVATE_LIBS tomlplusplus::tomlplusplus)
