periskin_add_test(skin_test
  SOURCES skin_model_test.cpp triangle_module_test.cpp procedural_skin_test.cpp
          position_file_test.cpp
  LIBS periskin_skin)
