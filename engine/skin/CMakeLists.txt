periskin_add_layer(skin
  SOURCES skin_model.cpp triangle_module.cpp procedural_skin.cpp position_file.cpp
  DEPS robot core)
