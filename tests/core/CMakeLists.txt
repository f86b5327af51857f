periskin_add_test(core_test
  SOURCES camera_intrinsics_test.cpp error_test.cpp file_io_test.cpp file_stream_test.cpp image_test.cpp
          json_test.cpp line_record_test.cpp object_surface_test.cpp resources_test.cpp rng_test.cpp
          text_scanner_test.cpp validation_test.cpp
  LIBS periskin_core)
