# Whole-app tests.
#   app_test             no GL: the command line (exit codes, error messages) of the periskin binary
#   app_screenshot_test  labels "gl;screenshot": headless renders of shipped scenes, with and without
#                        the UI, against goldens in screenshots/ (scripts/refresh-goldens rewrites them)
#   WindowMatchesHeadless labels "gl;window": the real GLFW window under Xvfb shows what
#                        `periskin render --ui` shows; quick key taps (xdotool) take effect once
#   WindowRecordingXdotool labels "gl;window": F12 video, --record then --replay, the layout on
#                        close, typed by xdotool in the real window under Xvfb
#   WindowEyesXdotool    labels "gl;window": the Eyes panel's keys (Ctrl+E, V: oracle and stereo
#                        live) typed by xdotool in the real window under Xvfb; its screenshots,
#                        layout on close and recorded session (replayed) say what happened
#   WindowLoopGLTest     labels "gl;window": the window loop in a real window under Xvfb (keys
#                        through GLFW's callbacks, rest while nothing changes)
periskin_add_test(app_test
  SOURCES cli_test.cpp
  LIBS periskin_app)
target_compile_definitions(app_test PRIVATE PERISKIN_BIN="$<TARGET_FILE:periskin>")
add_dependencies(app_test periskin)

periskin_add_test(app_screenshot_test
  SOURCES screenshot_test.cpp
  LIBS periskin_app periskin_screenshot_check
  LABELS "gl;screenshot")

if(XVFB_RUN)
  add_executable(app_window_test window_test.cpp)
  target_link_libraries(app_window_test PRIVATE periskin_app periskin_screenshot_check periskin_test_support
                                                GTest::gtest_main periskin_warnings)
  target_compile_definitions(app_window_test PRIVATE PERISKIN_BIN="$<TARGET_FILE:periskin>"
                                                     XVFB_RUN="${PERISKIN_XVFB_RUN}")
  add_dependencies(app_window_test periskin)
  find_program(XDOTOOL xdotool)
  if(XDOTOOL)
    target_compile_definitions(app_window_test PRIVATE XDOTOOL="${XDOTOOL}")
  endif()
  add_test(NAME WindowMatchesHeadless COMMAND app_window_test)
  # One Xvfb at a time: two `xvfb-run -a` starting together may pick the same display.
  set_tests_properties(WindowMatchesHeadless PROPERTIES LABELS "gl;window" TIMEOUT 180
                       WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} RESOURCE_LOCK xvfb)

  # A test of the real window typed by xdotool (xvfb_script.h): its own executable, one CTest
  # test, one Xvfb at a time.
  function(periskin_add_xdotool_test name test_name source)
    add_executable(${name} ${source})
    target_link_libraries(${name} PRIVATE periskin_app periskin_test_support GTest::gtest_main
                          periskin_warnings ${ARGN})
    target_compile_definitions(${name} PRIVATE PERISKIN_BIN="$<TARGET_FILE:periskin>"
                               XVFB_RUN="${PERISKIN_XVFB_RUN}" XDOTOOL="${XDOTOOL}")
    add_dependencies(${name} periskin)
    add_test(NAME ${test_name} COMMAND ${name})
    set_tests_properties(${test_name} PROPERTIES LABELS "gl;window" TIMEOUT 300
                         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} RESOURCE_LOCK xvfb)
  endfunction()

  if(XDOTOOL)
    # Recording in the real window: F12 video, --record then run --replay, the window layout
    # written on close.
    periskin_add_xdotool_test(app_window_record_test WindowRecordingXdotool window_record_test.cpp
                              opencv_videoio opencv_core)
    target_include_directories(app_window_record_test SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
    # The Eyes panel's keys: Ctrl+E, V (oracle and stereo live), screenshots read back, the
    # layout on close, the session and its replay.
    periskin_add_xdotool_test(app_window_eyes_test WindowEyesXdotool window_eyes_test.cpp)
  endif()

  # The window loop in a real window: keys through GLFW's callbacks, rest while idle.
  add_executable(app_window_loop_test window_loop_test.cpp)
  target_link_libraries(app_window_loop_test PRIVATE periskin_app GTest::gtest_main periskin_warnings)
  add_test(NAME WindowLoopGLTest COMMAND ${XVFB_RUN} -n ${PERISKIN_XVFB_SERVER_NUM} -a -s "${PERISKIN_XVFB_SERVER_ARGS}" $<TARGET_FILE:app_window_loop_test>)
  set_tests_properties(WindowLoopGLTest PROPERTIES LABELS "gl;window" TIMEOUT 120
                       RESOURCE_LOCK xvfb)
endif()

# ---- GUI: the plot widget (no GL: ImGui's core alone)
periskin_add_test(app_plot_widget_test
  SOURCES plot_widget_test.cpp plot_export_test.cpp
  LIBS periskin_app)

# ---- GUI: panels after scripted runs against goldens screenshots/gui_*.png
periskin_add_test(app_gui_screenshot_test
  SOURCES gui_screenshot_test.cpp
  LIBS periskin_app periskin_screenshot_check
  LABELS "gl;screenshot")

# periskin run: outputs, determinism, bad input (runs the real binary; screenshots need EGL).
periskin_add_test(app_run_test
  SOURCES run_command_test.cpp session_replay_test.cpp
  LIBS periskin_app
  LABELS gl)
target_compile_definitions(app_run_test PRIVATE PERISKIN_BIN="$<TARGET_FILE:periskin>")
add_dependencies(app_run_test periskin)

# periskin connect / replay, headless (runs the real binary against the fake iCub and logs).
periskin_add_test(app_robot_command_test
  SOURCES robot_command_test.cpp
  LIBS periskin_app periskin_trace_replay)
target_compile_definitions(app_robot_command_test PRIVATE PERISKIN_BIN="$<TARGET_FILE:periskin>")
add_dependencies(app_robot_command_test periskin)

# periskin experiment (no GL), the shared flag parser and the eye figure.
periskin_add_test(app_experiment_test
  SOURCES experiment_command_test.cpp args_test.cpp eye_figure_test.cpp
  LIBS periskin_app)
target_compile_definitions(app_experiment_test PRIVATE PERISKIN_BIN="$<TARGET_FILE:periskin>")
add_dependencies(app_experiment_test periskin)

# scripts/journal-candidates: every candidate convention's score against the journal's real
# counts; its baseline must be `periskin experiment journal`'s replay, bin for bin, and no
# candidate may score better (skipped without ../shared/data).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME journal_candidates
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/journal-candidates
                   --periskin $<TARGET_FILE:periskin>)
  set_tests_properties(journal_candidates PROPERTIES TIMEOUT 120 SKIP_RETURN_CODE 77)
endif()

# ---- GUI: layout, gestures, actions, shortcuts, panels, files, autosave (no GL)
periskin_add_test(app_gui_test
  SOURCES panel_layout_test.cpp object_gestures_test.cpp user_actions_test.cpp interaction_test.cpp
          panels_test.cpp representation_files_test.cpp autosave_test.cpp
          render_quality_test.cpp input_queue_test.cpp redraw_policy_test.cpp
          scene_cameras_test.cpp app_state_test.cpp open_file_test.cpp connect_panel_test.cpp eye_textures_test.cpp
          window_layout_test.cpp
  LIBS periskin_app periskin_trace_replay)

# ---- GUI: the window command's autosave flags (no display needed)
periskin_add_test(app_gui_command_test
  SOURCES gui_command_test.cpp
  LIBS periskin_app)
target_compile_definitions(app_gui_command_test PRIVATE PERISKIN_BIN="$<TARGET_FILE:periskin>")
add_dependencies(app_gui_command_test periskin)

# ---- GUI: the Controller panel's actions, the panel in every mode, the arrow and
# the voters in the 3D view (no GL; the shipped scenes/gui-avoidance.toml)
periskin_add_test(app_gui_controller_test
  SOURCES gui_controller_test.cpp
  LIBS periskin_app)

# The lessons of the path played by a scripted student (no GL), progress files.
periskin_add_test(app_lesson_test
  SOURCES lesson_scripts_test.cpp
  LIBS periskin_app)

# Video of the window: OpenCV reads back what the recorder wrote.
periskin_add_test(app_video_test
  SOURCES video_recorder_test.cpp
  LIBS periskin_app opencv_videoio opencv_core)
target_include_directories(app_video_test SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})

# The first step of every lesson and projector mode (1920x1080) against goldens.
periskin_add_test(app_lesson_screenshot_test
  SOURCES lesson_screenshot_test.cpp
  LIBS periskin_app periskin_screenshot_check
  LABELS "gl;screenshot")

# ---- The robot's eyes in a World: the tick renders them through the app's RenderedEyes
# (headless EGL), the stereo perception tracks a simulated ball
periskin_add_test(app_eyes_test
  SOURCES eyes_test.cpp
  LIBS periskin_app
  LABELS gl)

# ---- Scenarios through the eyes (headless EGL): learning through them against the oracle on
# the same approaches, and with a camera error (StereoScenarioGLTest, 15-30 s each); the
# margin of safety through eyes with a camera error, from the representation they learned
# (StereoAvoidanceGLTest, about 30 s a session; scripts/eyes-scenario-seeds runs more seeds)
periskin_add_test(app_eyes_scenario_test
  SOURCES stereo_scenario_test.cpp
  LIBS periskin_app
  LABELS "gl;scenario")

# ---- The Eyes panel (textures uploaded only for new pairs, on-demand pairs while the oracle
# perceives), the live perception switch with real eye images, and the goldens of the panel
# and of the ghosts in the 3D view (headless EGL)
periskin_add_test(app_eyes_gui_test
  SOURCES eyes_gui_test.cpp
  LIBS periskin_app periskin_screenshot_check
  LABELS "gl;screenshot")
