periskin_add_layer(sim
  SOURCES scene.cpp toml_reader.cpp view_builder.cpp world.cpp
  DEPS skin robot core
  PRIVATE_LIBS tomlplusplus::tomlplusplus)
