periskin_add_layer(core
  SOURCES error.cpp file_io.cpp resources.cpp rng.cpp text_scanner.cpp
  PUBLIC_LIBS Eigen3::Eigen)
target_compile_definitions(periskin_core PRIVATE PERISKIN_SOURCE_DIR="${PERISKIN_SOURCE_DIR}")
