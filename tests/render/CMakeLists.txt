# Renderer tests.
#   render_test          no GL: camera math, meshes, draw order, picking, image comparison, shader
#                        text, render options
#   render_gl_test       label "gl" (suites end in GLTest): EGL context, framebuffer, shaders,
#                        renderer, screenshots against screenshots/render/, Dear ImGui on top
#   render_window_test   label "gl;window": the GLFW window, run under xvfb-run when it exists

# The golden-image check, reusable by every screenshot test (see screenshot_check.h).
add_library(periskin_screenshot_check STATIC screenshot_check.cpp)
target_include_directories(periskin_screenshot_check PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(periskin_screenshot_check PUBLIC periskin_render periskin_core GTest::gtest
                                                PRIVATE periskin_warnings)

periskin_add_test(render_test
  SOURCES camera_test.cpp draw_order_test.cpp eye_camera_math_test.cpp image_test.cpp mesh_test.cpp picking_test.cpp
          render_options_test.cpp shader_source_test.cpp
  LIBS periskin_render)

periskin_add_test(render_gl_test
  SOURCES gl_context_test.cpp gl_test.cpp framebuffer_test.cpp shader_program_test.cpp
          renderer_test.cpp renderer_screenshot_test.cpp imgui_overlay_test.cpp gl_fixture.cpp
          eye_camera_test.cpp
  LIBS periskin_render periskin_screenshot_check periskin_render_test_scenes PkgConfig::IMGUI
  LABELS gl)

# The window needs a display: never part of the headless runs unless Xvfb is there.
add_executable(render_window_test window_test.cpp)
target_link_libraries(render_window_test PRIVATE periskin_render periskin_test_support GTest::gtest_main
                                                 periskin_warnings)
if(XVFB_RUN)
  add_test(NAME WindowGLTest COMMAND ${XVFB_RUN} -n ${PERISKIN_XVFB_SERVER_NUM} -a -s "${PERISKIN_XVFB_SERVER_ARGS}" $<TARGET_FILE:render_window_test>)
  # One Xvfb at a time: two `xvfb-run -a` starting together may pick the same display.
  set_tests_properties(WindowGLTest PROPERTIES LABELS "gl;window" TIMEOUT 120 RESOURCE_LOCK xvfb)
endif()
# Without any display the window must refuse cleanly (an Error, no crash).
add_test(NAME WindowGLTest.NoDisplayIsAnError
         COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY --unset=WAYLAND_DISPLAY
                 $<TARGET_FILE:render_window_test> --gtest_filter=*NoDisplay*)
set_tests_properties(WindowGLTest.NoDisplayIsAnError PROPERTIES LABELS "window")

# Hand-built scenes shared by the GL tests and tests/bench/render_bench.
add_library(periskin_render_test_scenes STATIC test_scenes.cpp)
target_include_directories(periskin_render_test_scenes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(periskin_render_test_scenes PUBLIC periskin_core PRIVATE periskin_warnings)
target_include_directories(periskin_render_test_scenes PUBLIC ${PROJECT_SOURCE_DIR}/engine)
