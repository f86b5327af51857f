# Perception tests.
#   perception_test      no GL: the oracle, the eye calibration reader (and its fuzz test), each stage of
#                        the stereo pipeline on synthetic images, the pipeline's contract
#   perception_gl_test   label "gl" (suites end in GLTest): the whole pipeline on eye images
#                        rendered from the robot's true eye poses
# The internal stages' headers include OpenCV, which only perception and its tests see.
periskin_add_test(perception_test
  SOURCES colour_tracker_test.cpp eye_calibration_test.cpp independent_motion_test.cpp
          object_filter_test.cpp oracle_perception_test.cpp stereo_pipeline_test.cpp
          stereo_triangulation_test.cpp
  LIBS periskin_perception opencv_core opencv_imgproc)
target_include_directories(perception_test SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})

# The rig (robot, spheres, eye cameras) shared by the GL tests and tests/bench/perception_bench.
add_library(periskin_eye_rig STATIC eye_rig.cpp ${PROJECT_SOURCE_DIR}/tests/render/gl_fixture.cpp)
target_include_directories(periskin_eye_rig PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                                                   ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(periskin_eye_rig PUBLIC periskin_perception periskin_render periskin_control
                                              periskin_robot PRIVATE periskin_warnings)

periskin_add_test(perception_gl_test
  SOURCES stereo_pipeline_gl_test.cpp
  LIBS periskin_eye_rig
  LABELS gl)
