periskin_add_layer(core
  SOURCES camera_intrinsics.cpp error.cpp file_io.cpp image.cpp json.cpp line_record.cpp object_surface.cpp
          resources.cpp rng.cpp text_scanner.cpp validation.cpp
  PUBLIC_LIBS Eigen3::Eigen
  PRIVATE_LIBS PkgConfig::STB)
target_compile_definitions(periskin_core PRIVATE PERISKIN_SOURCE_DIR="${PERISKIN_SOURCE_DIR}")
